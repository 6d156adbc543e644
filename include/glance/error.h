// glance/error.h — the one exception type glance throws for bad input.
//
// what() is a complete one-line message that names the file (or option) and the problem, ready
// to print after "glance: error: ". Internal invariants use assert, not this.
#pragma once

#include <stdexcept>
#include <string>

namespace glance {

class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

} // namespace glance
