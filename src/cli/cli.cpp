// The glance program's front: subcommands, their options, and one-line errors.
#include "cli.h"

#include "commands.h"
#include "glance/core/error.h"
#include "glance/fresnel/fresnel_model.h"
#include "glance/fresnel/materials.h"
#include "glance/scene/scene.h"
#include "glance/core/version.h"

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

namespace glance::cli {

namespace {

// Levenshtein distance (insertions, deletions, substitutions), for "did you mean".
std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// The candidate nearest to word, if it is near enough to be a typo (a third of its length).
std::string closest(std::string_view word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t best_distance = std::max<std::size_t>(1, word.size() / 3) + 1;
    for (const std::string& c : candidates) {
        const std::size_t d = edit_distance(word, c);
        if (d < best_distance) best = c, best_distance = d;
    }
    return best;
}

// The command line as one string, each argument quoted where a shell would need it (for the
// comment the image writers store).
std::string command_line(int argc, char** argv) {
    std::string out = "glance";
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_.,:/=+@%") ==
                                             std::string_view::npos;
        out += ' ';
        if (plain) {
            out += a;
            continue;
        }
        out += '\'';
        for (const char ch : a) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
        out += '\'';
    }
    return out;
}

// Every flag of a command, as typed: "--size", "-o".
std::vector<std::string> flags_of(const CLI::App& cmd) {
    std::vector<std::string> out;
    for (const CLI::Option* o : cmd.get_options()) {
        for (const std::string& n : o->get_lnames()) out.push_back("--" + n);
        for (const std::string& n : o->get_snames()) out.push_back("-" + n);
    }
    return out;
}

// The form of each option's value in --help ("--steps N"), instead of CLI11's "TEXT", for the options
// that are not the options table's: render, compare and view add the table's with its forms
// (add_render_options), which keep them.
void name_value_forms(CLI::App& app) {
    struct Form {
        std::string_view command, option, form;
    };
    static constexpr Form kForms[] = {
        {"compare", "panels", "PANEL,..."},
        {"view", "frames", "N"},           {"view", "screenshot", "FILE"},     {"view", "spin", "DEG"},
        {"view", "drop", "FILE"},          {"view", "keys", "KEYS"},
        {"fresnel", "model", "MODEL"},     {"fresnel", "ior", "ETA"},          {"fresnel", "f0", "F0"},
        {"fresnel", "f90", "F90"},         {"fresnel", "k", "K"},              {"fresnel", "material", "NAME"},
        {"fresnel", "angles", "DEG,..."},  {"fresnel", "steps", "N"},          {"fresnel", "format", "table|csv|json"},
        {"fresnel", "output", "FILE"},
        {"plot", "output", "FILE"},        {"plot", "ior", "ETA,..."},         {"plot", "models", "MODEL,..."},
        {"plot", "material", "NAME,..."},
        {"info", "file", "FILE"},
        {"batch", "job", "JOB.toml"},      {"batch", "output", "DIR"},        {"batch", "only", "PATTERN"},
        {"batch", "threads", "N"},
    };
    for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
        for (CLI::Option* o : sub->get_options()) {
            if (!o->get_type_name().starts_with("TEXT")) continue; // flags, help and the table's options
            const std::string name = o->get_single_name();
            std::string_view form = "VALUE";
            for (const Form& f : kForms)
                if (f.command == sub->get_name() && f.option == name) form = f.form;
            o->type_name(std::string(form));
        }
}

bool looks_like_a_model(std::string_view arg) {
    const std::string ext = lower_extension(arg);
    return is_builtin_model(arg) || ext == ".obj" || ext == ".gltf" || ext == ".glb";
}

} // namespace

