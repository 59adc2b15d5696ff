// The .regions file of LTLMoP (docs/LTLMOP.md 1.3): regions with their polygons (JSON or
// the legacy tab-separated lines), obstacles and the Transitions between regions.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "spec/ltlmop/section_file.h"
#include "spec/source_error.h"

namespace gr1x::ltlmop {

struct RegionShape {
    std::string name;
    std::vector<Eigen::Vector2d> polygon;             // absolute vertices (position + point)
    std::vector<std::vector<Eigen::Vector2d>> holes;  // absolute vertices of each hole
    std::array<uint8_t, 3> color{128, 128, 128};
    SourcePos pos;  // where the region is defined
};

// One Transitions line: two regions (indices into RegionsFile::regions) and their faces.
struct Transition {
    uint32_t a = 0;
    uint32_t b = 0;
    std::vector<std::array<Eigen::Vector2d, 2>> faces;
    SourcePos pos;
};

struct RegionsFile {
    std::string path;
    std::vector<RegionShape> regions;  // file order
    std::vector<uint32_t> obstacles;   // indices into regions
    bool has_transitions = false;      // a Transitions header with at least one line
    std::vector<Transition> transitions;
    uint32_t regions_line = 0;  // the `Regions:` header line
    // Each region by its lower-case name (set by parse_regions_file): find() in constant time.
    std::unordered_map<std::string, uint32_t> by_lower_name;

    // The region called `name`, compared case-insensitively as LTLMoP does.
    [[nodiscard]] std::optional<uint32_t> find(std::string_view name) const;
    [[nodiscard]] bool is_obstacle(uint32_t region) const;
};

// Parses the text of a .regions file. JSON is used when the Regions data starts with '[';
// otherwise the legacy tab-separated lines. Throws SourceError on bad JSON, a malformed
// line, a duplicate region, or a name in Obstacles, Transitions or CalibrationPoints that
// is not a region.
[[nodiscard]] RegionsFile parse_regions_file(std::string_view text, const std::string& path);

// Internal: the two readers of the Regions header (regions_json.cpp, regions_legacy.cpp).
[[nodiscard]] std::vector<RegionShape> read_json_regions(const Header& h, const std::string& path);
[[nodiscard]] std::vector<RegionShape> read_legacy_regions(const Header& h, const std::string& path);

}  // namespace gr1x::ltlmop
