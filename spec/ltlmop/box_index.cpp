#include "spec/ltlmop/box_index.h"

#include <algorithm>
#include <utility>

#include "spec/ltlmop/boost_geometry.h"

namespace gr1x::ltlmop {

namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BBox = bg::model::box<BPoint>;
using Entry = std::pair<BBox, uint32_t>;

BBox widened(const Eigen::AlignedBox2d& b, double margin) {
    return {BPoint(b.min().x() - margin, b.min().y() - margin), BPoint(b.max().x() + margin, b.max().y() + margin)};
}

}  // namespace

Eigen::AlignedBox2d box_of(const std::vector<Segment>& segments, double tolerance) {
    Eigen::AlignedBox2d b;
    for (const Segment& s : segments) b.extend(s[0]), b.extend(s[1]);
    if (!b.isEmpty()) b = Eigen::AlignedBox2d(b.min().array() - tolerance, b.max().array() + tolerance);
    return b;
}

struct BoxIndex::Tree {
    bgi::rtree<Entry, bgi::rstar<16>> rtree;
};

BoxIndex::BoxIndex(const std::vector<Eigen::AlignedBox2d>& boxes) {
    std::vector<Entry> entries;
    for (uint32_t i = 0; i < boxes.size(); ++i)
        if (!boxes[i].isEmpty()) entries.emplace_back(widened(boxes[i], 0), i);
    tree_ = std::make_unique<Tree>(Tree{{entries.begin(), entries.end()}});  // packed (bulk) construction
}

BoxIndex::BoxIndex(BoxIndex&&) noexcept = default;
BoxIndex& BoxIndex::operator=(BoxIndex&&) noexcept = default;
BoxIndex::~BoxIndex() = default;

std::vector<uint32_t> BoxIndex::meeting(const Eigen::AlignedBox2d& b) const {
    std::vector<uint32_t> out;
    if (b.isEmpty()) return out;
    const double margin = 1e-9 * std::max(1.0, b.sizes().norm());
    for (auto it = tree_->rtree.qbegin(bgi::intersects(widened(b, margin))); it != tree_->rtree.qend(); ++it)
        out.push_back(it->second);
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace gr1x::ltlmop
