#include "spec/spectra/spectra_reader.h"

#include <filesystem>
#include <set>

#include "spec/spectra/parser.h"
#include "spec/spectra/translator.h"
#include "spec/text_file.h"

namespace gr1x::spectra {

namespace {

// The main module first, then every imported file once, depth first.
void load_imports(std::vector<Module>& modules, std::set<std::string>& seen, size_t index) {
    const std::vector<Import> imports = modules[index].imports;
    const std::filesystem::path dir = std::filesystem::path(modules[index].file).parent_path();
    for (const Import& imp : imports) {
        const std::string path = (dir / imp.path).lexically_normal().string();
        std::error_code ec;
        const std::string key = std::filesystem::weakly_canonical(path, ec).string();
        if (!seen.insert(ec ? path : key).second) continue;
        modules.push_back(parse_module(read_text_file(path, imp.pos), path));
        load_imports(modules, seen, modules.size() - 1);
    }
}

Gr1Spec translate(std::vector<Module> modules) {
    Gr1Spec spec;
    spec.format = InputFormat::Spectra;
    spec.init = InitSemantics::EnvAllSysExists;
    spec.source = modules.front().file;
    for (const Module& m : modules) spec.warnings.insert(spec.warnings.end(), m.warnings.begin(), m.warnings.end());
    Translator(modules, spec).run();
    return spec;
}

}  // namespace

Gr1Spec parse_spectra(std::string_view text, const std::string& filename) {
    std::vector<Module> modules;
    modules.push_back(parse_module(text, filename));
    std::set<std::string> seen;
    std::error_code ec;
    seen.insert(std::filesystem::weakly_canonical(filename, ec).string());
    load_imports(modules, seen, 0);
    return translate(std::move(modules));
}

Gr1Spec read_spectra(const std::string& path) {
    return parse_spectra(read_text_file(path, SourcePos{path, 0, 0}), path);
}

}  // namespace gr1x::spectra
