// gr1x parse: the specification as gr1x reads it, every conjunct with its provenance.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/common.h"
#include "spec/text_file.h"

namespace gr1x::cli {

namespace {

std::string domain_text(const Variable& v) {
    switch (v.type) {
        case VarType::Boolean: return "boolean";
        case VarType::Integer: return std::to_string(v.lo) + "..." + std::to_string(v.hi);
        case VarType::Enum: {
            std::string s = "{";
            for (size_t k = 0; k < v.labels.size(); ++k) s += (k ? ", " : "") + v.labels[k];
            return s + "}";
        }
    }
    return "?";
}

std::vector<std::string> labels_of(const Workspace& ws, const std::vector<uint32_t>& pieces, bool ltlmop) {
    std::vector<std::string> out;
    for (const uint32_t p : pieces) out.push_back(ltlmop ? ws.pieces[p].ltlmop_name : ws.pieces[p].label);
    return out;
}

std::vector<uint32_t> free_space(const Workspace& ws) {
    std::vector<uint32_t> out;
    for (uint32_t p = 0; p < ws.pieces.size(); ++p)
        if (ws.pieces[p].regions.empty()) out.push_back(p);
    return out;
}

std::string_view kind_name(RegionKind k) {
    return k == RegionKind::Room ? "region" : k == RegionKind::Locative ? "locative" : "obstacle";
}

// The map: each region as the pieces the location ranges over (and as LTLMoP names them).
nlohmann::json workspace_json(const Workspace& ws) {
    nlohmann::json regions = nlohmann::json::array();
    for (const Region& r : ws.regions)
        regions.push_back({{"name", r.name},
                           {"kind", kind_name(r.kind)},
                           {"pieces", labels_of(ws, r.pieces, false)},
                           {"ltlmop_pieces", labels_of(ws, r.pieces, true)}});
    nlohmann::json pieces = nlohmann::json::array();
    for (uint32_t p = 0; p < ws.pieces.size(); ++p)
        pieces.push_back({{"label", ws.pieces[p].label},
                          {"where", ws.describe(p)},
                          {"ltlmop_name", ws.pieces[p].ltlmop_name},
                          {"ltlmop_index", ws.pieces[p].ltlmop_index},
                          {"neighbours", labels_of(ws, ws.neighbours(p), false)}});
    return {{"decomposed", ws.decomposed}, {"regions", regions}, {"pieces", pieces}};
}

void print_workspace(const Workspace& ws) {
    std::cout << "\nmap (" << ws.pieces.size() << " pieces"
              << (ws.decomposed ? ", decomposed as LTLMoP does" : ", one per region") << "):\n";
    const auto line = [&ws](const std::string& name, const std::vector<uint32_t>& pieces) {
        std::cout << "  " << name << " = " << (pieces.empty() ? "(nothing)" : join(labels_of(ws, pieces, false), ", "));
        if (ws.decomposed) std::cout << "    # RegionMapping: " << join(labels_of(ws, pieces, true), ", ");
        std::cout << "\n";
    };
    for (const Region& r : ws.regions)
        if (r.kind != RegionKind::Obstacle) line(r.name, r.pieces);
    if (ws.decomposed) line("free space", free_space(ws));
    for (const Region& r : ws.regions)
        if (r.kind == RegionKind::Obstacle) std::cout << "  " << r.name << ": obstacle\n";
}

nlohmann::json spec_json(const Gr1Spec& spec) {
    nlohmann::json vars = nlohmann::json::array();
    for (const auto& v : spec.variables)
        vars.push_back(
            {{"name", v.name}, {"player", v.player == Player::Env ? "env" : "sys"}, {"domain", domain_text(v)}});
    nlohmann::json parts = nlohmann::json::object();
    for (const Part p : kAllParts) {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& c : spec.part(p)) {
            const auto& pr = c.provenance;
            list.push_back({{"formula", to_string(c.formula, spec.variables)},
                            {"part", part_name(pr.part)},
                            {"origin", origin_name(pr.origin)},
                            {"file", pr.pos.file},
                            {"line", pr.pos.line},
                            {"column", pr.pos.column},
                            {"sentence", pr.sentence},
                            {"index", pr.index},
                            {"region", pr.region},
                            {"name", pr.name},
                            {"via", pr.via}});
        }
        parts[std::string(part_name(p))] = list;
    }
    nlohmann::json out{{"source", spec.source},
                       {"format", input_format_name(spec.format)},
                       {"init", init_semantics_name(spec.init)},
                       {"variables", vars},
                       {"parts", parts},
                       {"warnings", spec.warnings}};
    if (spec.workspace) out["workspace"] = workspace_json(*spec.workspace);
    return out;
}

// "[user, line 4:1, #1]": the origin, where the conjunct was written (the file only when it is
// not the spec itself, the column when known) and its index among its sentence's conjuncts.
std::string provenance_tag(const Gr1Spec& spec, const Provenance& pr) {
    std::string tag = "[" + std::string(origin_name(pr.origin));
    if (pr.origin == Origin::Topology) tag += " of " + pr.region;
    if (pr.pos.line > 0) {
        tag += ", " + (pr.pos.file == spec.source ? std::string("line ") : pr.pos.file + ":") +
               std::to_string(pr.pos.line);
        if (pr.pos.column > 0) tag += ":" + std::to_string(pr.pos.column);
    }
    if (pr.origin == Origin::User) tag += ", #" + std::to_string(pr.index);
    return tag + "]";
}

void print_text(const Gr1Spec& spec) {
    std::cout << "source: " << spec.source << "\nformat: " << input_format_name(spec.format)
              << ", initial semantics: " << init_semantics_name(spec.init) << "\n\nvariables:\n";
    for (const auto& v : spec.variables)
        std::cout << "  " << (v.player == Player::Env ? "env " : "sys ") << v.name << " : " << domain_text(v) << "\n";
    if (spec.workspace) print_workspace(*spec.workspace);
    for (const Part p : kAllParts) {
        std::cout << "\n" << part_name(p) << " (" << spec.part(p).size() << "):\n";
        for (const auto& c : spec.part(p)) {
            const auto& pr = c.provenance;
            std::cout << "  " << provenance_tag(spec, pr) << " " << to_string(c.formula, spec.variables);
            if (pr.origin == Origin::User && !pr.sentence.empty()) std::cout << "    # " << pr.sentence;
            if (!pr.via.empty()) std::cout << "    # via " << pr.via;
            std::cout << "\n";
        }
    }
}

}  // namespace

Command add_parse(CLI::App& app) {
    auto* cmd =
        app.add_subcommand("parse", "Print the variables and the six parts with the provenance of each conjunct");
    cmd->footer("Example: gr1x parse examples/hallway/hallway_livelock.spec --json");
    auto o = std::make_shared<CommonOptions>();
    add_common_options(*cmd, *o, false);
    return {cmd, [o] {
                const Gr1Spec spec = load(*o);
                if (o->json)
                    std::cout << json_text(spec_json(spec)) << "\n";
                else
                    print_text(spec);
                return kOk;
            }};
}

}  // namespace gr1x::cli
