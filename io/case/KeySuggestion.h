#pragma once
// "Did you mean ...?" for misspelt keys and words: the candidate nearest by edit distance.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace keelson {

// Optimal-string-alignment distance (insertions, deletions, substitutions and swaps of
// adjacent characters, each costing 1), ignoring ASCII case.
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate nearest to `word`, if it is near enough to be a plausible misspelling:
// at most half the length of the longer of the two edits away, or a case-insensitive
// prefix of the other of at least 3 characters. The first of equally near candidates
// wins; `word` itself is never suggested.
std::optional<std::string> closestMatch(std::string_view word,
                                        const std::vector<std::string>& candidates);

// "; did you mean 'maxCo'?" or "" when nothing is near.
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace keelson
