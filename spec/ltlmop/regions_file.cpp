#include "spec/ltlmop/regions_file.h"

#include "spec/ltlmop/text_util.h"

namespace gr1x::ltlmop {

std::optional<uint32_t> RegionsFile::find(std::string_view name) const {
    if (by_lower_name.size() == regions.size()) {
        const auto it = by_lower_name.find(lower(name));
        if (it == by_lower_name.end()) return std::nullopt;
        return it->second;
    }
    for (size_t i = 0; i < regions.size(); ++i)  // built by hand, without the index
        if (iequals(regions[i].name, name)) return static_cast<uint32_t>(i);
    return std::nullopt;
}

bool RegionsFile::is_obstacle(uint32_t region) const {
    for (const uint32_t o : obstacles)
        if (o == region) return true;
    return false;
}

namespace {

std::vector<std::string> region_names(const RegionsFile& f) {
    std::vector<std::string> out;
    for (const auto& r : f.regions) out.push_back(r.name);
    return out;
}

uint32_t region_named(const RegionsFile& f, const Field& field, uint32_t line, std::string_view where) {
    if (auto i = f.find(field.text)) return *i;
    const std::string near = nearest_name(field.text, region_names(f));
    throw SourceError(
        SourcePos{f.path, line, field.column},
        "unknown region '" + printable(field.text) + "' in " + std::string(where),
        near.empty() ? "the regions of this file are listed under 'Regions:'" : "did you mean '" + near + "'?");
}

// Fills the index of names, checking that no two regions share a name.
void index_names(RegionsFile& f) {
    f.by_lower_name.reserve(f.regions.size());
    for (size_t i = 0; i < f.regions.size(); ++i)
        if (!f.by_lower_name.emplace(lower(f.regions[i].name), static_cast<uint32_t>(i)).second)
            throw SourceError(f.regions[i].pos, "region '" + printable(f.regions[i].name) + "' is defined twice",
                              "region names are compared without regard to case");
}

double coordinate(const Field& field, const std::string& path, uint32_t line) {
    if (auto v = parse_number(field.text)) return *v;
    throw SourceError(SourcePos{path, line, field.column},
                      "expected a coordinate in Transitions, found '" + printable(field.text) + "'");
}

Transition transition(const RegionsFile& f, const DataLine& d) {
    const auto fields = split_fields(d.text, d.indent + 1);
    if (fields.size() < 2)
        throw SourceError(
            SourcePos{f.path, d.line, d.indent + 1},
            "expected '<region1> <region2> <faces...>' in Transitions, found '" + printable(d.text) + "'");
    Transition t{region_named(f, fields[0], d.line, "Transitions"),
                 region_named(f, fields[1], d.line, "Transitions"),
                 {},
                 SourcePos{f.path, d.line, d.indent + 1}};
    if ((fields.size() - 2) % 4 != 0)
        throw SourceError(t.pos, "each face in Transitions needs 4 numbers (x1 y1 x2 y2); this line has " +
                                     std::to_string(fields.size() - 2));
    for (size_t k = 2; k + 3 < fields.size(); k += 4) {
        const Eigen::Vector2d p(coordinate(fields[k], f.path, d.line), coordinate(fields[k + 1], f.path, d.line));
        const Eigen::Vector2d q(coordinate(fields[k + 2], f.path, d.line), coordinate(fields[k + 3], f.path, d.line));
        t.faces.push_back({p, q});
    }
    return t;
}

void read_obstacles(const Header* h, RegionsFile& f) {
    if (h == nullptr) return;
    for (const auto& d : h->data) {
        const auto fields = split_fields(d.text, d.indent + 1);
        if (fields.size() != 1)
            throw SourceError(SourcePos{f.path, d.line, d.indent + 1},
                              "expected one region name per line in Obstacles, found '" + printable(d.text) + "'");
        f.obstacles.push_back(region_named(f, fields[0], d.line, "Obstacles"));
    }
}

void check_calibration(const Header* h, const RegionsFile& f) {
    if (h == nullptr) return;
    for (const auto& d : h->data) {
        const auto fields = split_fields(d.text, d.indent + 1);
        if (fields.size() != 2 || !parse_number(fields[1].text))
            throw SourceError(
                SourcePos{f.path, d.line, d.indent + 1},
                "expected '<region> <vertex index>' in CalibrationPoints, found '" + printable(d.text) + "'");
        (void)region_named(f, fields[0], d.line, "CalibrationPoints");
    }
}

}  // namespace

RegionsFile parse_regions_file(std::string_view text, const std::string& path) {
    if (trim(text).empty()) throw SourceError(SourcePos{path, 0, 0}, "the region file is empty");
    const SectionFile file = parse_section_file(text, path);
    const Header* regions = file.find_header("Regions");
    if (regions == nullptr) throw SourceError(SourcePos{path, 0, 0}, "the region file has no 'Regions:' header");
    RegionsFile f;
    f.path = path;
    f.regions_line = regions->line;
    const bool json = !regions->data.empty() && regions->data.front().text.starts_with('[');
    f.regions = json ? read_json_regions(*regions, path) : read_legacy_regions(*regions, path);
    index_names(f);
    read_obstacles(file.find_header("Obstacles"), f);
    check_calibration(file.find_header("CalibrationPoints"), f);
    if (const Header* t = file.find_header("Transitions")) {
        for (const auto& d : t->data) f.transitions.push_back(transition(f, d));
        f.has_transitions = !t->data.empty();
    }
    return f;
}

}  // namespace gr1x::ltlmop
