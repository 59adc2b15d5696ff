#include "explain/repair.h"

#include <chrono>

#include "explain/repair_candidates.h"
#include "explain/repair_text.h"
#include "spec/load.h"
#include "spec/text_file.h"

namespace gr1x {

std::string_view repair_kind_name(RepairKind k) {
    switch (k) {
        case RepairKind::EnvGoal: return "env-goal";
        case RepairKind::EnvSafety: return "env-safety";
        case RepairKind::EnvInit: return "env-init";
        case RepairKind::WeakenGuarantee: return "weaken-guarantee";
        case RepairKind::DropGuarantee: return "drop-guarantee";
    }
    return "?";
}

bool repairable(const Gr1Spec& spec) { return spec.format != InputFormat::Slugsin; }

void check_repairable(const Gr1Spec& spec) {
    if (!repairable(spec))
        throw SourceError(SourcePos{spec.source, 0, 0},
                          "repairs are written in LTLMoP, structuredslugs or Spectra files",
                          "a slugsin file can be exported first: gr1x export --to structuredslugs");
}

namespace {

// Is the edited file, read again as `path`, realizable, with assumptions the environment
// can keep? A file the reader does not accept is not.
bool repaired(const std::string& path, const std::string& text, const SolveOptions& limits,
              const ResourceBudget* budget) {
    Gr1Spec edited;
    try {
        edited = parse_spec(text, path);
    } catch (const SourceError&) {
        return false;
    }
    SolveOptions o = limits;
    o.diagnose = true;
    o.strategy = o.counterstrategy = false;
    const SolveResult r = budget != nullptr ? solve(edited, o, *budget) : solve(edited, o);
    return r.realizable && r.diagnosis && !r.diagnosis->vacuous;
}

}  // namespace

RepairSearch suggest_repairs(const std::string& path, std::string_view text, const Gr1Spec& spec, const Explanation& e,
                             const RepairOptions& options, ResourceBudget* budget) {
    check_repairable(spec);
    MemoryCharge texts(budget);  // the verified repairs' edited files
    const auto start = std::chrono::steady_clock::now();
    RepairSearch out;
    if (e.result.realizable) return out;
    for (const RepairCandidate& c : repair_candidates(spec, e)) {
        if (out.repairs.size() >= options.max) break;
        if (out.candidates >= options.max_candidates) {
            out.bounded = true;
            break;
        }
        Repair r{c.kind,
                 repair_edits(spec, text, c),
                 repair_summary(spec, c),
                 repair_cost(spec, c),
                 c.restriction,
                 c.situations,
                 {}};
        if (r.edits.empty()) continue;
        r.edited_text = apply_edits(text, spec, r.edits, r.summary);
        ++out.candidates;
        const bool ok = in_phase(
            [&] {
                return "the check of repair candidate " + std::to_string(out.candidates) + ", " +
                       std::to_string(out.repairs.size()) + " verified before it";
            },
            [&] { return repaired(path, r.edited_text, options.solve, budget); });
        if (!ok) {
            ++out.rejected;
            continue;
        }
        texts.set(texts.bytes() + r.edited_text.capacity() + 16,
                  [&] { return "after " + std::to_string(out.repairs.size() + 1) + " verified repair suggestions"; });
        out.repairs.push_back(std::move(r));
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

std::optional<RepairSearch> how_to_fix(const std::string& path, const Gr1Spec& spec, const Explanation& e,
                                       const RepairOptions& options, ResourceBudget* budget) {
    if (e.result.realizable || !repairable(spec) || options.max == 0) return std::nullopt;
    return suggest_repairs(path, read_text_file(path, SourcePos{path, 0, 0}), spec, e, options, budget);
}

}  // namespace gr1x
