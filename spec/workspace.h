// The robot's workspace: named regions with their polygons and which regions touch.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace gr1x {

struct Region {
    std::string name;
    std::vector<Eigen::Vector2d> polygon;             // absolute vertices, y grows downward
    std::vector<std::vector<Eigen::Vector2d>> holes;  // absolute vertices of each hole
    std::array<uint8_t, 3> color{128, 128, 128};
};

struct Workspace {
    std::vector<Region> regions;                          // the robot's regions, in domain order
    std::vector<std::pair<uint32_t, uint32_t>> adjacent;  // unordered pairs, first < second, sorted
    uint32_t location_var = 0;                            // the Enum variable whose values are regions

    [[nodiscard]] bool are_adjacent(uint32_t a, uint32_t b) const;
    [[nodiscard]] std::vector<uint32_t> neighbours(uint32_t r) const;
    // neighbours(r) of every region r, in one pass over `adjacent`.
    [[nodiscard]] std::vector<std::vector<uint32_t>> neighbour_lists() const;
    [[nodiscard]] int32_t find(const std::string& name) const;  // -1 when absent
};

}  // namespace gr1x
