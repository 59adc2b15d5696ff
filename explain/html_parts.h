// Internal to explain/: the pieces the HTML report is assembled from (escaping, the map,
// the strategy graph). See explain/html_report.h for the report itself.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "explain/html_report.h"
#include "explain/repair.h"
#include "spec/gr1_spec.h"

namespace gr1x::html {

// Text safe inside an element or a quoted attribute: & < > " ' escaped.
std::string escape(std::string_view text);
// A coordinate as SVG text, one decimal.
std::string num(double x);
// "#rrggbb".
std::string hex_colour(const std::array<uint8_t, 3>& rgb);

// A node of the drawn strategy graph (counterstrategy or controller).
struct GraphNode {
    Valuation state;
    uint32_t group = 0;  // prevented goal (counterstrategy) or pursued goal (controller)
    bool deadlock = false;
    bool cycle = false;  // on a cycle inside its group (a k-preventing cycle)
    bool trap = false;   // in the trap the explanation is about
    bool initial = false;
    std::string tooltip;
    std::vector<uint32_t> successors;
};

struct GroupedGraph {
    std::vector<GraphNode> nodes;
    std::vector<std::string> group_titles;  // by group index
    std::string noun;                       // "counterstrategy" or "controller"
};

// A place drawn on the map: its key and the values it fixes (-1: any value; a piece of the
// workspace fixes only the robot's location).
struct Place {
    std::string key;
    Valuation state;
};

// The map keys a step is highlighted by: a region name, or "s<i>" for state i of a state map.
struct MapDrawing {
    std::string svg;                     // an <svg id="map"> element, or a summary <div id="map">
    std::vector<std::string> step_keys;  // the key of each trap step
    std::vector<Place> places;           // every keyed element, in drawing order
};

// The keys of the places where one of `situations` can hold: each literal of its state is
// the place's value (or the place leaves that variable open). A situation without a state
// holds everywhere.
std::vector<std::string> situation_keys(const MapDrawing& m, const std::vector<Situation>& situations);

// The region polygons of the workspace, scaled into the view box (LTLMoP's y grows downward,
// as SVG's does), with names at the centroids, trap regions marked, the cycle drawn.
MapDrawing workspace_map(const Workspace& ws, const Trap& trap);
// Without a map: the distinct states of the graph laid out by classical MDS of their hop
// distances (y up, flipped for SVG); a grouped summary beyond `max_nodes` states.
MapDrawing state_map(const Gr1Spec& spec, const GroupedGraph& g, const Trap& trap, uint32_t max_nodes);
// The graph with its nodes grouped, deadlocks and cycles marked; grouped counts beyond max_nodes.
std::string strategy_graph_svg(const GroupedGraph& g, uint32_t max_nodes);

// Moves points that lie closer than `gap` to an earlier one along a small spiral until they
// are clear (layouts put nodes with the same distances on the same spot); deterministic.
void spread_coincident(std::vector<Eigen::Vector2d>& points, double gap);

// Maps a bounding box uniformly (aspect kept) and centred into a width x height view box
// with a margin; flip_y turns a y-up layout into SVG's y-down.
class ViewFrame {
public:
    ViewFrame(const Eigen::AlignedBox2d& bounds, double width, double height, double margin, bool flip_y);
    [[nodiscard]] Eigen::Vector2d operator()(const Eigen::Vector2d& p) const;

private:
    Eigen::AlignedBox2d bounds_;
    Eigen::Vector2d origin_;
    double scale_ = 1;
    double height_ = 0;
    bool flip_y_ = false;
};

}  // namespace gr1x::html
