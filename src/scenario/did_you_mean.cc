#include "scenario/did_you_mean.h"

#include <algorithm>
#include <cctype>

namespace tacsim {
namespace {

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

int EditDistance(const std::string& a, const std::string& b) {
  const size_t n = a.size();
  const size_t m = b.size();
  // rows i-2, i-1 and i of the dynamic programme
  std::vector<int> before(m + 1), previous(m + 1), current(m + 1);
  for (size_t j = 0; j <= m; ++j) previous[j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i) {
    current[0] = static_cast<int>(i);
    for (size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    before.swap(previous);
    previous.swap(current);
  }
  return previous[m];
}

std::string ClosestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string lower_word = Lower(word);
  std::string best;
  int best_distance = 0;
  for (const std::string& candidate : candidates) {
    // case differences are cheap typos
    const int distance = EditDistance(lower_word, Lower(candidate));
    if (best.empty() || distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  const int length = static_cast<int>(word.size());
  const int limit = length <= 3 ? 1 : std::max(2, length / 3);
  return (!best.empty() && best_distance <= limit) ? best : std::string();
}

std::string JoinWords(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) {
    if (!text.empty()) text += ", ";
    text += word;
  }
  return text;
}

std::string UnknownKeyMessage(const std::string& key, const std::vector<std::string>& known) {
  std::string message = "unknown key '" + key + "'";
  const std::string suggestion = ClosestMatch(key, known);
  if (!suggestion.empty()) {
    message += "; did you mean '" + suggestion + "'?";
  } else if (!known.empty()) {
    message += "; valid keys: " + JoinWords(known);
  }
  return message;
}

}  // namespace tacsim
