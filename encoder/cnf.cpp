#include "encoder/cnf.h"

#include <numeric>
#include <stdexcept>

namespace gr1x::encoder {

Var Cnf::new_var() {
    if (num_vars_ >= static_cast<uint32_t>(std::numeric_limits<Var>::max()))
        throw std::runtime_error("the SAT encoding needs more variables than a 32-bit int can number");
    ++num_vars_;
    return static_cast<Var>(num_vars_);
}

Var Cnf::new_defined_var() {
    const Var v = new_var();
    defined_.resize(static_cast<size_t>(v), 0);
    defined_.back() = 1;
    return v;
}

GroupId Cnf::add_group(Provenance provenance, uint32_t conjunct) {
    const Var sel = new_var();
    groups_.push_back(Group{std::move(provenance), conjunct, sel});
    set_name(sel, "selector " + std::to_string(groups_.size() - 1));
    return static_cast<GroupId>(groups_.size() - 1);
}

void Cnf::add_clause(std::vector<Lit> lits, GroupId group, uint32_t step) {
    for (const Lit l : lits)
        if (l == 0 || static_cast<uint32_t>(var_of(l)) > num_vars_)
            throw std::logic_error("Cnf::add_clause: literal " + std::to_string(l) + " names no variable");
    if (group != kHard && group >= groups_.size())
        throw std::logic_error("Cnf::add_clause: unknown group " + std::to_string(group));
    heap_bytes_ += heap_bytes(lits);
    clauses_.push_back(Clause{std::move(lits), group, step});
    if ((clauses_.size() & 0xfff) == 0) charge();
}

void Cnf::charge_to(ResourceBudget* budget, std::string what) {
    what_ = std::move(what);
    charge_ = MemoryCharge(budget);
    charge();
}

void Cnf::charge() {
    charge_.set(bytes(), [this] {
        return "while encoding " + what_ + ", after " + std::to_string(clauses_.size()) + " clauses";
    });
}

uint64_t Cnf::bytes() const {
    return clauses_.capacity() * sizeof(Clause) + groups_.capacity() * sizeof(Group) +
           names_.capacity() * sizeof(std::string) + preferred_.capacity() * sizeof(Lit) + defined_.capacity() +
           heap_bytes_ + uint64_t{num_vars_} * 24;
}

std::vector<GroupId> Cnf::all_groups() const {
    std::vector<GroupId> ids(groups_.size());
    std::iota(ids.begin(), ids.end(), GroupId{0});
    return ids;
}

std::vector<Lit> Cnf::selectors(std::span<const GroupId> groups) const {
    std::vector<Lit> out;
    out.reserve(groups.size());
    for (const GroupId g : groups) out.push_back(group(g).selector);
    return out;
}

void Cnf::set_name(Var v, std::string name) {
    if (v <= 0 || static_cast<uint32_t>(v) > num_vars_) throw std::logic_error("Cnf::set_name: no such variable");
    if (names_.size() < static_cast<size_t>(v)) names_.resize(static_cast<size_t>(v));
    if (name.size() >= sizeof(std::string) / 2)
        heap_bytes_ += name.capacity() + 1 + 16;  // beyond the short-string buffer
    names_[static_cast<size_t>(v - 1)] = std::move(name);
}

std::string_view Cnf::name(Var v) const {
    if (v <= 0 || static_cast<size_t>(v) > names_.size()) return {};
    return names_[static_cast<size_t>(v - 1)];
}

}  // namespace gr1x::encoder
