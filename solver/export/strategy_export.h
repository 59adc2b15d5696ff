// Writing controllers and counterstrategies: LTLMoP/slugs `.aut` text, JSON (schema
// "gr1x-strategy/1" and "gr1x-counterstrategy/1", documented in docs/FORMATS.md) and
// Graphviz DOT; and reading the JSON back (for `gr1x verify`).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "solver/strategy.h"
#include "spec/gr1_spec.h"

namespace gr1x {

// `.aut`: "State N with rank R -> <name:0|1, ...>" then "\tWith successors : a, b" or
// "\tWith no successors.". Environment variables first, then the system's; Boolean
// variables by name, the LTLMoP location as bit0..bitk (most significant first; on a
// decomposed map the number of the piece in LTLMoP's decomposed map, Piece::ltlmop_index), other
// integers as slugs' bits x@0.lo.hi, x@1, ... (least significant first).
std::string strategy_to_aut(const Gr1Spec& spec, const Strategy& s);
// Ranks "(i,j)"; a deadlock node gets one successor: a node labelled with the input only
// and "With no successors." (as slugs writes it).
std::string counterstrategy_to_aut(const Gr1Spec& spec, const Counterstrategy& c);

nlohmann::json strategy_to_json(const Gr1Spec& spec, const Strategy& s);
nlohmann::json counterstrategy_to_json(const Gr1Spec& spec, const Counterstrategy& c);
// Throws SourceError (naming `file`) on a document that does not fit the schema or the spec.
Strategy strategy_from_json(const Gr1Spec& spec, const nlohmann::json& j, const std::string& file);
Counterstrategy counterstrategy_from_json(const Gr1Spec& spec, const nlohmann::json& j, const std::string& file);

std::string strategy_to_dot(const Gr1Spec& spec, const Strategy& s);
std::string counterstrategy_to_dot(const Gr1Spec& spec, const Counterstrategy& c);

// The heap bytes that writing a machine of `nodes` nodes, `valuations` valuations and
// `successors` successors in all as `format` ("json", "aut" or "dot") takes at its peak beside
// the machine: the text (grown in a stream, then copied) and, for JSON, the document tree. An
// estimate (about 1.2 to 1.5 times what heaptrack shows), for the memory account of the output.
[[nodiscard]] uint64_t export_bytes(const Gr1Spec& spec, uint64_t nodes, uint64_t valuations, uint64_t successors,
                                    const std::string& format);
[[nodiscard]] uint64_t export_bytes(const Gr1Spec& spec, const Strategy& s, const std::string& format);
[[nodiscard]] uint64_t export_bytes(const Gr1Spec& spec, const Counterstrategy& c, const std::string& format);

// {name: value} for a valuation: booleans, integers, enum labels (only the given player's
// variables when `only`).
nlohmann::json valuation_json(const Gr1Spec& spec, const Valuation& v, std::optional<Player> only = std::nullopt);

// "name=value, ..." for a valuation (only the given player's variables when `only`).
std::string valuation_text(const Gr1Spec& spec, const Valuation& v, std::optional<Player> only = std::nullopt);

}  // namespace gr1x
