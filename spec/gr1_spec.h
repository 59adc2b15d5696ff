// A GR(1) specification: phi_e -> phi_s, each side an initial condition, a safety
// (transition) condition and goals, every part a list of conjuncts that remember where
// they came from.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spec/formula.h"
#include "spec/source_error.h"
#include "spec/variable.h"
#include "spec/workspace.h"

namespace gr1x {

enum class Part : uint8_t { EnvInit, SysInit, EnvTrans, SysTrans, EnvGoals, SysGoals };
inline constexpr std::array<Part, 6> kAllParts{Part::EnvInit,  Part::SysInit,  Part::EnvTrans,
                                               Part::SysTrans, Part::EnvGoals, Part::SysGoals};
// "env_init", "sys_init", "env_trans", "sys_trans", "env_goals", "sys_goals".
std::string_view part_name(Part p);
// LTLMoP's names: "EnvInit", "SysInit", "EnvTrans", "SysTrans", "EnvGoals", "SysGoals".
std::string_view part_title(Part p);
[[nodiscard]] inline bool is_env(Part p) { return p == Part::EnvInit || p == Part::EnvTrans || p == Part::EnvGoals; }

enum class Origin : uint8_t {
    User,       // a sentence or formula line the user wrote
    Topology,   // "from region r the robot may stay or move to a neighbour" (one per region)
    Generated,  // a default or an encoding constraint the tool added
};
std::string_view origin_name(Origin o);  // "user", "topology", "generated"

// Where a conjunct came from; explanations are reported through it.
struct Provenance {
    Part part = Part::SysTrans;
    Origin origin = Origin::User;
    SourcePos pos;         // file, line (LTLMoP: line inside the Spec block), column
    std::string sentence;  // the text the user wrote (the whole sentence or formula line)
    uint32_t index = 0;    // index of this conjunct among those its sentence produced
    std::string region;    // Topology: the region the conjunct is about
    std::string name;      // Spectra: the name of its asm/gar ("" when unnamed)
    std::string via;       // Spectra: the instance that produced it ("pattern p (file:line)", "monitor m", ...)
};

struct Conjunct {
    Formula formula;
    Provenance provenance;
};

enum class InitSemantics : uint8_t {
    All,              // every state allowed by both initial conditions must be winning (LTLMoP)
    EnvAllSysExists,  // for every allowed input some allowed output is winning (slugs default)
};
std::string_view init_semantics_name(InitSemantics s);  // "all", "env-all-sys-exists"

enum class InputFormat : uint8_t { Ltlmop, StructuredSlugs, Slugsin, Spectra };
std::string_view input_format_name(InputFormat f);  // "ltlmop", "structuredslugs", "slugsin", "spectra"

struct Gr1Spec {
    std::vector<Variable> variables;  // declaration order; indices are VarRef::var
    std::array<std::vector<Conjunct>, 6> parts;
    InitSemantics init = InitSemantics::All;
    InputFormat format = InputFormat::StructuredSlugs;
    std::string source;                  // the main input file
    std::optional<Workspace> workspace;  // LTLMoP input: the map
    std::vector<std::string> warnings;   // non-fatal remarks made while reading, each a whole
                                         // line "file:line:column: warning: ..."

    [[nodiscard]] std::vector<Conjunct>& part(Part p) { return parts[static_cast<size_t>(p)]; }
    [[nodiscard]] const std::vector<Conjunct>& part(Part p) const { return parts[static_cast<size_t>(p)]; }
    [[nodiscard]] std::optional<uint32_t> find_variable(std::string_view name) const;
    // The robot's location (VarRole::Location), if the spec has one.
    [[nodiscard]] std::optional<uint32_t> location_variable() const;
    // Appends a variable; throws SourceError at its declaration when the name is taken.
    uint32_t add_variable(Variable v);
    // The conjunction of one part (TRUE when empty).
    [[nodiscard]] Formula conjunction(Part p) const;
    [[nodiscard]] std::vector<std::string> variable_names() const;
    // How a value reads to the user: for the robot's location on a map, the place in region
    // words ("kitchen and hall", "free space"); otherwise Variable::value_name.
    [[nodiscard]] std::string value_words(uint32_t var, int32_t value) const;
};

// Checks the GR(1) shape and throws SourceError at the offending conjunct:
// no `next` in initial conditions; no system variable under `next` in environment safety;
// no `next` in goals unless `goals_may_use_next` (slugs input); no double prime;
// every variable index known; constants of comparisons inside each variable's domain
// are not required (a comparison may be simply false).
void validate(const Gr1Spec& spec, bool goals_may_use_next);

}  // namespace gr1x
