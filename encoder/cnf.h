// A CNF formula whose clauses are sorted into groups, for SAT queries that ask which
// groups (conjuncts of the specification) are needed for unsatisfiability.
//
// Variables are 1-based ints and literals are DIMACS-style (v or -v). Every clause is
// either hard (always present) or belongs to one group; a group stands for one conjunct of
// the specification and is shared by all time steps of an unrolling. Each group has one
// selector variable: a query "with groups G" assumes the selectors of G true, and a clause
// of group g is loaded into a solver as (clause | -selector(g)).
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "solver/resource_budget.h"
#include "spec/gr1_spec.h"

namespace gr1x::encoder {

using Var = int32_t;  // 1-based
using Lit = int32_t;  // v or -v, never 0
using GroupId = uint32_t;
inline constexpr GroupId kHard = std::numeric_limits<GroupId>::max();

[[nodiscard]] inline Var var_of(Lit l) { return l < 0 ? -l : l; }

struct Clause {
    std::vector<Lit> lits;  // empty: FALSE
    GroupId group = kHard;
    uint32_t step = 0;  // the time step the clause was made for (for reports and DIMACS)
};

// What a group stands for: one conjunct of the specification.
struct Group {
    Provenance provenance;  // part, origin, line, sentence
    uint32_t conjunct = 0;  // index of the conjunct within its part of the specification
    Var selector = 0;       // assumed true when the group takes part in a query
};

class Cnf {
public:
    // A fresh variable.
    Var new_var();
    // A fresh variable that stands for a formula (a Tseitin variable): the clauses that
    // name it are its definition and its uses, so that whoever reads it needs them.
    Var new_defined_var();
    [[nodiscard]] bool defined(Var v) const {
        return v > 0 && static_cast<size_t>(v) <= defined_.size() && defined_[static_cast<size_t>(v) - 1] != 0;
    }
    // A new group with a fresh selector variable; ids count from 0.
    GroupId add_group(Provenance provenance, uint32_t conjunct);
    // Appends a clause; its literals must name existing variables, `group` an existing group or kHard.
    void add_clause(std::vector<Lit> lits, GroupId group = kHard, uint32_t step = 0);

    [[nodiscard]] uint32_t num_vars() const { return num_vars_; }
    [[nodiscard]] std::span<const Clause> clauses() const { return clauses_; }
    [[nodiscard]] std::span<const Group> groups() const { return groups_; }
    [[nodiscard]] const Group& group(GroupId g) const { return groups_.at(g); }
    // Every group id, ascending.
    [[nodiscard]] std::vector<GroupId> all_groups() const;
    // The selector literals of `groups` (the assumptions of a query with exactly those groups).
    [[nodiscard]] std::vector<Lit> selectors(std::span<const GroupId> groups) const;

    // A hint, no constraint: a solver made by make_solver() tries `l` first when it decides
    // var(l) (e.g. "the robot is at this node", so that a proof by cases visits the cases).
    void prefer(Lit l) { preferred_.push_back(l); }
    [[nodiscard]] std::span<const Lit> preferred() const { return preferred_; }

    // An optional name of a variable, for DIMACS comments ("" when none).
    void set_name(Var v, std::string name);
    [[nodiscard]] std::string_view name(Var v) const;

    // From now on the formula's bytes are charged to `budget` as it grows (checked every
    // few thousand clauses: ResourceLimit "while encoding <what>, after N clauses").
    void charge_to(ResourceBudget* budget, std::string what);
    // What the formula is, for the messages of the limits ("the closure query").
    [[nodiscard]] const std::string& what() const { return what_; }
    // An estimate of the bytes held: the clause table, each clause's literals with the
    // allocator's header, the names, and per variable 24 bytes for the tables of the
    // Encoding that owns the formula (tseitin.h: its atoms and steps).
    [[nodiscard]] uint64_t bytes() const;

private:
    void charge();

    uint32_t num_vars_ = 0;
    std::vector<Clause> clauses_;
    std::vector<Group> groups_;
    std::vector<std::string> names_;  // index v-1
    std::vector<Lit> preferred_;
    std::vector<char> defined_;  // index v-1, up to the last defined variable
    uint64_t heap_bytes_ = 0;    // the clauses' literals and the names' characters
    std::string what_ = "a SAT query";
    MemoryCharge charge_;
};

}  // namespace gr1x::encoder
