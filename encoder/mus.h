// Group-MUS: a minimal set of clause groups that, with the hard clauses and the
// assumptions, is unsatisfiable.
//
// Deletion-based on one incremental MiniSat solver, with clause-set refinement (an UNSAT
// answer drops the groups outside the failed assumptions) and model rotation (a SAT answer
// marks the group necessary, and flipping one variable of its model may show other groups
// necessary without a SAT call). Hard clauses are never part of the answer.
//
// Priority: groups are tried for removal level by level. By default the levels are the
// origins: user sentences (Origin::User) first, then generated conjuncts, then the
// workspace topology (Origin::Topology) last. The answer keeps as few groups of an early
// level as possible given every group of the later levels: the user part of the core is a
// minimal set of user groups that is unsatisfiable with all of the topology, and the
// topology part is minimal given that user part. So when a user sentence and a topology
// fact are interchangeable the core keeps the topology fact. Refinement only drops groups
// of the level being minimized; within a level any minimal choice may come out.
//
// Cases: a query that is a disjunction of many small cases (the closure query: "the robot
// escapes at node q" for every node q) may name the case literals. Each question is then
// asked case by case, under each literal in turn: UNSAT iff every case is, the union of the
// cases' failed assumptions refines, and a case whose last refutation used only groups
// still present (and not the one being tried) is not asked again. A case is asked first
// of its cone (case_cones.h: CaseRefuter, a solver holding the cones of the last cases);
// only when the cone does not refute it, of the whole formula on one shared solver, made
// then. (One proof by cases on a single solver would decide thousands of unrelated
// variables between two cases, and case by case on the whole formula, every refutation
// leaves a learnt clause that all later cases visit.) sat_calls counts both kinds.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "encoder/cnf.h"

namespace gr1x::encoder {

struct MusOptions {
    std::vector<Lit> assumptions;                // extra literals held true in every query
    std::optional<std::vector<GroupId>> groups;  // the groups to start from (default: all)
    std::vector<GroupId> order;  // tried first, in this order, each a level of its own; the rest by origin
    std::vector<Lit> cases;      // every model sets one of these (see above); empty: one query
    // Groups the caller knows to be in every unsatisfiable subset of the starting groups
    // (e.g. guarantees proved critical): never tried for removal, so no SAT call each.
    std::vector<GroupId> necessary;
    bool model_rotation = true;
    uint64_t max_sat_calls = 0;  // 0: no limit; when reached the answer is a core, not minimal
};

struct MusResult {
    bool unsat = false;         // false: the starting groups are satisfiable; no core
    std::vector<GroupId> core;  // ascending; empty when the hard clauses alone are unsatisfiable
    bool minimal = false;       // every group of `core` was shown necessary
    uint64_t sat_calls = 0;
    uint64_t rotated = 0;  // groups found necessary by model rotation (no SAT call)
};

// The removal levels of every group of `cnf` (level 0 is minimized first): the groups of
// `order` get levels 0, 1, ... in turn; then Origin::User, Origin::Generated, Origin::Topology.
[[nodiscard]] std::vector<uint32_t> removal_levels(const Cnf& cnf, const std::vector<GroupId>& order = {});

// Its solver and its own tables are charged to `budget` (if any) while it runs.
[[nodiscard]] MusResult group_mus(const Cnf& cnf, const MusOptions& options = {}, ResourceBudget* budget = nullptr);

}  // namespace gr1x::encoder
