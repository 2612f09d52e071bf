#pragma once
// A comma-separated list, as a flag gives it ("passive,lqg,im-smc"): its items
// in order, empty ones kept ("a,,b" is three), none for an empty text; and
// names as a message lists them ("a, b or c").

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

// names joined: "a", "a or b", "a, b or c" (`last` the word before the last one)
inline std::string listed(const std::vector<std::string>& names, const std::string& last) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? " " + last + " " : ", ") + names[i];
  return s;
}

// "a", "a or b", "a, b or c"
inline std::string one_of(const std::vector<std::string>& names) { return listed(names, "or"); }

// "a", "a and b", "a, b and c"
inline std::string all_of(const std::vector<std::string>& names) { return listed(names, "and"); }

}  // namespace elevsim
