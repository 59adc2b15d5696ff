#include "solver/export/strategy_export.h"

#include <bit>
#include <sstream>

namespace gr1x {

namespace {

struct AutBit {
    std::string name;
    uint32_t var;
    uint32_t bit;
    bool msb_first;  // LTLMoP region bits
    uint32_t width;
};

std::vector<AutBit> aut_bits(const Gr1Spec& spec, bool env_only) {
    std::vector<AutBit> out;
    // LTLMoP's order: sensors, then actions, customs and memory, then the region bits last.
    std::vector<uint32_t> order;
    for (const Player p : {Player::Env, Player::Sys}) {
        for (const bool location : {false, true})
            for (uint32_t k = 0; k < spec.variables.size(); ++k)
                if (spec.variables[k].player == p && (spec.variables[k].role == VarRole::Location) == location)
                    order.push_back(k);
    }
    for (const uint32_t k : order) {
        {
            const Variable& v = spec.variables[k];
            if (env_only && v.player == Player::Sys) break;
            if (v.type == VarType::Boolean) {
                out.push_back({v.name, k, 0, false, 1});
            } else if (v.role == VarRole::Location) {
                const uint32_t w = std::max(1U, domain_bits(v.lo, v.hi));
                for (uint32_t b = 0; b < w; ++b) out.push_back({"bit" + std::to_string(b), k, b, true, w});
            } else {
                const uint32_t w = domain_bits(v.lo, v.hi);
                for (uint32_t b = 0; b < w; ++b) {
                    const std::string suffix =
                        b == 0 ? "@0." + std::to_string(v.lo) + "." + std::to_string(v.hi) : "@" + std::to_string(b);
                    out.push_back({v.name + suffix, k, b, false, w});
                }
            }
        }
    }
    return out;
}

// The number a value is written as: for the location on a decomposed map, the piece's number
// in LTLMoP's decomposed map (so LTLMoP reads the region bits as its own); else value - lo.
int64_t encoded(const Gr1Spec& spec, uint32_t var, int32_t value) {
    if (spec.workspace && var == spec.workspace->location_var && value >= 0 &&
        static_cast<size_t>(value) < spec.workspace->pieces.size())
        return spec.workspace->pieces[static_cast<size_t>(value)].ltlmop_index;
    return int64_t{value} - spec.variables[var].lo;
}

int bit_value(const Gr1Spec& spec, const AutBit& b, const Valuation& v) {
    const int64_t u = encoded(spec, b.var, v[b.var]);
    const uint32_t shift = b.msb_first ? b.width - 1 - b.bit : b.bit;
    return static_cast<int>((u >> shift) & 1);
}

std::string aut_label(const Gr1Spec& spec, const Valuation& v, bool env_only) {
    std::string s = "<";
    bool first = true;
    for (const auto& b : aut_bits(spec, env_only)) {
        s += (first ? "" : ", ") + b.name + ":" + std::to_string(bit_value(spec, b, v));
        first = false;
    }
    return s + ">";
}

std::string successor_line(const std::vector<uint32_t>& succ) {
    if (succ.empty()) return "\tWith no successors.\n";
    std::string s = "\tWith successors : ";
    for (size_t k = 0; k < succ.size(); ++k) s += (k ? ", " : "") + std::to_string(succ[k]);
    return s + "\n";
}

nlohmann::json variables_json(const Gr1Spec& spec) {
    nlohmann::json vars = nlohmann::json::array();
    for (const auto& v : spec.variables) {
        nlohmann::json j{{"name", v.name}, {"player", v.player == Player::Env ? "env" : "sys"}};
        if (v.type == VarType::Boolean) j["type"] = "boolean";
        if (v.type == VarType::Integer) j["type"] = "integer", j["lo"] = v.lo, j["hi"] = v.hi;
        if (v.type == VarType::Enum) j["type"] = "enum", j["values"] = v.labels;
        vars.push_back(j);
    }
    return vars;
}

[[noreturn]] void bad(const std::string& file, const std::string& what) {
    throw SourceError(SourcePos{file, 0, 0}, "not a gr1x strategy document: " + what);
}

// The JSON number as a value of `var` when it is a whole number inside its domain.
std::optional<int32_t> integer_in_domain(const nlohmann::json& j, const Variable& var) {
    if (!j.is_number_integer()) return std::nullopt;
    const bool huge = j.is_number_unsigned() && j.get<uint64_t>() > static_cast<uint64_t>(INT64_MAX);
    const int64_t x = huge ? INT64_MAX : j.get<int64_t>();
    if (x < var.lo || x > var.hi) return std::nullopt;
    return static_cast<int32_t>(x);
}

Valuation valuation_from_json(const Gr1Spec& spec, const nlohmann::json& j, const std::string& file,
                              std::optional<Player> only) {
    if (!j.is_object()) bad(file, "a state must be an object");
    Valuation v(spec.variables.size(), 0);
    for (size_t k = 0; k < spec.variables.size(); ++k) {
        const Variable& var = spec.variables[k];
        if (only && var.player != *only) {
            v[k] = var.lo;
            continue;
        }
        const auto it = j.find(var.name);
        if (it == j.end()) bad(file, "variable '" + var.name + "' is missing from a state");
        if (it->is_boolean())
            v[k] = it->get<bool>() ? 1 : 0;
        else if (const auto x = integer_in_domain(*it, var))
            v[k] = *x;
        else if (it->is_string() && var.value_of(it->get<std::string>()))
            v[k] = *var.value_of(it->get<std::string>());
        else
            bad(file, "bad value for '" + var.name + "'");
    }
    return v;
}

std::vector<uint32_t> ids_from_json(const nlohmann::json& j, size_t count, const std::string& file) {
    if (!j.is_array()) bad(file, "successors and initial must be arrays");
    std::vector<uint32_t> out;
    for (const auto& x : j) {
        if (!x.is_number_unsigned() || x.get<uint64_t>() >= count) bad(file, "a node id is out of range");
        out.push_back(x.get<uint32_t>());
    }
    return out;
}

const nlohmann::json& field(const nlohmann::json& j, const char* key, const std::string& file) {
    if (!j.is_object() || !j.contains(key)) bad(file, std::string("missing '") + key + "'");
    return j.at(key);
}

uint32_t count_field(const nlohmann::json& j, const char* key, const std::string& file) {
    const nlohmann::json& f = field(j, key, file);
    if (!f.is_number_unsigned() || f.get<uint64_t>() > UINT32_MAX)
        bad(file, std::string("'") + key + "' must be a whole number from 0 to 2^32-1");
    return f.get<uint32_t>();
}

bool flag_field(const nlohmann::json& j, const char* key, const std::string& file) {
    const nlohmann::json& f = field(j, key, file);
    if (!f.is_boolean()) bad(file, std::string("'") + key + "' must be true or false");
    return f.get<bool>();
}

std::string dot_escape(const std::string& s) {
    std::string out;
    for (const char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out;
}

}  // namespace

nlohmann::json valuation_json(const Gr1Spec& spec, const Valuation& v, std::optional<Player> only) {
    nlohmann::json j = nlohmann::json::object();
    for (size_t k = 0; k < spec.variables.size(); ++k) {
        const Variable& var = spec.variables[k];
        if (only && var.player != *only) continue;
        if (var.type == VarType::Boolean)
            j[var.name] = v[k] != 0;
        else if (var.type == VarType::Enum)
            j[var.name] = var.value_name(v[k]);
        else
            j[var.name] = v[k];
    }
    return j;
}

std::string valuation_text(const Gr1Spec& spec, const Valuation& v, std::optional<Player> only) {
    std::string s;
    for (size_t k = 0; k < spec.variables.size(); ++k) {
        const Variable& var = spec.variables[k];
        if (only && var.player != *only) continue;
        s += (s.empty() ? "" : ", ") + var.name + "=" + var.value_name(v[k]);
    }
    return s;
}

uint64_t export_bytes(const Gr1Spec& spec, uint64_t nodes, uint64_t valuations, uint64_t successors,
                      const std::string& format) {
    uint64_t names = 0;  // one valuation's text: each name with its value and separator
    if (format == "aut") {
        for (const AutBit& b : aut_bits(spec, false)) names += b.name.size() + 4;
    } else {
        for (const Variable& v : spec.variables) names += v.name.size() + (format == "json" ? 16 : 8);
    }
    const uint64_t text = nodes * 48 + valuations * names + successors * (format == "dot" ? 24 : 12);
    // The stream's buffer doubles as it grows, then str() copies it: three times the text.
    const uint64_t tree =
        format != "json" ? 0
                         : nodes * 1100 + valuations * (64 + 180 * uint64_t{spec.variables.size()}) + successors * 24;
    return 3 * text + tree;
}

uint64_t export_bytes(const Gr1Spec& spec, const Strategy& s, const std::string& format) {
    uint64_t successors = 0;
    for (const StrategyNode& n : s.nodes) successors += n.successors.size();
    return export_bytes(spec, s.nodes.size(), s.nodes.size(), successors, format);
}

uint64_t export_bytes(const Gr1Spec& spec, const Counterstrategy& c, const std::string& format) {
    uint64_t successors = 0;
    for (const CounterNode& n : c.nodes) successors += n.successors.size() + 1;
    return export_bytes(spec, c.nodes.size(), 2 * c.nodes.size(), successors, format);
}

std::string strategy_to_aut(const Gr1Spec& spec, const Strategy& s) {
    std::ostringstream out;
    out << "\n\n";
    for (size_t q = 0; q < s.nodes.size(); ++q) {
        out << "State " << q << " with rank " << s.nodes[q].goal << " -> " << aut_label(spec, s.nodes[q].state, false)
            << "\n"
            << successor_line(s.nodes[q].successors);
    }
    return out.str();
}

std::string counterstrategy_to_aut(const Gr1Spec& spec, const Counterstrategy& c) {
    std::ostringstream out;
    out << "\n\n";
    auto next_id = static_cast<uint32_t>(c.nodes.size());
    for (size_t q = 0; q < c.nodes.size(); ++q) {
        const CounterNode& n = c.nodes[q];
        const std::string rank = "(" + std::to_string(n.env_goal) + "," + std::to_string(n.sys_goal) + ")";
        out << "State " << q << " with rank " << rank << " -> " << aut_label(spec, n.state, false) << "\n";
        if (!n.deadlock) {
            out << successor_line(n.successors);
            continue;
        }
        const uint32_t dead = next_id++;
        out << successor_line({dead});
        out << "State " << dead << " with rank " << rank << " -> " << aut_label(spec, n.input, true) << "\n"
            << successor_line({});
    }
    return out.str();
}

nlohmann::json strategy_to_json(const Gr1Spec& spec, const Strategy& s) {
    nlohmann::json nodes = nlohmann::json::array();
    for (size_t q = 0; q < s.nodes.size(); ++q)
        nodes.push_back({{"id", q},
                         {"state", valuation_json(spec, s.nodes[q].state, std::nullopt)},
                         {"goal", s.nodes[q].goal},
                         {"successors", s.nodes[q].successors}});
    return {
        {"schema", "gr1x-strategy/1"}, {"variables", variables_json(spec)}, {"initial", s.initial}, {"nodes", nodes}};
}

nlohmann::json counterstrategy_to_json(const Gr1Spec& spec, const Counterstrategy& c) {
    nlohmann::json nodes = nlohmann::json::array();
    for (size_t q = 0; q < c.nodes.size(); ++q) {
        const CounterNode& n = c.nodes[q];
        nodes.push_back({{"id", q},
                         {"state", valuation_json(spec, n.state, std::nullopt)},
                         {"env_goal", n.env_goal},
                         {"sys_goal", n.sys_goal},
                         {"input", valuation_json(spec, n.input, Player::Env)},
                         {"deadlock", n.deadlock},
                         {"successors", n.successors}});
    }
    return {{"schema", "gr1x-counterstrategy/1"},
            {"variables", variables_json(spec)},
            {"initial", c.initial},
            {"nodes", nodes}};
}

Strategy strategy_from_json(const Gr1Spec& spec, const nlohmann::json& j, const std::string& file) {
    if (!j.is_object() || j.value("schema", "") != "gr1x-strategy/1") bad(file, "schema is not gr1x-strategy/1");
    Strategy s;
    const auto& nodes = field(j, "nodes", file);
    if (!nodes.is_array()) bad(file, "'nodes' must be an array");
    for (const auto& n : nodes)
        s.nodes.push_back(StrategyNode{valuation_from_json(spec, field(n, "state", file), file, std::nullopt),
                                       count_field(n, "goal", file),
                                       ids_from_json(field(n, "successors", file), nodes.size(), file)});
    s.initial = ids_from_json(field(j, "initial", file), nodes.size(), file);
    return s;
}

Counterstrategy counterstrategy_from_json(const Gr1Spec& spec, const nlohmann::json& j, const std::string& file) {
    if (!j.is_object() || j.value("schema", "") != "gr1x-counterstrategy/1")
        bad(file, "schema is not gr1x-counterstrategy/1");
    Counterstrategy c;
    const auto& nodes = field(j, "nodes", file);
    if (!nodes.is_array()) bad(file, "'nodes' must be an array");
    for (const auto& n : nodes) {
        CounterNode q;
        q.state = valuation_from_json(spec, field(n, "state", file), file, std::nullopt);
        q.env_goal = count_field(n, "env_goal", file);
        q.sys_goal = count_field(n, "sys_goal", file);
        q.input = valuation_from_json(spec, field(n, "input", file), file, Player::Env);
        q.deadlock = flag_field(n, "deadlock", file);
        q.successors = ids_from_json(field(n, "successors", file), nodes.size(), file);
        c.nodes.push_back(std::move(q));
    }
    c.initial = ids_from_json(field(j, "initial", file), nodes.size(), file);
    return c;
}

std::string strategy_to_dot(const Gr1Spec& spec, const Strategy& s) {
    std::ostringstream out;
    out << "digraph strategy {\n  node [shape=box, fontsize=10];\n";
    for (size_t q = 0; q < s.nodes.size(); ++q)
        out << "  n" << q << " [label=\"" << q << " (goal " << s.nodes[q].goal << ")\\n"
            << dot_escape(valuation_text(spec, s.nodes[q].state)) << "\"];\n";
    for (const uint32_t q : s.initial) out << "  start" << q << " [shape=point]; start" << q << " -> n" << q << ";\n";
    for (size_t q = 0; q < s.nodes.size(); ++q)
        for (const uint32_t t : s.nodes[q].successors) out << "  n" << q << " -> n" << t << ";\n";
    out << "}\n";
    return out.str();
}

std::string counterstrategy_to_dot(const Gr1Spec& spec, const Counterstrategy& c) {
    std::ostringstream out;
    out << "digraph counterstrategy {\n  node [shape=box, fontsize=10];\n";
    for (size_t q = 0; q < c.nodes.size(); ++q) {
        const CounterNode& n = c.nodes[q];
        out << "  n" << q << " [label=\"" << q << " (i=" << n.env_goal << ", prevents goal " << n.sys_goal << ")\\n"
            << dot_escape(valuation_text(spec, n.state))
            << "\\ninput: " << dot_escape(valuation_text(spec, n.input, Player::Env)) << "\""
            << (n.deadlock ? ", color=red, penwidth=2" : "") << "];\n";
    }
    for (const uint32_t q : c.initial) out << "  start" << q << " [shape=point]; start" << q << " -> n" << q << ";\n";
    for (size_t q = 0; q < c.nodes.size(); ++q)
        for (const uint32_t t : c.nodes[q].successors) out << "  n" << q << " -> n" << t << ";\n";
    out << "}\n";
    return out.str();
}

}  // namespace gr1x
