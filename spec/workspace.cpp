#include "spec/workspace.h"

#include <algorithm>
#include <map>

#include "spec/text_file.h"

namespace gr1x {

namespace {

// A region name as one word: "between a and b" -> "between_a_and_b".
std::string word_of(const std::string& name) {
    std::string out = name;
    std::replace(out.begin(), out.end(), ' ', '_');
    return out;
}

}  // namespace

bool Workspace::are_adjacent(uint32_t a, uint32_t b) const {
    const auto key = std::minmax(a, b);
    return std::binary_search(adjacent.begin(), adjacent.end(), std::pair<uint32_t, uint32_t>(key.first, key.second));
}

std::vector<uint32_t> Workspace::neighbours(uint32_t piece) const {
    std::vector<uint32_t> out;
    for (const auto& [a, b] : adjacent) {
        if (a == piece) out.push_back(b);
        if (b == piece) out.push_back(a);
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::vector<uint32_t>> Workspace::neighbour_lists() const {
    std::vector<std::vector<uint32_t>> out(pieces.size());
    for (const auto& [a, b] : adjacent) {
        out[a].push_back(b);
        out[b].push_back(a);
    }
    for (auto& list : out) std::sort(list.begin(), list.end());
    return out;
}

int32_t Workspace::find(const std::string& label) const {
    for (size_t i = 0; i < pieces.size(); ++i)
        if (pieces[i].label == label) return static_cast<int32_t>(i);
    return -1;
}

int32_t Workspace::find_region(const std::string& name) const {
    for (size_t i = 0; i < regions.size(); ++i)
        if (regions[i].name == name) return static_cast<int32_t>(i);
    return -1;
}

std::string Workspace::describe(uint32_t piece) const {
    std::vector<std::string> names;
    for (const uint32_t r : pieces[piece].regions) names.push_back(regions[r].name);
    std::string out = names.empty() ? "free space" : join(names, " and ");
    const Piece& p = pieces[piece];
    if (p.parts > 1) out += " (part " + std::to_string(p.part) + " of " + std::to_string(p.parts) + ")";
    return out;
}

std::string Workspace::moves_text(uint32_t piece) const {
    std::vector<std::string> names;
    for (const uint32_t n : neighbours(piece)) names.push_back(describe(n));
    return "from " + describe(piece) + " the robot can only stay or move to " +
           (names.empty() ? "nowhere" : join(names, ", "));
}

bool Workspace::has_geometry() const {
    for (const Region& r : regions)
        for (const Outline& o : r.outlines)
            if (o.polygon.size() >= 3) return true;
    for (const Piece& p : pieces)
        if (p.outline.polygon.size() >= 3) return true;
    return false;
}

void label_pieces(Workspace& ws) {
    const bool free_space_taken = ws.find_region("free_space") >= 0;
    std::map<std::vector<uint32_t>, uint32_t> count;
    for (const Piece& p : ws.pieces) ++count[p.regions];
    std::map<std::vector<uint32_t>, uint32_t> seen;
    for (Piece& p : ws.pieces) {
        std::vector<std::string> words;
        for (const uint32_t r : p.regions) words.push_back(word_of(ws.regions[r].name));
        p.label = words.empty() ? (free_space_taken ? "others" : "free_space") : join(words, "+");
        p.part = ++seen[p.regions];
        p.parts = count[p.regions];
        if (p.parts > 1) p.label += "." + std::to_string(p.part);
    }
}

}  // namespace gr1x
