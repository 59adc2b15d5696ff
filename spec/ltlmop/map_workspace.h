// The Workspace of an LTLMoP spec: its regions and the pieces the robot's location ranges
// over. With `decompose: True` and a map with a `boundary` and polygons, the pieces are those
// of LTLMoP's decomposition (decomposition.h), locative areas included, and the spec's
// RegionMapping is only compared with them (a warning where a region's piece count
// differs). Otherwise every region is one piece and the RegionMapping must be the identity.
#pragma once

#include <string>
#include <vector>

#include "spec/ltlmop/locatives.h"
#include "spec/ltlmop/region_list.h"
#include "spec/ltlmop/regions_file.h"
#include "spec/ltlmop/spec_file.h"
#include "spec/workspace.h"

namespace gr1x::ltlmop {

struct MapWorkspace {
    Workspace workspace;              // location_var not yet set
    std::vector<Locative> locatives;  // workspace.regions[robot.size() + i] is locatives[i]
};

// Remarks (the RegionMapping disagrees, no boundary to decompose) go to `warnings`; throws
// SourceError at a RegionMapping that needs a decomposition the map cannot have.
[[nodiscard]] MapWorkspace build_workspace(const RegionsFile& map, const RobotRegions& robot, const SpecFile& spec,
                                           std::vector<std::string>& warnings);

}  // namespace gr1x::ltlmop
