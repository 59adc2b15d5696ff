// The terminal text of `gr1x play`: a turn, a verdict on a move, the end of the game.
#pragma once

#include <string>

#include "explain/play_engine.h"

namespace gr1x {

// Text for a turn: the situation (region, sensors, actions), the goal, the legal moves.
std::string turn_text(const PlayEngine& game);
// A verdict in words: accepted (and what the other side did) or refused with the sentences.
std::string verdict_text(const PlayEngine& game, const MoveVerdict& v);
std::string ending_text(const Ending& e);

}  // namespace gr1x
