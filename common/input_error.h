#pragma once
// Bad input from a user (a file, a flag, a value): the command prints the
// message, writes nothing and exits with status 2.

#include <stdexcept>
#include <string>

namespace elevsim {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace elevsim
