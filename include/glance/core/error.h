// glance/core/error.h — the one exception type glance throws for bad input.
//
// what() is a complete one-line message that names the file (or the field) and the problem, ready
// to print after "glance: error: ". Internal invariants use assert, not this.
#pragma once

#include "glance/core/export.h"

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace glance {

class GLANCE_API Error : public std::runtime_error {
  public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
    /// An error in one field of a parameter struct: what() is "<field>: <problem>". The library
    /// names fields as its structs do ("ior", "size", "fresnel"); a front end that knows them
    /// by other names (the CLI's flags) reads field() and problem() and says it its own way.
    Error(std::string field, const std::string& problem)
        : std::runtime_error(field + ": " + problem), field_(std::move(field)), problem_(problem) {}
    const std::string& field() const { return field_; }     ///< empty when the error names a file
    const std::string& problem() const { return problem_; } ///< what() without the field

  private:
    std::string field_, problem_;
};

/// The first line of a library's message (they sometimes span several), for a one-line error.
inline std::string first_line(std::string_view message) {
    while (!message.empty() && (message.front() == '\n' || message.front() == '\r')) message.remove_prefix(1);
    return std::string(message.substr(0, message.find_first_of("\r\n")));
}

/// A value from the user or a file as a message quotes it: at most max_bytes of it, then "..."
/// (a 5000-character option value is not echoed whole; the message stays one short line).
inline std::string cut(std::string_view value, std::size_t max_bytes = 64) {
    return value.size() <= max_bytes ? std::string(value) : std::string(value.substr(0, max_bytes)) + "...";
}

/// The text with everything that could act on a terminal made visible: C0 control characters
/// and DEL as \n, \r, \t, \e or \xNN, bytes that are not UTF-8 as \xNN, and the UTF-8 C1
/// controls (U+0080..U+009F) and bidirectional overrides (U+202A..U+202E, U+2066..U+2069) as
/// \u{NNNN}. Idempotent (backslashes are left as they are), so a message escaped where it was
/// made is not escaped twice. Every path, URI and string from a file or the command line
/// passes through it before it reaches the terminal (the CLI prints messages through it).
GLANCE_API std::string printable(std::string_view text);

} // namespace glance
