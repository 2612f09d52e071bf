#pragma once
// A number as text, for messages, file names and files: printf's
// %.<digits>g, so that the default (6 digits) reads as "%g" and as
// std::ostream's default would.

#include <cstdio>
#include <string>

namespace elevsim {

inline std::string number_text(double v, int digits = 6) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

}  // namespace elevsim
