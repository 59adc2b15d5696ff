#include "encoder/dimacs.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "spec/text_file.h"

namespace gr1x::encoder {
namespace {

// One line of text: line breaks become spaces.
std::string one_line(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

void write_comments(std::ostream& out, const Cnf& cnf, const DimacsQuery& query) {
    for (const auto& c : query.comments) out << "c " << one_line(c) << '\n';
    const auto groups = cnf.groups();
    for (GroupId g = 0; g < groups.size(); ++g) {
        const Provenance& p = groups[g].provenance;
        out << "c group " << g << ' ' << part_name(p.part) << " line " << p.pos.line << ' '
            << one_line(p.sentence.empty() ? p.region : p.sentence) << '\n';
        out << "c selector " << g << ' ' << groups[g].selector << '\n';
    }
    if (!query.variable_names) return;
    for (Var v = 1; static_cast<uint32_t>(v) <= cnf.num_vars(); ++v)
        if (!cnf.name(v).empty()) out << "c var " << v << ' ' << one_line(std::string(cnf.name(v))) << '\n';
}

std::vector<std::vector<Lit>> query_units(const Cnf& cnf, const DimacsQuery& query) {
    std::vector<char> chosen(cnf.groups().size(), query.groups ? 0 : 1);
    if (query.groups)
        for (const GroupId g : *query.groups) chosen.at(g) = 1;
    std::vector<std::vector<Lit>> units;
    for (GroupId g = 0; g < chosen.size(); ++g)
        units.push_back({chosen[g] ? cnf.group(g).selector : -cnf.group(g).selector});
    for (const Lit l : query.assumptions) {
        if (l == 0 || static_cast<uint32_t>(var_of(l)) > cnf.num_vars())
            throw std::logic_error("to_dimacs: assumption " + std::to_string(l) + " names no variable");
        units.push_back({l});
    }
    return units;
}

void write_clause(std::ostream& out, const std::vector<Lit>& lits, Lit extra) {
    for (const Lit l : lits) out << l << ' ';
    if (extra != 0) out << extra << ' ';
    out << "0\n";
}

}  // namespace

std::string to_dimacs(const Cnf& cnf, const DimacsQuery& query) {
    std::ostringstream out;
    const auto units = query_units(cnf, query);
    write_comments(out, cnf, query);
    out << "p cnf " << cnf.num_vars() << ' ' << cnf.clauses().size() + units.size() << '\n';
    for (const Clause& c : cnf.clauses())
        write_clause(out, c.lits, c.group == kHard ? 0 : -cnf.group(c.group).selector);
    for (const auto& u : units) write_clause(out, u, 0);
    return out.str();
}

void write_dimacs(const std::string& path, const Cnf& cnf, const DimacsQuery& query) {
    write_text_file(path, to_dimacs(cnf, query));
}

}  // namespace gr1x::encoder
