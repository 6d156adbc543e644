#include "cli.h"

#include "glance/core/error.h"

#include <cctype>
#include <string>

namespace glance::cli {

std::vector<std::string> split_model_list(std::string_view text) {
    std::vector<std::string> out;
    for (std::string& item : split_list(text)) {
        const bool number = !item.empty() && (std::isdigit(static_cast<unsigned char>(item[0])) || item[0] == '.' ||
                                              item[0] == '-' || item[0] == '+');
        if (number && !out.empty() && out.back().find(':') != std::string::npos) out.back() += "," + item;
        else if (!item.empty()) out.push_back(std::move(item));
    }
    return out;
}

} // namespace glance::cli
