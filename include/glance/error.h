// glance/error.h — the one exception type glance throws for bad input.
//
// what() is a complete one-line message that names the file (or option) and the problem, ready
// to print after "glance: error: ". Internal invariants use assert, not this.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace glance {

class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// The first line of a library's message (they sometimes span several), for a one-line error.
inline std::string first_line(std::string_view message) {
    while (!message.empty() && (message.front() == '\n' || message.front() == '\r')) message.remove_prefix(1);
    return std::string(message.substr(0, message.find_first_of("\r\n")));
}

} // namespace glance
