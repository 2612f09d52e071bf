#pragma once
// The name of a list closest to a mistyped word, by edit distance (the
// insertions, deletions and substitutions between them): "did you mean".

#include <algorithm>
#include <string>
#include <vector>

namespace elevsim {

inline size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// the first of `names` nearest to `word`; empty for no names
inline std::string closest_name(const std::string& word, const std::vector<std::string>& names) {
  std::string closest;
  size_t best = std::string::npos;
  for (const std::string& n : names)
    if (const size_t d = edit_distance(word, n); d < best) best = d, closest = n;
  return closest;
}

}  // namespace elevsim
