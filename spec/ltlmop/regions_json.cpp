// The current Regions format: a JSON array of region objects (docs/LTLMOP.md 1.3).
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "spec/json_input.h"
#include "spec/ltlmop/regions_file.h"
#include "spec/ltlmop/text_util.h"

namespace gr1x::ltlmop {

namespace {

using nlohmann::json;

// Reports a problem with one region object where its "name" key is (or where the object starts).
class RegionContext {
public:
    RegionContext(SourcePos pos, std::string label) : pos_(std::move(pos)), label_(std::move(label)) {}
    [[noreturn]] void fail(const std::string& what) const {
        throw SourceError(pos_, "region " + label_ + " in the Regions JSON: " + what);
    }
    [[nodiscard]] const SourcePos& pos() const { return pos_; }

private:
    SourcePos pos_;
    std::string label_;
};

Eigen::Vector2d point(const json& j, const RegionContext& ctx, const char* key) {
    if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
        ctx.fail(std::string("'") + key + "' must hold [x, y] pairs of numbers");
    const Eigen::Vector2d p(j[0].get<double>(), j[1].get<double>());
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) ctx.fail(std::string("'") + key + "' has a non-finite number");
    return p;
}

// A list of points; `may_be_empty` for the outline of a topology-only map (LTLMoP's
// converted .topo files: Transitions, but no geometry).
std::vector<Eigen::Vector2d> ring(const json& j, const Eigen::Vector2d& origin, const RegionContext& ctx,
                                  const char* key, bool may_be_empty = false) {
    if (!j.is_array()) ctx.fail(std::string("'") + key + "' must be a list of [x, y] points");
    std::vector<Eigen::Vector2d> out;
    for (const auto& p : j) out.push_back(origin + point(p, ctx, key));
    if (out.size() < 3 && !(out.empty() && may_be_empty))
        ctx.fail(std::string("'") + key + "' needs at least 3 vertices");
    return out;
}

std::array<uint8_t, 3> color(const json& obj, const RegionContext& ctx) {
    std::array<uint8_t, 3> out{128, 128, 128};
    if (!obj.contains("color")) return out;
    const json& c = obj["color"];
    if (!c.is_array() || c.size() != 3) ctx.fail("'color' must be [r, g, b]");
    for (size_t i = 0; i < 3; ++i) {
        if (!c[i].is_number()) ctx.fail("'color' must be [r, g, b] numbers");
        const double v = c[i].get<double>();
        if (!(v >= 0 && v <= 255)) ctx.fail("'color' values must lie in 0..255");
        out[i] = static_cast<uint8_t>(std::lround(v));
    }
    return out;
}

std::vector<Eigen::Vector2d> rectangle(const json& obj, const Eigen::Vector2d& origin, const RegionContext& ctx) {
    if (!obj.contains("size")) ctx.fail("a rect needs 'size': [w, h]");
    const Eigen::Vector2d s = point(obj["size"], ctx, "size");
    return {origin, origin + Eigen::Vector2d(s.x(), 0), origin + s, origin + Eigen::Vector2d(0, s.y())};
}

RegionShape region(const json& obj, const RegionContext& ctx) {
    if (!obj.is_object()) ctx.fail("expected an object {\"name\": ..., \"type\": ..., ...}");
    if (!obj.contains("name") || !obj["name"].is_string()) ctx.fail("'name' is missing or not a string");
    RegionShape r{obj["name"].get<std::string>(), {}, {}, color(obj, ctx), ctx.pos()};
    if (trim(r.name).empty()) ctx.fail("'name' is empty");
    if (!obj.contains("position")) ctx.fail("'position' is missing");
    const Eigen::Vector2d origin = point(obj["position"], ctx, "position");
    const std::string type = obj.contains("type") && obj["type"].is_string() ? obj["type"].get<std::string>()
                             : obj.contains("points")                        ? "poly"
                                                                             : "rect";
    if (type == "rect") {
        r.polygon = rectangle(obj, origin, ctx);
    } else if (type == "poly") {
        if (!obj.contains("points")) ctx.fail("a poly needs 'points'");
        r.polygon = ring(obj["points"], origin, ctx, "points", true);
    } else {
        ctx.fail("'type' must be \"poly\" or \"rect\", not '" + printable(type) + "'");
    }
    if (obj.contains("holeList")) {
        const json& holes = obj["holeList"];
        if (!holes.is_array()) ctx.fail("'holeList' must be a list of point lists");
        for (const auto& h : holes) r.holes.push_back(ring(h, origin, ctx, "holeList"));
    }
    return r;
}

// The byte offset in `text` (a valid JSON array) of each element of the array: of its "name"
// key when the element is an object that has one, else of the element itself.
std::vector<size_t> element_offsets(std::string_view text) {
    std::vector<size_t> out;
    int depth = 0;
    bool element_next = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') continue;
        if (element_next && c != ']') out.push_back(i);
        element_next = false;
        if (c == '"') {
            const size_t open = i;
            for (++i; i < text.size() && text[i] != '"'; ++i)
                if (text[i] == '\\') ++i;
            const size_t after = text.find_first_not_of(" \t\n\r", i + 1);
            const bool key = after != std::string_view::npos && text[after] == ':';
            if (depth == 2 && key && text.substr(open + 1, i - open - 1) == "name") out.back() = open;
        } else if (c == '[' || c == '{') {
            element_next = ++depth == 1;
        } else if (c == ']' || c == '}') {
            --depth;
        } else if (c == ',') {
            element_next = depth == 1;
        }
    }
    return out;
}

