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

/// "unknown key 'k'; did you mean 'x'?" when a known key is close, else "unknown key 'k'; valid
/// keys: a, b, c" (the scenario reader's wording, shared by every YAML input reader).
std::string UnknownKeyMessage(const std::string& key, const std::vector<std::string>& known);

/// "a, b, c".
std::string JoinWords(const std::vector<std::string>& words);

}  // namespace tacsim
