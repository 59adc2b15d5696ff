#include "spec/ltlmop/ltlmop_reader.h"

#include <filesystem>

#include "spec/ltlmop/ltl_spec.h"
#include "spec/ltlmop/map_workspace.h"
#include "spec/ltlmop/region_list.h"
#include "spec/ltlmop/regions_file.h"
#include "spec/ltlmop/spec_file.h"
#include "spec/ltlmop/structured_english.h"
#include "spec/ltlmop/text_util.h"
#include "spec/ltlmop/topology.h"
#include "spec/ltlmop/vocabulary.h"
#include "spec/text_file.h"

namespace gr1x::ltlmop {

namespace {

void check_parser(const SpecFile& f) {
    if (f.options.parser == "structured" || f.options.parser == "ltl") return;
    throw SourceError(f.options.parser_pos, "parser '" + printable(f.options.parser) + "' is not supported yet",
                      "gr1x reads structured English ('parser: structured') and LTLMoP's LTL ('parser: ltl')");
}

RegionsFile load_regions(const SpecFile& f, const FileReader& read_file) {
    const std::string path = region_file_path(f);
    const std::optional<std::string> text = read_file(path);
    if (!text)
        throw SourceError(f.region_file_pos, "the region file '" + path + "' does not exist or cannot be read",
                          "RegionFile is a path relative to the folder of the .spec file");
    return parse_regions_file(*text, path);
}

void add_props(const std::vector<Proposition>& props, PropKind kind, Player player, VarRole role,
               const RobotRegions& regions, Gr1Spec& spec, Vocabulary& vocab) {
    for (const auto& p : props) {
        for (const auto& r : regions.names)
            if (r == p.name)
                throw SourceError(p.pos, "'" + p.name + "' is both a region and a " + std::string(kind_name(kind)),
                                  "rename one of them");
        if (!p.enabled) {
            vocab.add_unusable(p.name, {"is a disabled " + std::string(kind_name(kind)),
                                        "enable it with '" + p.name + ", 1' in the spec's settings"});
            continue;
        }
        Variable v = Variable::boolean(p.name, player, role);
        v.declared_at = p.pos;
        const uint32_t var = spec.add_variable(std::move(v));
        vocab.add(Prop{p.name, kind, var, {}});
    }
}

void add_unusable_regions(const RegionsFile& map, Vocabulary& vocab) {
    for (uint32_t i = 0; i < map.regions.size(); ++i) {
        const std::string& name = map.regions[i].name;
        if (is_boundary(name))
            vocab.add_unusable(name, {"is the boundary of the workspace, not a region the robot can be in",
                                      "name one of the regions inside it"});
        else if (map.is_obstacle(i))
            vocab.add_unusable(name, {"is an obstacle, not a region the robot can be in",
                                      "remove it from Obstacles in " + map.path + " to make it a region"});
    }
}

// The regions (rooms first, then locative areas, as in the workspace) as propositions over
// the location variable, whose values are the workspace's pieces.
void add_regions(const MapWorkspace& mw, size_t rooms, Vocabulary& vocab) {
    const auto values_of = [&mw](size_t i) {
        const auto& p = mw.workspace.regions[i].pieces;
        return std::vector<int32_t>(p.begin(), p.end());
    };
    for (size_t i = 0; i < rooms; ++i)
        vocab.add(Prop{mw.workspace.regions[i].name, PropKind::Region, vocab.location_var(), values_of(i)});
    for (size_t k = 0; k < mw.locatives.size(); ++k)
        for (const auto& n : mw.locatives[k].phrases())
            vocab.add(Prop{n, PropKind::Region, vocab.location_var(), values_of(rooms + k)});
}

Vocabulary declare(const SpecFile& f, const RegionsFile& map, const RobotRegions& regions, const MapWorkspace& mw,
                   Gr1Spec& spec) {
    Vocabulary vocab;
    add_props(f.sensors, PropKind::Sensor, Player::Env, VarRole::Sensor, regions, spec, vocab);
    add_props(f.actions, PropKind::Action, Player::Sys, VarRole::Action, regions, spec, vocab);
    add_props(f.customs, PropKind::Custom, Player::Sys, VarRole::Custom, regions, spec, vocab);
    std::vector<std::string> labels;
    for (const Piece& p : mw.workspace.pieces) labels.push_back(p.label);
    Variable loc = Variable::enumeration("region", Player::Sys, labels, VarRole::Location);
    loc.declared_at = SourcePos{map.path, map.regions_line, 1};
    vocab.set_location_var(spec.add_variable(std::move(loc)));
    add_regions(mw, regions.size(), vocab);
    add_unusable_regions(map, vocab);
    return vocab;
}

void add_option_warnings(const SpecFile& f, Gr1Spec& spec) {
    if (f.options.fastslow)
        spec.warnings.push_back(SourcePos{f.path, 0, 0}.to_string() +
                                ": warning: 'fastslow' is ignored; gr1x solves the ordinary GR(1) game");
}

}  // namespace

Gr1Spec parse_ltlmop(std::string_view spec_text, const std::string& spec_path, const FileReader& read_file) {
    const SpecFile f = parse_spec_file(spec_text, spec_path);
    check_parser(f);
    const RegionsFile map = load_regions(f, read_file);
    Gr1Spec spec;
    spec.format = InputFormat::Ltlmop;
    spec.init = InitSemantics::All;
    spec.source = spec_path;
    spec.warnings = f.warnings;
    add_option_warnings(f, spec);
    const RobotRegions regions = robot_regions(map);
    MapWorkspace mw = build_workspace(map, regions, f, spec.warnings);
    const Vocabulary vocab = declare(f, map, regions, mw, spec);
    mw.workspace.location_var = vocab.location_var();
    if (f.options.parser == "ltl")
        translate_ltl(f.spec, spec_path, vocab, mw.workspace, spec);
    else
        translate_structured_english(f.spec, spec_path, vocab, spec);
    spec.workspace = std::move(mw.workspace);
    for (auto& c : topology_conjuncts(*spec.workspace, map)) spec.part(Part::SysTrans).push_back(std::move(c));
    validate(spec, false);
    return spec;
}

std::optional<std::string> read_region_file_from_disk(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::nullopt;
    return read_text_file(path, SourcePos{path, 0, 0});
}

Gr1Spec read_ltlmop(const std::string& spec_path) {
    return parse_ltlmop(read_text_file(spec_path, SourcePos{spec_path, 0, 0}), spec_path, read_region_file_from_disk);
}

}  // namespace gr1x::ltlmop
