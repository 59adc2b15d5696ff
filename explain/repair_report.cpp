#include "explain/repair_report.h"

#include <sstream>

namespace gr1x {

namespace {

std::string plural(size_t n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

nlohmann::json edit_json(const FileEdit& ed) {
    nlohmann::json j{{"action", !ed.remove               ? "add"
                                : ed.replacement.empty() ? "remove"
                                                         : "replace"},
                     {"part", part_name(ed.part)},
                     {"line", ed.remove ? nlohmann::json(ed.line) : nlohmann::json(nullptr)},
                     {"text", ed.text}};
    if (!ed.replacement.empty()) j["with"] = ed.replacement;
    if (ed.last_line > ed.line) j["last_line"] = ed.last_line;
    if (ed.spec_line > 0) j["spec_line"] = ed.spec_line;
    return j;
}

void print_repair(std::ostream& out, size_t number, const Repair& r) {
    out << "\n" << number << ". [" << repair_kind_name(r.kind) << "] " << r.summary << "\n";
    for (const FileEdit& ed : r.edits) {
        if (ed.remove && !ed.replacement.empty())
            out << "   replace " << edit_lines_text(ed) << ": " << ed.text << "\n   with: " << ed.replacement << "\n";
        else if (ed.remove)
            out << "   remove " << edit_lines_text(ed) << ": " << ed.text << "\n";
        else
            out << "   add (" << part_name(ed.part) << "): " << ed.text << "\n";
    }
    out << "   cost: " << r.cost << "\n";
}

}  // namespace

std::string edit_lines_text(const FileEdit& ed) {
    if (ed.spec_line > 0)
        return "line " + std::to_string(ed.spec_line) + " (line " + std::to_string(ed.line) + " of the file)";
    if (ed.last_line <= ed.line) return "line " + std::to_string(ed.line);
    return "lines " + std::to_string(ed.line) + "-" + std::to_string(ed.last_line);
}

std::string repair_list_text(const RepairSearch& s) {
    std::ostringstream out;
    out << plural(s.repairs.size(), "verified repair") << " (" << plural(s.candidates, "candidate") << " checked, "
        << s.rejected << " rejected: not realizable, only vacuously so, or not accepted by the reader"
        << (s.bounded ? "; the bound on candidates stopped the search" : "") << ")";
    out << (s.repairs.empty() ? ".\n" : ":\n");
    for (size_t k = 0; k < s.repairs.size(); ++k) print_repair(out, k + 1, s.repairs[k]);
    return out.str();
}

nlohmann::json repair_json(const RepairSearch& s) {
    nlohmann::json rs = nlohmann::json::array();
    for (const Repair& r : s.repairs) {
        nlohmann::json edits = nlohmann::json::array();
        for (const FileEdit& ed : r.edits) edits.push_back(edit_json(ed));
        rs.push_back({{"kind", repair_kind_name(r.kind)},
                      {"summary", r.summary},
                      {"cost", r.cost},
                      {"restriction", r.restriction},
                      {"edits", edits}});
    }
    return {{"repairs", rs}, {"candidates_checked", s.candidates}, {"rejected", s.rejected}, {"bounded", s.bounded}};
}

}  // namespace gr1x
