// glance/cli.h — the command-line front end: option value parsers and the commands.
//
// Every parser throws glance::Error with a one-line message that names the option and the
// problem; run() prints it as "glance: error: <message>" and returns a non-zero status.
#pragma once

#include "glance/render.h"

#include <glm/vec3.hpp>

#include <string_view>
#include <utility>

namespace glance::cli {

/// A finite number, in double precision (for tables) or float (for rendering).
double parse_real(std::string_view text, std::string_view option);
float parse_number(std::string_view text, std::string_view option);
/// A whole number in [lo, hi].
int parse_int(std::string_view text, std::string_view option, int lo, int hi);
/// "x,y,z" with three finite numbers.
glm::vec3 parse_vec3(std::string_view text, std::string_view option);
/// "WxH" with positive whole numbers (the size limit is checked by the renderer).
std::pair<int, int> parse_size(std::string_view text, std::string_view option);
/// "env", "transparent" or "r,g,b".
Background parse_background(std::string_view text);
/// "hdr" or "ldr".
EnvRange parse_env_range(std::string_view text);

/// The glance program: returns the process exit status.
int run(int argc, char** argv);

} // namespace glance::cli
