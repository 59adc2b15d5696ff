#include "spec/ltlmop/region_list.h"

#include <map>

#include "spec/ltlmop/text_util.h"
#include "spec/text_file.h"

namespace gr1x::ltlmop {

bool is_boundary(const std::string& name) { return iequals(name, "boundary"); }

namespace {

// Why a non-identity mapping cannot be followed.
std::string cannot(const std::string& why) {
    return why +
           ", so gr1x cannot redo LTLMoP's decomposition; give the map a 'boundary' region and polygons, "
           "or make its regions the pieces";
}

void check_entry(const MappingEntry& e, const RegionsFile& map, const RobotRegions& robot, const std::string& why) {
    const std::string& name = e.region;
    if (iequals(name, "others")) {
        if (!e.pieces.empty())
            throw SourceError(
                e.pos, "RegionMapping gives 'others' (free space no region covers) the pieces " + join(e.pieces, ", "),
                cannot(why));
        return;
    }
    if (name.find('$') != std::string::npos)
        throw SourceError(e.pos, "RegionMapping has the locative area '" + printable(name) + "'", cannot(why));
    bool known = false;
    for (const auto& n : robot.names) known = known || n == name;
    if (!known) {
        const auto i = map.find(name);
        const std::string what = !i                                  ? "which is not a region of " + map.path
                                 : is_boundary(map.regions[*i].name) ? "which is the workspace boundary"
                                                                     : "which is an obstacle";
        throw SourceError(e.pos, "RegionMapping names '" + printable(name) + "', " + what,
                          "the map was changed after the spec was last compiled; fix or remove the RegionMapping");
    }
    if (e.pieces.size() != 1)
        throw SourceError(e.pos,
                          "region '" + name + "' is mapped to " + std::to_string(e.pieces.size()) + " pieces (" +
                              join(e.pieces, ", ") + ")",
                          cannot(why));
}

void check_mapping(const SpecFile& spec, const RegionsFile& map, const RobotRegions& robot, const std::string& why) {
    std::map<std::string, const MappingEntry*> by_piece;
    std::map<std::string, const MappingEntry*> by_region;
    for (const auto& e : spec.region_mapping) {
        check_entry(e, map, robot, why);
        if (iequals(e.region, "others")) continue;
        if (const auto [it, fresh] = by_region.emplace(e.region, &e); !fresh)
            throw SourceError(e.pos, "RegionMapping lists '" + e.region + "' twice");
        if (const auto [it, fresh] = by_piece.emplace(e.pieces[0], &e); !fresh)
            throw SourceError(e.pos,
                              "regions '" + it->second->region + "' and '" + e.region + "' share the piece " +
                                  e.pieces[0] + " (they overlap)",
                              cannot(why));
    }
    for (const auto& n : robot.names)
        if (by_region.count(n) == 0)
            throw SourceError(spec.region_mapping.empty() ? SourcePos{spec.path, 0, 0} : spec.region_mapping[0].pos,
                              "region '" + n + "' has no RegionMapping entry",
                              "the map was changed after the spec was last compiled; fix or remove the RegionMapping");
}

}  // namespace

RobotRegions robot_regions(const RegionsFile& map) {
    RobotRegions robot;
    for (uint32_t i = 0; i < map.regions.size(); ++i) {
        const RegionShape& r = map.regions[i];
        if (is_boundary(r.name) || map.is_obstacle(i)) continue;
        if (!is_word(r.name))
            throw SourceError(r.pos, "region name '" + printable(r.name) + "' is not a word (letters, digits and '_')",
                              "a sentence could not refer to it");
        robot.file_index.push_back(i);
        robot.names.push_back(r.name);
    }
    if (robot.names.empty())
        throw SourceError(SourcePos{map.path, map.regions_line, 0}, "the map has no region the robot can be in",
                          "'boundary' and obstacles do not count");
    return robot;
}

void check_identity_mapping(const SpecFile& spec, const RegionsFile& map, const RobotRegions& robot,
                            const std::string& why, std::vector<std::string>& warnings) {
    if (spec.has_region_mapping && !spec.region_mapping.empty()) {
        check_mapping(spec, map, robot, why);
        return;
    }
    warnings.push_back(SourcePos{spec.path, 0, 0}.to_string() + ": warning: decompose is on but " + why +
                       " and the spec has no RegionMapping; gr1x takes the regions as they are and assumes that they "
                       "do not overlap");
}

}  // namespace gr1x::ltlmop
