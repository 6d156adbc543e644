// The options of render, compare and view as flags: made from the library's options table
// (glance/options/options.h), one CLI11 option per row the command takes; and the checks of the files a
// command writes.
#include "commands.h"

#include "glance/core/error.h"

#include <fmt/core.h>

#include <algorithm>

namespace glance::cli {

void warn(bool quiet, const std::string& message) {
    if (!quiet) fmt::print(stderr, "glance: warning: {}\n", printable(message));
}

std::string flag_of(std::string_view key) {
    std::string flag = "--" + std::string(key);
    std::replace(flag.begin(), flag.end(), '_', '-');
    return flag;
}

namespace {
unsigned front_of(OptionSet set) {
    return set == OptionSet::Render ? front::render : set == OptionSet::Compare ? front::compare : front::view;
}
} // namespace

void add_render_options(CLI::App& cmd, RenderArgs& a, OptionSet set) {
    a.front = front_of(set);
    for (const OptionInfo& o : render_options()) {
        if (!(o.fronts & a.front)) continue;
        const std::string help = spell_help(o.help, [](std::string_view key) { return flag_of(key); });
        const std::string name = o.positional ? std::string(o.key)
                                              : (o.short_flag ? std::string("-") + o.short_flag + "," : std::string()) + flag_of(o.key);
        CLI::Option* added = nullptr;
        if (o.type == OptionType::Flag) {
            a.flag.push_back(false);
            added = cmd.add_flag(name, a.flag.back(), help);
            a.text.emplace_back();
        } else {
            a.text.emplace_back();
            added = cmd.add_option(name, a.text.back(), help)->type_name(std::string(o.form));
            if (o.type == OptionType::List) added->expected(1);
            if (!o.default_text.empty()) added->default_str(std::string(o.default_text));
            a.flag.push_back(false);
        }
        a.options.push_back(&o);
        a.given.push_back(added);
    }
}

RenderJob parse_render_args(const RenderArgs& a) {
    RenderJob job = default_job(a.front);
    for (std::size_t i = 0; i < a.options.size(); ++i) {
        if (a.given[i]->count() == 0) continue;
        const OptionInfo& o = *a.options[i];
        if (o.type == OptionType::Flag) set_option(job, o, bool(a.flag[i]));
        else set_option(job, o, parse_option_text(o, a.text[i]));
    }
    complete_job(job);
    job.write.comment = a.command_line;
    return job;
}

ImageFormat check_output_image(const std::string& path, const RenderJob& job) {
    const ImageFormat format = format_from_path(path);
    if (format == ImageFormat::Pfm && job.settings.film.background.kind == Background::Kind::Transparent)
        throw Error(path + ": PFM has no alpha channel; write .exr or .png for --background transparent");
    if (!job.settings.film.layers.empty() && format != ImageFormat::Exr)
        throw Error(path + ": --aov writes named layers, which only .exr can hold");
    check_writable(path);
    check_not_an_input(path, {job.model, job.env});
    return format;
}

void check_not_a_model_file(const std::string& output, const Scene& scene) { check_not_an_input(output, scene.files); }

void report_loading(const RenderJob& job, const Scene& scene, const Environment& env) {
    if (scene.report.degenerate_triangles > 0)
        warn(job.quiet, fmt::format("{}: skipped {} degenerate triangles", job.model, scene.report.degenerate_triangles));
    if (scene.report.repaired_normals > 0)
        warn(job.quiet, fmt::format("{}: recomputed {} unusable normals", job.model, scene.report.repaired_normals));
    if (scene.report.skipped_cameras > 0)
        warn(job.quiet, fmt::format("{}: skipped {} cameras (orthographic, or unusable: glance info lists the rest)", job.model,
                                  scene.report.skipped_cameras));
    if (env.stats().replaced_texels > 0)
        warn(job.quiet, fmt::format("{}: replaced {} NaN, infinite, negative or out-of-range values", job.env,
                                  env.stats().replaced_texels));
}

} // namespace glance::cli
