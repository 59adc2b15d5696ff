// Reading a move that the player of `gr1x play` types: `region=r2 camera=1`, `camera`,
// `!camera`, `not camera`, a bare region name; problems come back in words.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "solver/strategy.h"
#include "spec/gr1_spec.h"

namespace gr1x {

// Values given to variables: (variable index, value).
using Assignment = std::vector<std::pair<uint32_t, int32_t>>;

// Words separated by blanks or commas; `region = r2` is one word.
std::vector<std::string> move_tokens(std::string_view raw);

// Does `v` give every variable of `a` its value?
bool agrees(const Valuation& v, const Assignment& a);

class MoveParser {
public:
    // Reads the moves of `player` (a move may name only that player's variables).
    MoveParser(const Gr1Spec& spec, Player player);

    // The assignment `text` says; each word that cannot be read adds a problem.
    Assignment parse(std::string_view text, std::vector<std::string>& problems) const;

private:
    void token(const std::string& t, bool negated, Assignment& out, std::vector<std::string>& problems) const;
    [[nodiscard]] std::optional<std::string> pieces_of_region(const std::string& name) const;
    [[nodiscard]] std::string unknown(const std::string& name) const;

    const Gr1Spec& spec_;
    Player player_;
    std::optional<uint32_t> loc_;
};

}  // namespace gr1x
