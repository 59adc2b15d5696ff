// Which regions of the map the robot can be in (docs/LTLMOP.md 1.4): the regions of the
// .regions file minus `boundary` and the obstacles, in file order.
#pragma once

#include <string>
#include <vector>

#include "spec/ltlmop/regions_file.h"
#include "spec/ltlmop/spec_file.h"

namespace gr1x::ltlmop {

struct RobotRegions {
    std::vector<uint32_t> file_index;  // robot region i is RegionsFile::regions[file_index[i]]
    std::vector<std::string> names;

    [[nodiscard]] size_t size() const { return names.size(); }
};

[[nodiscard]] bool is_boundary(const std::string& name);

// Throws SourceError when the map has no robot region or a region name is not a word.
[[nodiscard]] RobotRegions robot_regions(const RegionsFile& map);

// For a spec that says `decompose: True` about a map that cannot be decomposed (`why`):
// throws SourceError when the RegionMapping is not the identity (a region split into
// several pieces, a non-empty `others`, a locative area, regions sharing a piece), which
// only a decomposition could give. Remarks go to `warnings`.
void check_identity_mapping(const SpecFile& spec, const RegionsFile& map, const RobotRegions& robot,
                            const std::string& why, std::vector<std::string>& warnings);

}  // namespace gr1x::ltlmop
