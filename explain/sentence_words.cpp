#include "explain/sentence_words.h"

#include <algorithm>

#include "spec/text_file.h"

namespace gr1x {

std::string topology_words(const Gr1Spec& spec, const std::string& region) {
    const int32_t r = spec.workspace ? spec.workspace->find(region) : -1;
    if (r >= 0) return spec.workspace->moves_text(static_cast<uint32_t>(r));
    return "from " + region + " the robot can only stay or move to a neighbour";
}

std::string describe_conjunct(const Gr1Spec& spec, Part part, uint32_t index) {
    const Conjunct& c = spec.part(part)[index];
    const Provenance& p = c.provenance;
    if (p.origin == Origin::Topology) return "the map: " + topology_words(spec, p.region);
    if (p.origin == Origin::User) {
        std::string where = p.pos.file.empty() ? "" : p.pos.file + ":";
        if (p.pos.line > 0) where += std::to_string(p.pos.line) + ":";
        return where + " " + (p.sentence.empty() ? to_string(c.formula, spec.variables) : p.sentence);
    }
    return "(generated) " + to_string(c.formula, spec.variables);
}

std::string goal_words(const Gr1Spec& spec, uint32_t j) {
    const auto& goals = spec.part(Part::SysGoals);
    if (j >= goals.size()) return "its goal";
    const Provenance& p = goals[j].provenance;
    if (p.origin == Origin::User && p.pos.line > 0)
        return "'" + p.sentence + "' (line " + std::to_string(p.pos.line) + ")";
    return "'" + to_string(goals[j].formula, spec.variables) + "'";
}

std::vector<uint32_t> player_variables(const Gr1Spec& spec, Player p) {
    std::vector<uint32_t> out = variables_of(spec.variables, p);
    std::stable_partition(out.begin(), out.end(),
                          [&](uint32_t k) { return spec.variables[k].role == VarRole::Location; });
    return out;
}

std::string assignment_text(const Gr1Spec& spec, const Valuation& v, const std::vector<uint32_t>& vars) {
    std::vector<std::string> parts;
    for (const uint32_t k : vars) parts.push_back(spec.variables[k].name + "=" + spec.variables[k].value_name(v[k]));
    return join(parts, " ");
}

std::string situation_text(const Gr1Spec& spec, const Valuation& v) {
    std::vector<std::string> where, sensors, actions, memory, outputs;
    for (uint32_t k = 0; k < spec.variables.size(); ++k) {
        const Variable& var = spec.variables[k];
        const std::string a = var.name + "=" + var.value_name(v[k]);
        if (var.role == VarRole::Location)
            where.push_back(a);
        else if (var.player == Player::Env)
            sensors.push_back(a);
        else if (var.role == VarRole::Action)
            actions.push_back(a);
        else if (var.role == VarRole::Custom || var.role == VarRole::Memory)
            memory.push_back(a);
        else
            outputs.push_back(a);
    }
    std::vector<std::string> parts;
    if (!where.empty()) parts.push_back(join(where, " "));
    if (!sensors.empty()) parts.push_back("sensors: " + join(sensors, " "));
    if (!actions.empty()) parts.push_back("actions: " + join(actions, " "));
    if (!memory.empty()) parts.push_back("memory: " + join(memory, " "));
    if (!outputs.empty()) parts.push_back("outputs: " + join(outputs, " "));
    return join(parts, " | ");
}

std::string ordinal(uint32_t n) {
    const uint32_t tens = n % 100;
    const char* suffix = tens >= 11 && tens <= 13 ? "th"
                         : n % 10 == 1            ? "st"
                         : n % 10 == 2            ? "nd"
                         : n % 10 == 3            ? "rd"
                                                  : "th";
    return std::to_string(n) + suffix;
}

}  // namespace gr1x
