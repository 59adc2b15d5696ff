// Repair suggestions for an unrealizable specification: edits of the user's own file (a
// sentence or line added, or one commented out), read off the explanation's trap and core,
// and each kept only when the edited file, read again by gr1x's reader, is realizable and
// not merely vacuously so.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "explain/explanation.h"
#include "solver/solve.h"
#include "spec/gr1_spec.h"

namespace gr1x {

enum class RepairKind : uint8_t {
    EnvGoal,          // an environment liveness added: the trap's input cannot be kept forever
    EnvSafety,        // an environment safety added: the move that forces a deadlock is ruled out
    EnvInit,          // an environment initial condition added: a losing start is ruled out
    WeakenGuarantee,  // a safety sentence of the core kept outside the situations the trap needs
    DropGuarantee,    // a sentence of the core (or a robot start) removed, for specs no assumption saves
};
// "env-goal", "env-safety", "env-init", "weaken-guarantee", "drop-guarantee"
std::string_view repair_kind_name(RepairKind k);

// `var` has `value` (in the current state, or in the next one for a situation's input).
struct Literal {
    uint32_t var = 0;
    int32_t value = 0;
    friend auto operator<=>(const Literal&, const Literal&) = default;
};

// A state (current values) and the environment's next input; either may be empty.
struct Situation {
    std::vector<Literal> state;
    std::vector<Literal> input;
    friend auto operator<=>(const Situation&, const Situation&) = default;
};

// One change of the file. An addition appends `text` to the part it belongs to; a removal
// comments out the file lines `line` .. `last_line` (1-based), and puts `replacement` after
// them when set.
struct FileEdit {
    bool remove = false;
    uint32_t line = 0;  // removal: the file line
    Part part = Part::EnvTrans;
    std::string text;         // addition: the sentence or formula in the input's syntax; removal: the line
    std::string replacement;  // removal: the line written instead (a weakened guarantee), or empty
    uint32_t last_line = 0;   // removal: the statement's last line (0: `line` alone)
    // removal: the line as the reports number the spec's sentences when that is not the file
    // line (LTLMoP: the line inside the Spec block), else 0
    uint32_t spec_line = 0;
};

struct Repair {
    RepairKind kind = RepairKind::EnvGoal;
    std::vector<FileEdit> edits;
    std::string summary;     // what the change says, in words
    std::string cost;        // what it rules out or gives up, in words
    double restriction = 0;  // share of the (state, input) situations an added assumption rules out
    // Where it acts: the situations an added assumption rules out (EnvGoal: the input it may
    // not hold forever) or where a weakened guarantee no longer binds; none for a removal (it
    // acts everywhere).
    std::vector<Situation> situations;
    std::string edited_text;  // the whole file with the edits applied
};

struct RepairOptions {
    SolveOptions solve;            // limits for each check
    uint32_t max = 5;              // suggestions returned at most
    uint32_t max_candidates = 64;  // candidates checked at most
};

struct RepairSearch {
    std::vector<Repair> repairs;  // verified, best first
    uint32_t candidates = 0;      // candidates checked
    uint32_t rejected = 0;        // of those: not realizable, only vacuously so, or not read back
    bool bounded = false;         // max_candidates stopped the search before `max` repairs were found
    double seconds = 0;           // time spent (candidates and their checks)
};

// Preconditions: `spec` was read from the file `path` whose content is `text` (an LTLMoP
// .spec or a .structuredslugs file), and `e` explains it as unrealizable.
// Postcondition: each repair's edited_text, read as the file `path`, is realizable under
// the same initial semantics, and its environment can keep its assumptions.
// Each check is solved within `budget` (if any; beside what it holds, e.g. the explanation),
// and the verified repairs' texts are charged to it.
RepairSearch suggest_repairs(const std::string& path, std::string_view text, const Gr1Spec& spec, const Explanation& e,
                             const RepairOptions& options, ResourceBudget* budget = nullptr);

// Throws SourceError when repairs cannot be written in this format (slugsin).
void check_repairable(const Gr1Spec& spec);
// The same as a question: can repairs of `spec` be written in its own syntax?
bool repairable(const Gr1Spec& spec);

// The "How to fix it" part of explain's reports: suggest_repairs on the file `path` (read
// again), or nothing when the spec is realizable or its format cannot be written.
std::optional<RepairSearch> how_to_fix(const std::string& path, const Gr1Spec& spec, const Explanation& e,
                                       const RepairOptions& options, ResourceBudget* budget = nullptr);

}  // namespace gr1x
