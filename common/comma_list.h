#pragma once
// A comma-separated list, as a flag gives it ("passive,lqg,im-smc"): its items
// in order, empty ones kept ("a,,b" is three), none for an empty text.

#include <sstream>
#include <string>
#include <vector>

namespace elevsim {

inline std::vector<std::string> comma_list(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  return items;
}

}  // namespace elevsim