// The position of byte `offset` of the joined data lines (each followed by '\n').
// Where each data line of `h` starts in the text that joins them, each ended by one '\n'.
std::vector<size_t> line_starts(const Header& h) {
    std::vector<size_t> starts;
    size_t start = 0;
    for (const auto& d : h.data) {
        starts.push_back(start);
        start += d.text.size() + 1;
    }
    return starts;
}

// The file position of `offset` in that text (a line's '\n' counts as its last column).
SourcePos data_position(const Header& h, const std::vector<size_t>& starts, const std::string& path, size_t offset) {
    const auto next = std::upper_bound(starts.begin(), starts.end(), offset);
    if (next != starts.begin()) {
        const auto k = static_cast<size_t>(next - starts.begin()) - 1;
        const auto& d = h.data[k];
        if (offset <= starts[k] + d.text.size())
            return SourcePos{path, d.line, static_cast<uint32_t>(offset - starts[k] + 1 + d.indent)};
    }
    return SourcePos{path, h.data.empty() ? h.line : h.data.back().line, 0};
}

}  // namespace

std::vector<RegionShape> read_json_regions(const Header& h, const std::string& path) {
    std::string text;
    size_t size = 0;
    for (const auto& d : h.data) size += d.text.size() + 1;
    text.reserve(size);
    for (const auto& d : h.data) text.append(d.text).push_back('\n');
    const std::vector<size_t> starts = line_starts(h);
    const auto at = [&](size_t offset) { return data_position(h, starts, path, offset); };
    const json doc =
        parse_json(text, "the Regions data", at, "the region list must be one JSON array of region objects");
    if (!doc.is_array()) throw SourceError(at(text.find_first_not_of(" \t\n\r")), "the Regions JSON must be an array");
    const std::vector<size_t> offsets = element_offsets(text);
    std::vector<RegionShape> out;
    for (size_t i = 0; i < doc.size(); ++i) {
        const json& obj = doc[i];
        const std::string label = obj.is_object() && obj.contains("name") && obj["name"].is_string()
                                      ? "'" + printable(obj["name"].get<std::string>()) + "'"
                                      : "#" + std::to_string(i + 1);
        out.push_back(
            region(obj, RegionContext(i < offsets.size() ? at(offsets[i]) : SourcePos{path, h.line, 0}, label)));
    }
    return out;
}

}  // namespace gr1x::ltlmop
