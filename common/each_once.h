#pragma once
// Each text of a list once, in the order of its first appearance (a run's
// notes, which every preparation of a car may repeat).

#include <algorithm>
#include <string>
#include <vector>

namespace elevsim {

inline std::vector<std::string> each_once(const std::vector<std::string>& texts) {
  std::vector<std::string> once;
  for (const auto& t : texts)
    if (std::find(once.begin(), once.end(), t) == once.end()) once.push_back(t);
  return once;
}

}  // namespace elevsim
