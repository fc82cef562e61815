#include "io/case/KeySuggestion.h"

#include <algorithm>
#include <cctype>

namespace keelson {

namespace {

char lower(char c)
{
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

bool isPrefixIgnoringCase(std::string_view prefix, std::string_view text)
{
    if (prefix.size() > text.size()) {
        return false;
    }
    for (std::size_t i = 0; i < prefix.size(); ++i) {
        if (lower(prefix[i]) != lower(text[i])) {
            return false;
        }
    }
    return true;
}

}  // namespace

std::size_t editDistance(std::string_view a, std::string_view b)
{
    // Three rows of the dynamic-programming table suffice for the adjacent swap.
    const std::size_t n = b.size();
    std::vector<std::size_t> previous2(n + 1), previous(n + 1), current(n + 1);
    for (std::size_t j = 0; j <= n; ++j) {
        previous[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= n; ++j) {
            const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
            if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
                lower(a[i - 2]) == lower(b[j - 1])) {
                current[j] = std::min(current[j], previous2[j - 2] + 1);
            }
        }
        std::swap(previous2, previous);
        std::swap(previous, current);
    }
    return previous[n];
}

std::optional<std::string> closestMatch(std::string_view word,
                                        const std::vector<std::string>& candidates)
{
    std::optional<std::string> best;
    std::size_t bestDistance = 0;
    for (const std::string& candidate : candidates) {
        if (candidate == word) {
            continue;
        }
        const std::size_t distance = editDistance(word, candidate);
        const std::size_t longer = std::max(word.size(), candidate.size());
        const std::size_t shorter = std::min(word.size(), candidate.size());
        const bool prefix = shorter >= 3 && (isPrefixIgnoringCase(word, candidate) ||
                                             isPrefixIgnoringCase(candidate, word));
        const bool near = 2 * distance <= longer || prefix;
        if (near && (!best || distance < bestDistance)) {
            best = candidate;
            bestDistance = distance;
        }
    }
    return best;
}

std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates)
{
    const std::optional<std::string> match = closestMatch(word, candidates);
    return match ? "; did you mean '" + *match + "'?" : std::string();
}

}  // namespace keelson
