// LTLMoP's locative phrases in sentences: "near R" (within 50 of R), "within D of R" (or
// "from R") and "between A and B", each naming an area that LTLMoP's decomposition adds to
// the map (locative_areas.h) and sentences use like a region.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "spec/ltlmop/sentence.h"
#include "spec/ltlmop/spec_file.h"
#include "spec/ltlmop/vocabulary.h"

namespace gr1x::ltlmop {

struct Locative {
    enum class Kind : uint8_t { Near, Between };
    Kind kind = Kind::Near;
    std::string a;           // the region it is near, or the first of the two
    std::string b;           // Between: the second region
    uint32_t distance = 50;  // Near: in map units (LTLMoP's pixels)

    // LTLMoP's name of the area (its RegionMapping key): "near$R$50", "between$A$and$B$".
    [[nodiscard]] std::string key() const;
    // The phrase as sentences write it: "near R" (distance 50), "within 40 of R", "between A and B".
    [[nodiscard]] std::string phrase() const;
    // Every phrase that names this area: for "near R" also "within 50 of R", for
    // "between A and B" also "between B and A".
    [[nodiscard]] std::vector<std::string> phrases() const;
};

// The locative phrases of the Spec block (comment lines skipped) whose regions are all in
// `regions`, each area once, in order of first use. Keywords ignore case; names do not.
[[nodiscard]] std::vector<Locative> find_locatives(const std::vector<SpecLine>& lines,
                                                   const std::vector<std::string>& regions);

// Replaces every locative phrase of a sentence by one word, the phrase of its area in
// `vocab` ("within 40 of bear_colony"). Throws at a phrase whose area the vocabulary lacks
// although it names a region (the map was not decomposed).
[[nodiscard]] std::vector<Token> merge_locatives(std::vector<Token> toks, const Vocabulary& vocab, const Sentence& s);

}  // namespace gr1x::ltlmop
