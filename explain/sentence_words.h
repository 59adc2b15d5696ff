// A specification's pieces in words, shared by the text report, the HTML report and
// `gr1x play`: a sentence (conjunct) with its place, a goal, the map's topology, a situation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "solver/strategy.h"
#include "spec/gr1_spec.h"

namespace gr1x {

// The topology conjunct of `region` (Provenance::region): "from hall the robot can only stay
// or move to kitchen, study" (the neighbours from the map when it has the region, else "a neighbour").
std::string topology_words(const Gr1Spec& spec, const std::string& region);

// A sentence (conjunct) with its place: "FILE:LINE: TEXT", "the map: <topology_words>",
// or "(generated) FORMULA".
std::string describe_conjunct(const Gr1Spec& spec, Part part, uint32_t index);

// System goal j: "'Visit study' (line 9)", or its formula in quotes when the user did not
// write it; "its goal" when there is no goal j.
std::string goal_words(const Gr1Spec& spec, uint32_t j);

// The variables of player `p`, the region first (it is what a move is mostly about).
std::vector<uint32_t> player_variables(const Gr1Spec& spec, Player p);

// `vars` as "name=value name=value".
std::string assignment_text(const Gr1Spec& spec, const Valuation& v, const std::vector<uint32_t>& vars);

// The situation in one line: "region=r4 | sensors: person=1 | actions: camera=1".
std::string situation_text(const Gr1Spec& spec, const Valuation& v);

// 1st, 2nd, 3rd, 4th, 11th, 21st, ...
std::string ordinal(uint32_t n);

}  // namespace gr1x
