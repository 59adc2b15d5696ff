// Which regions of a map touch, and the topology guarantee ("from a piece the robot stays
// there or moves to a neighbouring piece").
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "spec/gr1_spec.h"
#include "spec/ltlmop/region_list.h"
#include "spec/ltlmop/regions_file.h"
#include "spec/workspace.h"

namespace gr1x::ltlmop {

// Adjacent pairs of robot regions (indices into `robot`, first < second, sorted): the
// Transitions lines with at least one face when the file has any, otherwise the pairs of
// regions sharing an identical face (the same two end points within 1e-6, edges of holes
// included; touching at one vertex is not adjacency).
[[nodiscard]] std::vector<std::pair<uint32_t, uint32_t>> adjacency(const RegionsFile& map, const RobotRegions& robot);

// One sys-trans conjunct per piece p: `region = p -> (region' = p | region' = n1 | ...)`
// (staying first, then the neighbours in domain order), Origin::Topology, positioned at the
// definition in the .regions file of the first region p lies in (of the boundary for free
// space).
[[nodiscard]] std::vector<Conjunct> topology_conjuncts(const Workspace& ws, const RegionsFile& map);

}  // namespace gr1x::ltlmop
