// Internal to the cli module: glance batch's render loop over the items a run must render.
#pragma once

#include "commands.h"

#include "glance/batch/job.h"
#include "glance/batch/manifest.h"

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace glance::cli {

/// An item the run renders, with its parameters (item_parameters) for its record.
struct PendingItem {
    const JobItem* item = nullptr;
    std::string parameters;
};

struct BatchRun {
    std::filesystem::path dir;  ///< the output folder: every item's paths are relative to it
    std::optional<int> threads; ///< the command line's --threads, over the job's
    bool quiet = false;
    std::size_t done = 0, total = 0; ///< for the progress lines: items reported so far, of all
    std::size_t ok = 0;
    std::vector<std::string> failed; ///< ids
};

/// Renders the items, in the order given (job_items': by model, then map), loading each model
/// (and building its BVH) once and each map once, and appends one record per item to the
/// manifest after its files are written. A bad item is recorded as failed; the others go on.
void render_items(const Job& job, std::span<const PendingItem> items, BatchRun& run, ManifestWriter& manifest);

/// The progress line of an item, on stderr unless quiet.
void report_item(BatchRun& run, const std::string& id, const std::string& status, double seconds, const std::string& error = {});

} // namespace glance::cli
