// glance batch JOB.toml: every item of a job (glance/batch/job.h), resumable through its
// manifest (glance/batch/manifest.h); docs/BATCH.md.
#include "batch_run.h"

#include "glance/core/error.h"
#include "glance/io/sha256.h"

#include <fmt/core.h>

#include <fnmatch.h>

#include <filesystem>
#include <system_error>

namespace glance::cli {

namespace {

namespace fs = std::filesystem;

std::string type_word(const OptionInfo& o) {
    switch (o.type) {
    case OptionType::Flag: return "boolean";
    case OptionType::Int: return "integer";
    case OptionType::Number: return "number";
    case OptionType::Vec3: return "[x, y, z] or \"x,y,z\"";
    case OptionType::Size: return "[w, h] or \"WxH\"";
    case OptionType::Text: return "string";
    case OptionType::List: return "[strings] or \"a,b\"";
    }
    return "string";
}

// The default output folder: the job file's name without its extension, in the current folder.
fs::path default_dir(const std::string& job) {
    const fs::path stem = fs::path(job).stem();
    return stem.empty() ? fs::path("batch") : stem;
}

// An item whose record is ok (or skipped) for the same parameters, with every output there and
// of the recorded SHA-256, is done.
bool up_to_date(const JobItem& item, const std::string& parameters, const ManifestRecord* record, const fs::path& dir) {
    if (!record || (record->status != "ok" && record->status != "skipped") || record->parameters != parameters) return false;
    std::vector<std::string> expected{item.output};
    if (!item.layers_output.empty() && item.layers_output != item.output) expected.push_back(item.layers_output);
    if (record->outputs.size() != expected.size()) return false;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const ManifestOutput& o = record->outputs[i];
        std::error_code ec;
        if (o.path != expected[i] || !fs::is_regular_file(dir / o.path, ec)) return false;
        try {
            if (sha256_file((dir / o.path).string()) != o.sha256) return false;
        } catch (const Error&) {
            return false;
        }
    }
    return true;
}

// A run killed by SIGKILL leaves the temporary file of the write it was in (the writer removes
// it on every other signal): ".NAME.tmp-XXXXXX" beside NAME. Removed before NAME is written again.
void remove_stale_temporaries(const fs::path& dir, const std::string& relative) {
    const fs::path target = dir / relative;
    const std::string prefix = "." + target.filename().string().substr(0, 200);
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(target.parent_path(), ec)) {
        const std::string name = e.path().filename().string();
        if (name.starts_with(prefix) && name.size() == prefix.size() + 11 && name.compare(prefix.size(), 5, ".tmp-") == 0 &&
            e.is_regular_file(ec))
            fs::remove(e.path(), ec);
    }
}

} // namespace

std::string batch_keys_table() {
    std::string out = "| key | value | default | meaning |\n|---|---|---|---|\n";
    for (const OptionInfo& o : render_options()) {
        if (!(o.fronts & front::batch)) continue;
        std::string help = spell_help(o.help, [](std::string_view k) { return "`" + std::string(k) + "`"; });
        for (char& c : help)
            if (c == '\n' || c == '|') c = c == '|' ? '/' : ' ';
        const std::string def = o.key == "output" ? std::string(kDefaultOutputPattern)
                              : o.default_text.empty() ? std::string("-") : std::string(o.default_text);
        if (o.key == "output") help = "The output name pattern: {model} {map} {look} {camera} {frame} {view}, numbers as {frame:04}";
        out += fmt::format("| `{}` | {} | `{}` | {} |\n", o.key, type_word(o), def, help);
    }
    return out;
}

int do_batch(const BatchArgs& args) {
    if (args.keys) {
        fmt::print("{}", batch_keys_table());
        return 0;
    }
    if (args.job.empty()) throw Error("give a job file: glance batch JOB.toml (see glance batch --help)");
    std::optional<int> threads;
    if (args.threads) threads = parse_int(*args.threads, "--threads", 0, kMaxThreads);
    const Job job = read_job(args.job);
    std::vector<JobItem> items = job_items(job);
    if (args.only) {
        std::erase_if(items, [&](const JobItem& i) { return fnmatch(args.only->c_str(), i.id.c_str(), 0) != 0; });
        if (items.empty()) throw Error(fmt::format("--only: '{}' matches no item of {} (glance batch {} --list)", printable(*args.only),
                                                   printable(args.job), printable(args.job)));
    }
    const fs::path dir = args.output_dir ? fs::path(*args.output_dir) : default_dir(args.job);
    if (args.list) {
        for (const JobItem& i : items)
            fmt::print("{}\t{}{}\n", i.id, (dir / i.output).string(),
                       i.layers_output.empty() || i.layers_output == i.output ? "" : "\t" + (dir / i.layers_output).string());
        return 0;
    }
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error(dir.string() + ": cannot create the output folder: " + ec.message());
    const std::string manifest_path = (dir / "manifest.jsonl").string();
    const std::map<std::string, ManifestRecord> previous = read_manifest(manifest_path);
    ManifestWriter manifest(manifest_path);

    BatchRun run;
    run.dir = dir, run.threads = threads, run.quiet = args.quiet, run.total = items.size();
    std::vector<PendingItem> pending;
    std::size_t skipped = 0;
    for (const JobItem& item : items) {
        std::string parameters = item_parameters(job, item);
        const auto found = previous.find(item.id);
        const ManifestRecord* record = found == previous.end() ? nullptr : &found->second;
        if (up_to_date(item, parameters, record, dir)) {
            ManifestRecord again = *record;
            again.status = "skipped", again.timings = {}, again.error = {};
            manifest.append(again);
            ++skipped;
            report_item(run, item.id, "skipped", 0.0);
            continue;
        }
        for (const std::string* path : {&item.output, &item.layers_output})
            if (!path->empty()) remove_stale_temporaries(dir, *path);
        pending.push_back({&item, std::move(parameters)});
    }
    render_items(job, pending, run, manifest);

    std::string summary = fmt::format("glance batch: {} items: {} rendered, {} skipped (up to date), {} failed", items.size(), run.ok,
                                      skipped, run.failed.size());
    if (!run.failed.empty()) {
        summary += ": ";
        for (std::size_t i = 0; i < run.failed.size() && i < 10; ++i) summary += (i ? ", " : "") + printable(run.failed[i]);
        if (run.failed.size() > 10) summary += fmt::format(" and {} more", run.failed.size() - 10);
        summary += fmt::format(" (their errors: {})", manifest_path);
    }
    fmt::print(stderr, "{}\n", summary);
    return run.failed.empty() ? 0 : 1;
}

} // namespace glance::cli
