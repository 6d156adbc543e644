// libFuzzer harness: the command-line value parsers (vectors, sizes, numbers, Fresnel models,
// backgrounds, tone maps, integers, the comma lists of --ior/--material and of --panels/--models).
// The first byte picks the parser; the rest is the text.
#include "cli/cli.h"

#include <glance/core/error.h>
#include <glance/fresnel/fresnel_model.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
    try {
        switch (data[0] % 9) {
        case 0: {
            const glm::vec3 v = glance::cli::parse_vec3(text, "--v");
            if (!std::isfinite(v.x + v.y + v.z)) __builtin_trap();
            break;
        }
        case 1: {
            const auto [w, h] = glance::cli::parse_size(text, "--size");
            if (w < 1 || h < 1) __builtin_trap();
            break;
        }
        case 2:
            if (!std::isfinite(glance::cli::parse_number(text, "--n"))) __builtin_trap();
            break;
        case 3: { // a Fresnel model: in range, and written back to the same choice
            const glance::FresnelChoice c = glance::parse_fresnel_model(text);
            const glance::ModelParameter& p = glance::model_info(c.model).parameter;
            for (int i = 0; i < c.given; ++i)
                if (!(c.values[i] >= p.lo && c.values[i] <= p.hi)) __builtin_trap();
            if (!(glance::parse_fresnel_model(glance::to_string(c)) == c)) __builtin_trap();
            break;
        }
        case 4: glance::cli::parse_background(text); break;
        case 5: glance::parse_tone_map(text); break;
        case 6: glance::cli::parse_int(text, "--i", -5, 4096); break;
        case 7: { // a list: one item more than commas, and joined back it is the text
            const std::vector<std::string> items = glance::cli::split_list(text);
            if (text.empty() != items.empty()) __builtin_trap();
            if (text.empty()) break;
            std::string joined;
            for (std::size_t i = 0; i < items.size(); ++i) joined += (i ? "," : "") + items[i];
            if (joined != text || items.size() != std::size_t(std::count(text.begin(), text.end(), ',')) + 1) __builtin_trap();
            break;
        }
        case 8: { // a model list: no empty item, and joined back it is the list without its empty items
            std::string expected;
            for (const std::string& item : glance::cli::split_list(text))
                if (!item.empty()) expected += (expected.empty() ? "" : ",") + item;
            std::string joined;
            for (const std::string& item : glance::cli::split_model_list(text)) {
                if (item.empty()) __builtin_trap();
                joined += (joined.empty() ? "" : ",") + item;
            }
            if (joined != expected) __builtin_trap();
            break;
        }
        }
    } catch (const glance::Error&) {
    }
    return 0;
}
