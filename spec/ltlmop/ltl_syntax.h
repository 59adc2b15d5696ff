// One formula line of LTLMoP's raw LTL (`parser: ltl`, docs/LTLMOP.md 2.9 and 3.5) as a
// tree. The grammar is that of LTLMoP's LTLParser (grammar.wi), from tightest to loosest:
// the prefix operators `!` `~` `next` `[]` `<>` (all alike), `U`/`W` (parsed to be
// rejected: they are not GR(1)), `&` (`&&` `/\` `*`), `|` (`||` `\/` `+`), `^` (xor),
// `->` (`-->`), `<->` (`<-->` `=`); every binary operator associates to the left, so
// `a -> b -> c` is `(a -> b) -> c` (with a warning). Names are letters, digits, `_` and `.`
// (`s.porch`, `e.fire`); `TRUE` and `FALSE` (any case) are the constants.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "spec/ltlmop/sentence.h"

namespace gr1x::ltlmop {

enum class LtlOp : uint8_t { Constant, Name, Not, Next, Always, Eventually, And, Or, Xor, Implies, Iff };

struct LtlNode {
    LtlOp op = LtlOp::Constant;
    bool value = true;    // Constant
    std::string text;     // Name: as written; an operator: its symbol as written
    uint32_t column = 0;  // of the name or the operator in the file line
    uint32_t start = 0;   // column of the subformula's first character (an opening parenthesis included)
    std::vector<LtlNode> children;
};

// Parses `text`, whose first character is at file column `first_column` of the Spec line
// of `s`. Throws SourceError (through `s`) at the offending character or token; a chain
// `a -> b -> c` without parentheses adds a warning to `warnings`.
[[nodiscard]] LtlNode parse_ltl_line(std::string_view text, uint32_t first_column, const Sentence& s,
                                     std::vector<std::string>& warnings);

}  // namespace gr1x::ltlmop
