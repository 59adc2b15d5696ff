// A spatial index of axis-aligned boxes (a Boost.Geometry rtree): which boxes of a map's
// areas or pieces meet a given box, in time logarithmic in their number.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace gr1x::ltlmop {

using Segment = std::array<Eigen::Vector2d, 2>;

// The bounding box of `segments` widened by `tolerance` on every side (empty when there is
// no segment).
[[nodiscard]] Eigen::AlignedBox2d box_of(const std::vector<Segment>& segments, double tolerance);

class BoxIndex {
public:
    // Empty boxes are never found.
    explicit BoxIndex(const std::vector<Eigen::AlignedBox2d>& boxes);
    BoxIndex(BoxIndex&&) noexcept;
    BoxIndex& operator=(BoxIndex&&) noexcept;
    ~BoxIndex();

    // The indices, ascending, of every box that meets `b` (touching included), and perhaps of
    // a few that miss it by a rounding error: callers apply their exact test to these.
    [[nodiscard]] std::vector<uint32_t> meeting(const Eigen::AlignedBox2d& b) const;

private:
    struct Tree;
    std::unique_ptr<Tree> tree_;
};

}  // namespace gr1x::ltlmop