int run(int argc, char** argv) {
    CLI::App app{"glance: Fresnel-modulated environment reflections (after Olano 2010)", "glance"};
    app.set_version_flag("--version", [] {
        const LibraryVersions v = library_versions();
        return fmt::format("glance {}\nEmbree {}, oneTBB {}, OpenEXR {}", version(), v.embree, v.tbb, v.openexr);
    });
    app.require_subcommand(0, 1);
    app.footer("Without a command, glance renders: `glance`, `glance sphere -o s.png` and `glance render ...` are one command.\n"
               "Exit status: 0 done; 1 bad input or a failure (one line on stderr names the file or option);\n"
               "2 a command line glance cannot parse; 128 + N killed by signal N (no partial output is left).");

    RenderArgs render_args;
    CLI::App* render_cmd = app.add_subcommand("render", "Render a model under an environment map (also without a command)");
    add_render_options(*render_cmd, render_args, OptionSet::Render);

    RenderArgs compare_args;
    std::string panels;
    bool panels_only = false;
    CLI::App* compare_cmd = app.add_subcommand("compare", "The note's four panels (constant 0.1, constant 0.5, "
                                                          "Schlick with an 8-bit map, Schlick with the HDR map) on one sheet");
    add_render_options(*compare_cmd, compare_args, OptionSet::Compare);
    compare_cmd->add_option("--panels", panels,
                            "Extra panels, comma-separated: " + aov_panels_help() +
                                "polarizer:DEG (exact Fresnel through a polarizing filter at DEG), or a Fresnel model:\n" + model_help());
    compare_cmd->add_flag("--panels-only", panels_only, "Only the --panels, without the note's four");

    RenderArgs view_args;
    ViewArgs va;
    CLI::App* view_cmd = app.add_subcommand("view", "A window on the model: orbit, flip between the note's panels (keys 1-4), "
                                                    "change every look parameter, drop in .hdr/.exr/.obj/.gltf files");
    add_render_options(*view_cmd, view_args, OptionSet::View);
    view_cmd->add_option("--frames", va.frames, "Render N frames, write --screenshot, and exit (scripts, tests, benchmarks)");
    view_cmd->add_option("--screenshot", va.screenshot,
                         "The image --frames writes, and the S key's (.png .exr .hdr .pfm; default glance-view-N.png)");
    view_cmd->add_option("--spin", va.spin, "Turn the camera about the model by DEG degrees each frame")->capture_default_str();
    view_cmd->add_option("--drop", va.drops, "After the first frame, load FILE as if dropped on the window (scripts, tests)");
    view_cmd->add_option("--keys", va.keys, "After the first frame (and --drop), press these keys: 1-4 f r s h (scripts, tests)");
    view_cmd->add_option("--drag", va.drags,
                         "After the keys, a left drag X0,Y0,X1,Y1 in window pixels, pressed, moved and released within "
                         "one frame (repeatable; scripts, tests)");

    FresnelArgs fa;
    CLI::App* fresnel_cmd = app.add_subcommand("fresnel", "Reflectance against the angle of incidence, as a table");
    fresnel_cmd->add_option("--model", fa.model, "Fresnel model:\n" + model_help())->capture_default_str();
    fresnel_cmd->add_option("--ior", fa.ior,
                            "Relative index eta = n2/n1 in " + eta_range() + " (default 1.5; below 1: from the denser side)");
    fresnel_cmd->add_option("--f0", fa.f0, "Reflectance at normal incidence in " + f0_range() + ", instead of --ior");
    fresnel_cmd->add_option("--f90", fa.f90, "Schlick's reflectance at 90 degrees in [0, 1] (default 1); as --model schlick:F90");
    fresnel_cmd->add_option("--k", fa.k, "Extinction coefficient in " + k_range() + ": the surface is a conductor eta + ik");
    fresnel_cmd->add_option("--material", fa.material, "Named material: " + material_names());
    fresnel_cmd->add_option("--angles", fa.angles, "Angles of incidence in degrees, e.g. 0,45,85");
    fresnel_cmd->add_option("--steps", fa.steps, "Evenly spaced angles 0..90 in N steps (default 18)");
    fresnel_cmd->add_option("--format", fa.format, "table | csv | json")->capture_default_str();
    fresnel_cmd->add_option("-o,--output", fa.output, "Write to a file instead of standard output");
    fresnel_cmd->add_flag("--schlick-error", fa.schlick_error,
                          "Schlick's largest absolute and relative error per material (--material NAME,... or all), "
                          "and for metals the fitted F82 tint and its error");

    PlotArgs pa;
    CLI::App* plot_cmd = app.add_subcommand("plot", "Plot F against angle (SVG or PNG)");
    plot_cmd->add_option("-o,--output", pa.output, "fresnel.svg or fresnel.png")->capture_default_str();
    plot_cmd->add_option("--ior", pa.iors, "Comma-separated indices, each in " + eta_range())->capture_default_str();
    plot_cmd->add_option("--models", pa.models, "Comma-separated Fresnel models (s and p are drawn for exact):\n" + model_help())
        ->capture_default_str();
    plot_cmd->add_option("--material", pa.materials, "Comma-separated named materials");

    std::string info_path;
    bool info_json = false;
    CLI::App* info_cmd = app.add_subcommand("info", "Describe an environment map or a model");
    info_cmd->add_option("file", info_path, "Environment map, model file, or built-in name")->required();
    info_cmd->add_flag("--json", info_json, "Machine-readable output");

    BatchArgs ba;
    CLI::App* batch_cmd = app.add_subcommand("batch", "Render every item of a job file: models x maps x looks x cameras "
                                                      "(turntables, orbit spheres), resumable (docs/BATCH.md)");
    batch_cmd->add_option("job", ba.job, "The job file (TOML): its keys are the render options' (glance batch --keys)");
    batch_cmd->add_option("-o,--output", ba.output_dir, "The folder of every output and of manifest.jsonl (default: the job file's name)");
    batch_cmd->add_option("--only", ba.only, "Only the items whose id matches PATTERN (a shell pattern: 'teapot/*')");
    batch_cmd->add_option("--threads", ba.threads, "Worker threads of each render, over the job's (0 = all cores)");
    batch_cmd->add_flag("--list", ba.list, "Print each item's id and outputs, render nothing");
    batch_cmd->add_flag("--keys", ba.keys, "Print the job file's option keys as a Markdown table");
    batch_cmd->add_flag("-q,--quiet", ba.quiet, "No progress lines, only the summary");

    name_value_forms(app);
    render_args.command_line = compare_args.command_line = view_args.command_line = command_line(argc, argv);

    // A command line without a command renders: the first argument is a model or an option of
    // render. Options before a command are a mistake worth naming, as is a misspelled command.
    std::vector<std::string> args(argv + 1, argv + argc);
    std::vector<std::string> commands;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) commands.push_back(sub->get_name());
    const auto is_command = [&](const std::string& a) { return std::find(commands.begin(), commands.end(), a) != commands.end(); };
    if (!args.empty() && !is_command(args[0]) && args[0] != "-h" && args[0] != "--help" && args[0] != "--version") {
        const auto later = std::find_if(args.begin() + 1, args.end(), is_command);
        if (args[0].starts_with('-') && later != args.end()) {
            fmt::print(stderr, "glance: error: options go after the command: glance {} {} ... (see glance --help)\n", printable(*later),
                       printable(args[0]));
            return 2;
        }
        if (!args[0].starts_with('-') && !looks_like_a_model(args[0])) {
            if (const std::string guess = closest(args[0], commands); !guess.empty()) {
                fmt::print(stderr, "glance: error: unknown command '{}'; did you mean '{}'? (see glance --help)\n", printable(args[0]), guess);
                return 2;
            }
        }
        args.insert(args.begin(), "render");
    }
    try {
        std::vector<std::string> reversed(args.rbegin(), args.rend()); // CLI11 takes them last first
        app.parse(reversed);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        // An unknown flag: name it and the nearest flag of its command.
        const CLI::App* cmd = nullptr;
        for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
            if (!args.empty() && sub->get_name() == args[0]) cmd = sub;
        if (cmd) {
            const std::vector<std::string> known = flags_of(*cmd);
            for (const std::string& a : args) {
                if (!a.starts_with('-') || a == "-" || a == "--") continue;
                const std::string flag = a.substr(0, a.find('='));
                if (std::find(known.begin(), known.end(), flag) != known.end()) continue;
                const std::string guess = closest(flag, known);
                fmt::print(stderr, "glance: error: {}: unknown option of glance {}{} (see glance {} --help)\n", printable(flag),
                           cmd->get_name(), guess.empty() ? "" : "; did you mean " + guess + "?", cmd->get_name());
                return 2;
            }
        }
        fmt::print(stderr, "glance: error: {} (see glance --help)\n", printable(e.what()));
        return 2;
    }
    install_interrupt_cleanup();
    const Command command = *batch_cmd     ? Command::Batch
                            : *info_cmd    ? Command::Info
                            : *compare_cmd ? Command::Compare
                            : *view_cmd    ? Command::View
                            : *fresnel_cmd ? Command::Fresnel
                            : *plot_cmd    ? Command::Plot
                                           : Command::Render; // "glance" alone renders the defaults
    try {
        switch (command) {
        case Command::Info: return do_info(info_path, info_json);
        case Command::Batch: return do_batch(ba);
        case Command::Compare: return do_compare(parse_render_args(compare_args), panels, panels_only);
        case Command::View: return do_view(parse_render_args(view_args), va);
        case Command::Fresnel: return do_fresnel(fa);
        case Command::Plot: return do_plot(pa);
        case Command::Render: return do_render(parse_render_args(render_args));
        }
    } catch (const Error& e) {
        fmt::print(stderr, "glance: error: {}\n", printable(message_for(command, e)));
    } catch (const std::bad_alloc&) {
        fmt::print(stderr, "glance: error: out of memory\n");
    } catch (const std::exception& e) {
        fmt::print(stderr, "glance: error: {}\n", printable(e.what()));
    }
    return 1;
}

} // namespace glance::cli
