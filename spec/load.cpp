#include "spec/load.h"

#include <filesystem>

#include "spec/ltlmop/ltlmop_reader.h"
#include "spec/slugs/slugsin_reader.h"
#include "spec/slugs/structured_reader.h"
#include "spec/spectra/spectra_reader.h"
#include "spec/text_file.h"

namespace gr1x {

namespace {

void check_extension(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext != ".spec" && ext != ".structuredslugs" && ext != ".slugsin" && ext != ".spectra")
        throw SourceError(SourcePos{path, 0, 0}, "unknown file type '" + ext + "'",
                          "gr1x reads LTLMoP .spec, .structuredslugs, .slugsin and Spectra .spectra files");
}

}  // namespace

Gr1Spec load_spec(const std::string& path) {
    check_extension(path);
    return parse_spec(read_text_file(path, SourcePos{path, 0, 0}), path);
}

Gr1Spec parse_spec(std::string_view text, const std::string& path) {
    check_extension(path);
    const std::string ext = std::filesystem::path(path).extension().string();
    Gr1Spec spec = ext == ".spec"              ? ltlmop::parse_ltlmop(text, path, ltlmop::read_region_file_from_disk)
                   : ext == ".structuredslugs" ? slugs::parse_structuredslugs(text, path)
                   : ext == ".spectra"         ? spectra::parse_spectra(text, path)
                                               : slugs::parse_slugsin(text, path);
    validate(spec, spec.format != InputFormat::Ltlmop);
    return spec;
}

}  // namespace gr1x
