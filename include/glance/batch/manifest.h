// glance/batch/manifest.h — a batch run's manifest: JSON Lines, one record per item run.
//
// Each record is one line: the item's id, its status (ok, failed with its one-line error, or
// skipped when a rerun found its outputs as recorded), the parameters that decide its pixels,
// its outputs with their SHA-256, and its stage timings. Lines are only ever appended, each by
// one write(2) and fsync'ed before the next item starts, so a run killed at any moment (SIGKILL
// included) leaves every complete line as it was; a torn last line is dropped on the next open.
// The last record of an id is its state.
#pragma once

#include "glance/core/export.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace glance {

struct ManifestOutput {
    std::string path;   ///< relative to the output folder
    std::string sha256; ///< 64 hex digits
};

struct ManifestRecord {
    std::string id;
    std::string status;     ///< "ok", "failed" or "skipped"
    std::string parameters; ///< a JSON object (item_parameters, glance/batch/job.h)
    std::vector<ManifestOutput> outputs;
    std::vector<std::pair<std::string, double>> timings; ///< seconds per stage, in order
    std::string error;      ///< failed: the one-line message
};

/// The record as one line of JSON, without the line end.
GLANCE_API std::string manifest_line(const ManifestRecord& record);
/// The last record of each id in the file (none if it does not exist). A last line without its
/// line end (a write cut short) is ignored; any other line that is not a record is an error
/// naming the file and the line.
GLANCE_API std::map<std::string, ManifestRecord> read_manifest(const std::string& path);

/// Appends records to a manifest, each durable before append() returns.
class GLANCE_API ManifestWriter {
  public:
    /// Opens (creates) path for appending; a torn last line is cut off first.
    explicit ManifestWriter(const std::string& path);
    ~ManifestWriter();
    ManifestWriter(const ManifestWriter&) = delete;
    ManifestWriter& operator=(const ManifestWriter&) = delete;
    void append(const ManifestRecord& record);

  private:
    std::string path_;
    int fd_ = -1;
};

} // namespace glance
