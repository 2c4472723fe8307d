#pragma once
// "did you mean ...?" suggestions for misspelt keys and enum values.

#include <string>
#include <vector>

namespace tacsim {

/// Optimal-string-alignment edit distance (insertions, deletions, substitutions and adjacent
/// transpositions each cost 1).
int EditDistance(const std::string& a, const std::string& b);

/// The candidate closest to `word` (ignoring case) when it is close enough to be a likely typo
/// (1 edit for words of up to 3 letters, else 2 edits or a third of the length), else "".
std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates);

/// "a, b, c".
std::string JoinWords(const std::vector<std::string>& words);

}  // namespace tacsim
