#include "explain/html_report.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "explain/html_parts.h"
#include "explain/html_script.h"
#include "explain/repair_report.h"
#include "explain/report.h"
#include "explain/sentence_words.h"
#include "graph/preventing_cycles.h"
#include "graph/strategy_graph.h"
#include "solver/export/strategy_export.h"
#include "spec/text_file.h"

namespace gr1x {

namespace {

using html::escape;

// The variables of one player that are on (Booleans) or their values, the region left out.
std::vector<std::string> values_of(const Gr1Spec& spec, const Valuation& v, Player who) {
    std::vector<std::string> out;
    for (size_t k = 0; k < spec.variables.size() && k < v.size(); ++k) {
        const Variable& var = spec.variables[k];
        if (var.player != who || var.role == VarRole::Location) continue;
        if (var.type == VarType::Boolean) {
            if (v[k] != 0) out.push_back(var.name);
        } else {
            out.push_back(var.name + "=" + var.value_name(v[k]));
        }
    }
    return out;
}

// The piece the robot is at, if the spec has a map.
std::optional<uint32_t> piece_of(const Gr1Spec& spec, const Valuation& state) {
    if (!spec.workspace || spec.workspace->location_var >= state.size()) return std::nullopt;
    const int32_t r = state[spec.workspace->location_var];
    if (r < 0 || static_cast<size_t>(r) >= spec.workspace->pieces.size()) return std::nullopt;
    return static_cast<uint32_t>(r);
}

// "from kitchen" for a topology conjunct (its piece in the user's words).
TrapStep step_of(const Gr1Spec& spec, const Valuation& state, const Valuation& input, std::optional<uint32_t> node) {
    TrapStep s;
    s.node = node;
    s.state = state;
    s.input = input;
    if (const auto k = piece_of(spec, state)) {
        s.region = spec.workspace->pieces[*k].label;
        s.where = spec.workspace->describe(*k);
    }
    s.sensors = values_of(spec, state, Player::Env);
    s.actions = values_of(spec, state, Player::Sys);
    s.next_inputs = values_of(spec, input, Player::Env);
    return s;
}

std::vector<std::string> constraint_texts(const Gr1Spec& spec, const std::vector<uint32_t>& safety) {
    std::vector<std::string> out;
    for (const uint32_t k : safety) {
        const Provenance& p = spec.part(Part::SysTrans).at(k).provenance;
        std::string text = p.origin == Origin::User       ? "line " + std::to_string(p.pos.line) + ": " + p.sentence
                           : p.origin == Origin::Topology ? "the map: " + topology_words(spec, p.region)
                                                          : "generated: " + p.sentence;
        if (std::find(out.begin(), out.end(), text) == out.end()) out.push_back(std::move(text));
    }
    return out;
}

// join(), or `none` for no item.
std::string joined(const std::vector<std::string>& xs, const std::string& sep, const std::string& none) {
    return xs.empty() ? none : join(xs, sep);
}

std::optional<uint32_t> deadlock_node(const Counterstrategy* cs, const DeadlockCase& d) {
    if (cs == nullptr) return std::nullopt;
    for (uint32_t q = 0; q < cs->nodes.size(); ++q) {
        const CounterNode& n = cs->nodes[q];
        if (n.deadlock && n.state == d.state && n.input == d.input) return q;
    }
    return std::nullopt;
}

Trap deadlock_trap(const Gr1Spec& spec, const Explanation& e, const HtmlOptions& o) {
    Trap t;
    t.kind = "deadlock";
    const Counterstrategy* cs = e.result.counterstrategy ? &*e.result.counterstrategy : nullptr;
    std::set<std::string> inputs;
    for (const DeadlockCase& d : e.deadlocks) {
        if (t.steps.size() >= o.max_steps) {
            t.truncated = true;
            break;
        }
        TrapStep s = step_of(spec, d.state, d.input, deadlock_node(cs, d));
        s.constraints = constraint_texts(spec, d.safety);
        inputs.insert(joined(s.next_inputs, " and ", "nothing"));
        t.steps.push_back(std::move(s));
    }
    t.inputs_used.assign(inputs.begin(), inputs.end());
    return t;
}

// The strongly connected part of Q_goal that holds the trap's first node, walked.
Cycle trap_walk(const Counterstrategy& cs, uint32_t goal, uint32_t first) {
    const NodeGraph g = counterstrategy_graph(cs);
    for (const auto& scc : strong_components_within(g, nodes_with_sys_goal(cs, goal)))
        if (std::binary_search(scc.begin(), scc.end(), first)) return covering_walk(g, scc, scc.front());
    return {};
}

Trap livelock_trap(const Gr1Spec& spec, const Explanation& e, const HtmlOptions& o) {
    Trap t;
    if (!e.result.counterstrategy || !e.goal || e.trap_nodes.empty()) return t;
    const Counterstrategy& cs = *e.result.counterstrategy;
    t.kind = "livelock";
    std::set<std::string> inputs;
    for (const uint32_t q : trap_walk(cs, *e.goal, e.trap_nodes.front())) {
        if (t.steps.size() >= o.max_steps) {
            t.truncated = true;
            break;
        }
        t.steps.push_back(step_of(spec, cs.nodes[q].state, cs.nodes[q].input, q));
        inputs.insert(joined(t.steps.back().next_inputs, " and ", "nothing"));
    }
    t.inputs_used.assign(inputs.begin(), inputs.end());
    return t;
}

// ---- the page ----------------------------------------------------------------------

std::string goal_title(const Gr1Spec& spec, uint32_t k) {
    const auto& goals = spec.part(Part::SysGoals);
    if (k >= goals.size()) return "goal " + std::to_string(k);
    const Provenance& p = goals[k].provenance;
    std::string s = "goal " + std::to_string(k) + ": " + p.sentence;
    if (p.pos.line > 0) s += " (line " + std::to_string(p.pos.line) + ")";
    return s;
}

std::string node_tooltip(const Gr1Spec& spec, uint32_t q, const Valuation& state, const Valuation* input) {
    std::string s = "node " + std::to_string(q) + ": " + valuation_text(spec, state);
    if (input) s += "\nnext input: " + valuation_text(spec, *input, Player::Env);
    return s;
}

// "prevents goal ..." / "pursues goal ..." for the goals 0 .. (largest goal of `nodes`).
template <typename Node, typename Goal>
std::vector<std::string> goal_group_titles(const Gr1Spec& spec, const std::vector<Node>& nodes, Goal goal,
                                           const std::string& verb) {
    uint32_t groups = 0;
    for (const auto& n : nodes) groups = std::max(groups, goal(n) + 1);
    std::vector<std::string> titles;
    for (uint32_t k = 0; k < groups; ++k) titles.push_back(verb + " " + goal_title(spec, k));
    return titles;
}

html::GroupedGraph counterstrategy_view(const Gr1Spec& spec, const Counterstrategy& cs, const Explanation& e,
                                        const HtmlOptions& o) {
    html::GroupedGraph g;
    g.noun = "counterstrategy";
    g.group_titles = goal_group_titles(
        spec, cs.nodes, [](const CounterNode& n) { return n.sys_goal; }, "prevents");
    const std::set<uint32_t> trap(e.trap_nodes.begin(), e.trap_nodes.end());
    const std::set<uint32_t> initial(cs.initial.begin(), cs.initial.end());
    for (uint32_t q = 0; q < cs.nodes.size(); ++q) {
        const CounterNode& n = cs.nodes[q];
        g.nodes.push_back({n.state, n.sys_goal, n.deadlock, false, trap.count(q) > 0, initial.count(q) > 0,
                           node_tooltip(spec, q, n.state, &n.input), n.successors});
    }
    if (cs.nodes.size() > o.max_drawn_nodes) return g;  // the grouped view needs no cycles
    const NodeGraph graph = counterstrategy_graph(cs);
    for (const uint32_t k : prevented_goals(cs))
        for (const auto& scc : strong_components_within(graph, nodes_with_sys_goal(cs, k)))
            if (scc.size() > 1 || boost::edge(scc.front(), scc.front(), graph).second)
                for (const uint32_t q : scc) g.nodes[q].cycle = true;
    return g;
}

html::GroupedGraph controller_view(const Gr1Spec& spec, const Strategy& s) {
    html::GroupedGraph g;
    g.noun = "controller";
    g.group_titles = goal_group_titles(
        spec, s.nodes, [](const StrategyNode& n) { return n.goal; }, "pursues");
    const std::set<uint32_t> initial(s.initial.begin(), s.initial.end());
    for (uint32_t q = 0; q < s.nodes.size(); ++q) {
        const StrategyNode& n = s.nodes[q];
        g.nodes.push_back({n.state, n.goal, false, false, false, initial.count(q) > 0,
                           node_tooltip(spec, q, n.state, nullptr), n.successors});
    }
    return g;
}

// With `roles` each line is classed and tagged by its role in the core; without, by its part
// (a controller has no core: environment lines are assumptions, the robot's are plain).
std::string spec_lines_html(const std::vector<MarkedLine>& lines, const std::string& id, const std::string& title,
                            bool roles = true) {
    std::ostringstream out;
    out << "<div class=\"speccol\" id=\"" << id << "\"><h3>" << escape(title) << "</h3>\n";
    for (const MarkedLine& m : lines) {
        const std::string role = roles ? std::string(line_role_name(m.role)) : std::string(part_title(m.part));
        const std::string cls = !roles                   ? (is_env(m.part) ? "assumption" : "plain")
                                : role == "not involved" ? "uninvolved"
                                                         : role;
        out << "<div class=\"line " << cls << "\" data-line=\"" << m.line << "\" title=\"" << escape(role)
            << "\"><span class=\"ln\">" << m.line << "</span><span class=\"txt\">" << escape(m.text)
            << "</span><span class=\"tag\">" << escape(role) << "</span></div>\n";
    }
    out << "</div>\n";
    return out.str();
}

const char* kLegend =
    "<p class=\"legend\"><span class=\"line core\">core</span> <span class=\"line goal\">goal that cannot be "
    "reached</span> <span class=\"line context\">context (where the trap springs)</span> <span class=\"line "
    "assumption\">environment assumption</span> <span class=\"line uninvolved\">not involved</span></p>\n";

std::string spec_section(const Gr1Spec& spec, const Explanation* e) {
    std::ostringstream out;
    const CoreSet none;
    const bool core = e != nullptr && e->explained;
    out << "<section id=\"spec\"><h2>The specification</h2>\n" << (core ? kLegend : "") << "<div class=\"columns\">\n";
    out << spec_lines_html(marked_lines(spec, core ? e->core : none), "spec-core",
                           core ? "The unrealizable core (" + e->method + " method)" : "Sentences", core);
    if (core && e->coarse)
        out << spec_lines_html(marked_lines(spec, *e->coarse), "spec-coarse", "The earlier, coarse highlighting");
    out << "</div></section>\n";
    return out.str();
}

std::string list_html(const std::vector<std::string>& xs, const std::string& none) {
    return "<span class=\"vals\">" + escape(joined(xs, ", ", none)) + "</span>";
}

std::string step_html(const TrapStep& s, size_t index, const std::string& key, const std::string& kind) {
    std::ostringstream out;
    const std::string where = s.where.empty() ? key : s.where;
    const std::string callout = kind == "deadlock" ? "deadlock: senses " + joined(s.next_inputs, " and ", "nothing")
                                                   : "senses " + joined(s.sensors, " and ", "nothing");
    out << "<li class=\"step\" data-key=\"" << escape(key) << "\" data-node=\""
        << (s.node ? std::to_string(*s.node) : std::string()) << "\" data-callout=\"" << escape(callout) << "\""
        << (index == 0 ? "" : " hidden") << ">\n<div><b>step " << index + 1 << "</b>";
    if (s.node)
        out << " (node " << *s.node << ")";
    else if (kind == "deadlock")
        out << " (a deadlock of the safety game, goals set aside)";
    out << ": the robot is " << (s.region.empty() ? "in state " : "in ") << "<span class=\"where\">" << escape(where)
        << "</span></div>\n<div>sensors: " << list_html(s.sensors, "none on")
        << "</div>\n<div>actions: " << list_html(s.actions, "none on")
        << "</div>\n<div>the environment next senses: " << list_html(s.next_inputs, "nothing") << "</div>\n";
    if (!s.constraints.empty()) {
        out << "<div>no move satisfies these together:</div><ul class=\"constraints\">";
        for (const auto& c : s.constraints) out << "<li>" << escape(c) << "</li>";
        out << "</ul>\n";
    }
    out << "</li>\n";
    return out.str();
}

std::string trap_section(const Trap& t, const std::vector<std::string>& keys) {
    if (t.kind.empty() || t.steps.empty()) return "";
    std::ostringstream out;
    out << "<section id=\"trap\"><h2>The trap: " << escape(t.kind) << "</h2>\n<p>"
        << (t.kind == "livelock" ? "The environment holds the robot in this cycle forever; it plays: "
                                 : "The environment forces the robot into a state where no move is legal; it "
                                   "plays: ")
        << escape(joined(t.inputs_used, "; ", "nothing")) << ".</p>\n"
        << "<div class=\"controls\"><button id=\"prev\" type=\"button\">&#9664; previous</button> "
        << "<button id=\"play\" type=\"button\">play</button> "
        << "<button id=\"next\" type=\"button\">next &#9654;</button> <span id=\"counter\">step 1 of " << t.steps.size()
        << "</span></div>\n<ol id=\"steps\">\n";
    for (size_t k = 0; k < t.steps.size(); ++k) out << step_html(t.steps[k], k, keys.at(k), t.kind);
    out << "</ol>\n";
    if (t.truncated) out << "<p class=\"note\">(only the first " << t.steps.size() << " steps are shown)</p>\n";
    out << "</section>\n";
    return out.str();
}

std::string witness_section(const Gr1Spec& spec, const Explanation& e) {
    std::ostringstream out;
    out << "<section id=\"verdict\"><h2>Verdict</h2>\n";
    if (e.result.diagnosis) {
        out << "<p class=\"summary\">" << escape(e.result.diagnosis->summary) << "</p>\n<ul>";
        for (const auto& f : e.result.diagnosis->findings) out << "<li>" << escape(f) << "</li>";
        out << "</ul>\n";
    } else {
        out << "<p class=\"summary\">" << (e.result.realizable ? "realizable" : "unrealizable") << "</p>\n";
    }
    if (e.explained) {
        out << "<ul class=\"witness\">";
        for (const auto& w : witness(spec, e)) out << "<li>" << escape(w) << "</li>";
        out << "</ul>\n<p class=\"note\">Core found by the " << escape(e.method) << " method"
            << (e.verified ? ", verified by realizability" : ", NOT verified") << ".</p>\n";
    }
    out << "</section>\n";
    return out.str();
}

std::string page(const Gr1Spec& spec, const std::string& title, const std::string& body) {
    std::ostringstream out;
    out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escape(title)
        << "</title>\n<style>\n"
        << html::kStyle << "</style>\n</head>\n<body>\n<header><h1>" << escape(title) << "</h1><p class=\"file\">"
        << escape(std::filesystem::path(spec.source).filename().string()) << "</p></header>\n"
        << body << "<pre id=\"selftest\" hidden></pre>\n<script>\n"
        << html::kScript << "</script>\n</body>\n</html>\n";
    return out.str();
}

html::MapDrawing map_of(const Gr1Spec& spec, const html::GroupedGraph& g, const Trap& t, const HtmlOptions& o) {
    if (spec.workspace && spec.workspace->has_geometry()) return html::workspace_map(*spec.workspace, t);
    return html::state_map(spec, g, t, o.max_drawn_nodes);
}

std::string map_section(const Gr1Spec& spec, const html::MapDrawing& m) {
    const bool regions = spec.workspace && spec.workspace->has_geometry();
    return std::string("<section id=\"map-section\"><h2>") +
           (regions ? "The workspace" : "The states (laid out by multidimensional scaling)") + "</h2>\n" + m.svg +
           "</section>\n";
}

std::string graph_section(const html::GroupedGraph& g, const HtmlOptions& o) {
    return "<section id=\"graph-section\"><h2>The " + g.noun + "</h2>\n" +
           html::strategy_graph_svg(g, o.max_drawn_nodes) + "</section>\n";
}

// The map keys where a repair acts: an environment goal where the trap holds its input, a
// removed sentence everywhere, an added assumption where its situations can hold.
std::vector<std::string> repair_keys(const Repair& r, const html::MapDrawing& m) {
    std::vector<std::string> out;
    if (r.kind == RepairKind::EnvGoal) {
        for (const std::string& k : m.step_keys)
            if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
        return out;
    }
    if (r.kind == RepairKind::DropGuarantee) {
        for (const html::Place& p : m.places) out.push_back(p.key);
        return out;
    }
    return html::situation_keys(m, r.situations);
}

std::string where_text(const Repair& r, size_t keys, size_t places) {
    const std::string n = std::to_string(keys) + " of the " + std::to_string(places) + " places on the map";
    if (r.kind == RepairKind::EnvGoal) return "where the trap holds it (" + n + "), outlined in green";
    if (r.kind == RepairKind::DropGuarantee) return "everywhere (" + n + ")";
    if (r.kind == RepairKind::WeakenGuarantee)
        return "the robot's rule no longer binds in " + n + ", outlined in green";
    return "it restricts the environment in " + n + ", outlined in green";
}

std::string fix_html(const Repair& r, size_t index, const html::MapDrawing& m) {
    const std::vector<std::string> keys = repair_keys(r, m);
    std::ostringstream out;
    out << "<li class=\"fix\" data-keys=\"" << escape(nlohmann::json(keys).dump()) << "\"><label><input type=\"radio\" "
        << "name=\"fix\" value=\"" << index << "\"" << (index == 0 ? " checked" : "") << "> <b>["
        << repair_kind_name(r.kind) << "]</b> " << escape(r.summary) << "</label>\n";
    for (const FileEdit& ed : r.edits)
        out << "<div class=\"edit\">" << (ed.remove ? "remove " + edit_lines_text(ed) : "add") << ": <code>"
            << escape(ed.text) << "</code></div>\n";
    out << "<div class=\"cost\">cost: " << escape(r.cost)
        << "</div>\n<div class=\"acts\">on the map: " << escape(where_text(r, keys.size(), m.places.size()))
        << "</div></li>\n";
    return out.str();
}

std::string fixes_section(const RepairSearch& s, const html::MapDrawing& m) {
    std::ostringstream out;
    out << "<section id=\"fixes\"><h2>How to fix it</h2>\n<p>" << s.repairs.size() << " verified repair"
        << (s.repairs.size() == 1 ? "" : "s") << " (" << s.candidates
        << " candidates checked: each edited file, read back, is realizable and not vacuously so). "
        << (s.repairs.empty() ? ""
                              : "Choose one to see on the map where it acts; apply it with <code>gr1x repair "
                                "FILE --apply K -o OUT</code>.")
        << "</p>\n<ol id=\"fix-list\">\n";
    for (size_t k = 0; k < s.repairs.size(); ++k) out << fix_html(s.repairs[k], k, m);
    out << "</ol></section>\n";
    return out.str();
}

}  // namespace

Trap trap_of(const Gr1Spec& spec, const Explanation& e, const HtmlOptions& options) {
    if (!e.explained) return {};
    if (!e.deadlocks.empty()) return deadlock_trap(spec, e, options);
    return livelock_trap(spec, e, options);
}

std::string html_report(const Gr1Spec& spec, const Explanation& e, const HtmlOptions& options,
                        const RepairSearch* fixes) {
    const Trap t = trap_of(spec, e, options);
    html::GroupedGraph g;
    if (e.result.counterstrategy) g = counterstrategy_view(spec, *e.result.counterstrategy, e, options);
    const html::MapDrawing m = map_of(spec, g, t, options);
    std::string body = witness_section(spec, e) + "<div class=\"columns\">" + map_section(spec, m) +
                       trap_section(t, m.step_keys) + "</div>\n" + (fixes ? fixes_section(*fixes, m) : "") +
                       spec_section(spec, &e);
    if (!g.nodes.empty()) body += graph_section(g, options);
    return page(spec, std::string("gr1x: ") + (e.result.realizable ? "realizable" : "why there is no controller"),
                body);
}

uint64_t html_controller_report_bytes(const Gr1Spec& spec, const Strategy& s) {
    uint64_t names = 0;  // a tooltip: the node, its goal and its valuation
    for (const Variable& v : spec.variables) names += v.name.size() + 8;
    return bytes_of(s) + s.nodes.size() * (sizeof(html::GraphNode) + 64 + names);
}

std::string html_controller_report(const Gr1Spec& spec, const Strategy& s, const HtmlOptions& options) {
    const html::GroupedGraph g = controller_view(spec, s);
    const html::MapDrawing m = map_of(spec, g, Trap{}, options);
    const std::string body =
        "<section id=\"verdict\"><h2>Verdict</h2><p class=\"summary\">realizable: the "
        "controller below satisfies the specification</p></section>\n" +
        map_section(spec, m) + spec_section(spec, nullptr) + graph_section(g, options);
    return page(spec, "gr1x: the controller", body);
}

}  // namespace gr1x
