#include "spec/gr1_spec.h"

namespace gr1x {

std::string_view part_name(Part p) {
    switch (p) {
        case Part::EnvInit: return "env_init";
        case Part::SysInit: return "sys_init";
        case Part::EnvTrans: return "env_trans";
        case Part::SysTrans: return "sys_trans";
        case Part::EnvGoals: return "env_goals";
        case Part::SysGoals: return "sys_goals";
    }
    return "?";
}

std::string_view part_title(Part p) {
    switch (p) {
        case Part::EnvInit: return "EnvInit";
        case Part::SysInit: return "SysInit";
        case Part::EnvTrans: return "EnvTrans";
        case Part::SysTrans: return "SysTrans";
        case Part::EnvGoals: return "EnvGoals";
        case Part::SysGoals: return "SysGoals";
    }
    return "?";
}

std::string_view origin_name(Origin o) {
    switch (o) {
        case Origin::User: return "user";
        case Origin::Topology: return "topology";
        case Origin::Generated: return "generated";
    }
    return "?";
}

std::string_view init_semantics_name(InitSemantics s) { return s == InitSemantics::All ? "all" : "env-all-sys-exists"; }

std::string_view input_format_name(InputFormat f) {
    switch (f) {
        case InputFormat::Ltlmop: return "ltlmop";
        case InputFormat::StructuredSlugs: return "structuredslugs";
        case InputFormat::Slugsin: return "slugsin";
        case InputFormat::Spectra: return "spectra";
    }
    return "?";
}

std::optional<uint32_t> Gr1Spec::find_variable(std::string_view name) const {
    for (size_t i = 0; i < variables.size(); ++i)
        if (variables[i].name == name) return static_cast<uint32_t>(i);
    return std::nullopt;
}

uint32_t Gr1Spec::add_variable(Variable v) {
    if (find_variable(v.name)) throw SourceError(v.declared_at, "variable '" + v.name + "' is declared twice");
    variables.push_back(std::move(v));
    return static_cast<uint32_t>(variables.size() - 1);
}

Formula Gr1Spec::conjunction(Part p) const {
    std::vector<Formula> fs;
    for (const auto& c : part(p)) fs.push_back(c.formula);
    return Formula::conj(std::move(fs));
}

std::optional<uint32_t> Gr1Spec::location_variable() const {
    for (uint32_t k = 0; k < variables.size(); ++k)
        if (variables[k].role == VarRole::Location) return k;
    return std::nullopt;
}

std::string Gr1Spec::value_words(uint32_t var, int32_t value) const {
    if (workspace && var == workspace->location_var && variables[var].role == VarRole::Location && value >= 0 &&
        static_cast<size_t>(value) < workspace->pieces.size())
        return workspace->describe(static_cast<uint32_t>(value));
    return variables[var].value_name(value);
}

std::vector<std::string> Gr1Spec::variable_names() const {
    std::vector<std::string> out;
    for (const auto& v : variables) out.push_back(v.name);
    return out;
}

namespace {
void reject(const Conjunct& c, const std::string& what) {
    throw SourceError(c.provenance.pos,
                      what + " in " + std::string(part_name(c.provenance.part)) + ": '" + c.provenance.sentence + "'");
}
}  // namespace

void validate(const Gr1Spec& spec, bool goals_may_use_next) {
    for (Part p : kAllParts) {
        for (const auto& c : spec.part(p)) {
            for (const VarRef r : c.formula.support()) {
                if (r.var >= spec.variables.size()) reject(c, "unknown variable index");
                const Variable& v = spec.variables[r.var];
                if (!r.next) continue;
                if (p == Part::EnvInit || p == Part::SysInit) reject(c, "'next' (a primed variable) is not allowed");
                if (p == Part::EnvTrans && v.player == Player::Sys)
                    reject(c, "the environment's safety may not constrain the robot's next value '" + v.name + "'");
                if ((p == Part::EnvGoals || p == Part::SysGoals) && !goals_may_use_next)
                    reject(c, "'next' is not allowed in a goal");
            }
            if (p == Part::EnvInit) {
                for (const VarRef r : c.formula.support())
                    if (spec.variables[r.var].player == Player::Sys)
                        reject(c, "the environment's initial condition may not mention the robot's '" +
                                      spec.variables[r.var].name + "'");
            }
        }
    }
}

}  // namespace gr1x
