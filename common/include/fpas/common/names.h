#pragma once
// "Did you mean": the names closest to a misspelt one, for every message that refuses an unknown
// key, option or name.

#include <string>
#include <vector>

namespace fpas {

/// Edit distance: insertions, deletions, substitutions and swaps of two neighbouring characters
/// each cost 1 (optimal string alignment).
std::size_t EditDistance(const std::string& a, const std::string& b);

/// The candidate nearest to `name` when it is near enough to be a typo of it (at most a third of
/// the name's length in edits, and at least 1; names under 3 characters get no guess), else empty.
std::string LikelyMeant(const std::string& name, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" for LikelyMeant's answer, or "" when nothing is close.
std::string DidYouMean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace fpas
