// Internal to the cli module: the command-line front end (the glance_cli library, linked into the glance program only):
// option value parsers and the commands.
//
// Every parser throws glance::Error with a one-line message that names the option and the
// problem; run() prints it as "glance: error: <message>" and returns a non-zero status. The
// library's own errors name fields, which run() reports by their flags (flags.cpp).
#pragma once

#include "glance/options/options.h"
#include "glance/render/render.h"

#include <glm/vec3.hpp>

#include <string_view>
#include <string>
#include <utility>
#include <vector>

namespace glance::cli {

// The grammar of values as text is the library's (glance/options/options.h); these are its names here.
using glance::parse_background;
using glance::parse_env_range;
using glance::parse_int;
using glance::parse_real;
using glance::parse_size;
using glance::parse_vec3;
using glance::split_list;
inline float parse_number(std::string_view text, std::string_view option) { return parse_float(text, option); }
/// A comma-separated list of Fresnel models, where numbers after a model belong to its
/// parameter: "exact,f82-tint:0.9,0.8,0.7,diff" has three items.
std::vector<std::string> split_model_list(std::string_view text);

/// The glance program: returns the process exit status.
int run(int argc, char** argv);

} // namespace glance::cli
