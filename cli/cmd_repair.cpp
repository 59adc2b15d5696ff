// gr1x repair: what would fix an unrealizable specification, each suggestion checked by solving
// the edited file; --apply writes one of them to a new file.
#include <filesystem>
#include <iostream>
#include <memory>
#include <regex>

#include "cli/common.h"
#include "explain/explanation.h"
#include "explain/repair.h"
#include "explain/repair_report.h"
#include "spec/ltlmop/spec_file.h"
#include "spec/text_file.h"

namespace gr1x::cli {

namespace {

struct RepairCli {
    CommonOptions common;
    uint32_t max = 5;
    uint32_t apply = 0;
    std::string output;
};

void print_search(std::ostream& out, const RepairSearch& s) {
    out << "Unrealizable. " << repair_list_text(s);
    if (!s.repairs.empty()) out << "\nApply one with: gr1x repair FILE --apply K -o OUT\n";
}

// A Spectra file that imports others (by paths relative to its folder) is written only to
// that folder: elsewhere the edited file would not find them.
void check_apply_target(const Gr1Spec& spec, const std::string& in, const std::string& out, const std::string& text) {
    if (spec.format != InputFormat::Spectra || !std::regex_search(text, std::regex(R"((^|\n)\s*import\s)"))) return;
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::equivalent(fs::absolute(in).parent_path(), fs::absolute(out).parent_path(), ec)) return;
    throw SourceError(SourcePos{in, 0, 0}, "--apply: this Spectra file imports other files by relative path",
                      "write -o OUT in the same folder as the input (" + fs::absolute(in).parent_path().string() + ")");
}

}  // namespace

Command add_repair(CLI::App& app) {
    auto* cmd = app.add_subcommand("repair", "Suggest changes that make an unrealizable spec realizable, each checked");
    cmd->footer(
        "Example: gr1x repair examples/hallway/hallway_deadlock.spec --apply 1 -o fixed.spec\n"
        "Exit code 10 when realizable (nothing to repair), 20 when unrealizable.");
    auto o = std::make_shared<RepairCli>();
    add_common_options(*cmd, o->common);
    cmd->add_option("--max", o->max, "suggest at most N verified repairs (default 5)")->check(CLI::Range(1u, 1000u));
    cmd->add_option("--apply", o->apply, "write the file with repair K applied (needs -o)")->check(CLI::PositiveNumber);
    cmd->add_option("-o,--output", o->output, "where --apply writes (never the input file)");
    return {cmd, [o] {
                const Gr1Spec spec = load(o->common);
                check_repairable(spec);
                if (o->apply > 0 && o->output.empty())
                    throw CLI::ValidationError("--apply", "needs -o OUT (the input file is never changed)");
                std::error_code ec;
                if (!o->output.empty() && std::filesystem::equivalent(o->output, o->common.file, ec))
                    throw CLI::ValidationError("-o", "is the input file; --apply writes a new file");
                ExplainOptions eo;
                eo.solve = solve_options(o->common);
                ResourceBudget budget(limits_of(eo.solve));  // the explanation, then the checks beside it
                const Explanation e = explain(spec, eo, &budget);
                RepairSearch s;
                if (!e.result.realizable) {
                    RepairOptions ro;
                    ro.solve = eo.solve;
                    ro.max = std::max(o->max, o->apply);
                    s = suggest_repairs(o->common.file, read_text_file(o->common.file, SourcePos{o->common.file, 0, 0}),
                                        spec, e, ro, &budget);
                }
                clear_progress(eo.solve);
                if (o->apply > s.repairs.size())
                    throw SourceError(SourcePos{o->common.file, 0, 0},
                                      "--apply " + std::to_string(o->apply) + ": there " +
                                          (s.repairs.size() == 1 ? "is " : "are ") + std::to_string(s.repairs.size()) +
                                          " verified repair" + (s.repairs.size() == 1 ? "" : "s"));
                if (o->apply > 0) {
                    const std::string& text = s.repairs[o->apply - 1].edited_text;
                    check_apply_target(spec, o->common.file, o->output, text);
                    write_file(o->output, spec.format == InputFormat::Ltlmop
                                              ? ltlmop::moved_spec_text(text, o->common.file, o->output)
                                              : text);
                }
                if (o->common.json) {
                    nlohmann::json j{{"realizable", e.result.realizable}};
                    if (!e.result.realizable) j.update(repair_json(s));
                    j["warnings"] = spec.warnings;
                    std::cout << json_text(j) << "\n";
                } else if (e.result.realizable) {
                    std::cout << "Realizable: a controller exists; nothing to repair.\n";
                } else {
                    print_search(std::cout, s);
                }
                return e.result.realizable ? kRealizable : kUnrealizable;
            }};
}

}  // namespace gr1x::cli
