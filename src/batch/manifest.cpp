// The manifest's lines (glance/batch/manifest.h): written by one append each, read back by id.
#include "glance/batch/manifest.h"

#include "glance/core/error.h"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace glance {

namespace {
using Json = nlohmann::ordered_json;

std::string errno_text() { return std::strerror(errno); }

ManifestRecord record_of(const Json& j) {
    ManifestRecord r;
    r.id = j.at("id").get<std::string>();
    r.status = j.at("status").get<std::string>();
    if (r.status != "ok" && r.status != "failed" && r.status != "skipped") throw Error("status", "not ok, failed or skipped");
    r.parameters = j.at("parameters").dump();
    const Json& outputs = j.at("outputs");
    for (std::size_t i = 0; i < outputs.size(); ++i)
        r.outputs.push_back({outputs.at(i).at("path").get<std::string>(), outputs.at(i).at("sha256").get<std::string>()});
    // The timings are the record's history, not its state: not read back.
    r.error = j.value("error", "");
    return r;
}
} // namespace

std::string manifest_line(const ManifestRecord& r) {
    Json j;
    j["id"] = r.id;
    j["status"] = r.status;
    j["parameters"] = r.parameters.empty() ? Json::object() : Json::parse(r.parameters);
    j["outputs"] = Json::array();
    for (const ManifestOutput& o : r.outputs) j["outputs"].push_back({{"path", o.path}, {"sha256", o.sha256}});
    j["timings"] = Json::object();
    for (const auto& [stage, seconds] : r.timings) j["timings"][stage] = seconds;
    if (!r.error.empty()) j["error"] = r.error;
    // Invalid UTF-8 (a path's bytes) is replaced, never a reason to lose the record.
    return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::map<std::string, ManifestRecord> read_manifest(const std::string& path) {
    std::map<std::string, ManifestRecord> out;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        if (errno == ENOENT) return out;
        throw Error(path + ": cannot open the manifest: " + errno_text());
    }
    std::stringstream text;
    text << in.rdbuf();
    const std::string all = text.str();
    int line_number = 0;
    for (std::size_t at = 0; at < all.size();) {
        const std::size_t end = all.find('\n', at);
        ++line_number;
        if (end == std::string::npos) break; // a torn last line: the run was killed while writing it
        const std::string line = all.substr(at, end - at);
        at = end + 1;
        try {
            ManifestRecord r = record_of(Json::parse(line));
            const std::string id = r.id;
            out[id] = std::move(r);
        } catch (const std::exception& e) {
            throw Error(fmt::format("{}:{}: not a manifest record ({}); move the file away to start the job afresh", path, line_number,
                                    first_line(e.what())));
        }
    }
    return out;
}

ManifestWriter::ManifestWriter(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
    if (fd_ < 0) throw Error(path + ": cannot open the manifest: " + errno_text());
    // Cut a torn last line (no line end) so the next record starts a line of its own.
    struct stat st {};
    if (::fstat(fd_, &st) != 0) throw Error(path + ": " + errno_text());
    off_t keep = st.st_size;
    char c = '\n';
    while (keep > 0 && ::pread(fd_, &c, 1, keep - 1) == 1 && c != '\n') --keep;
    if (keep != st.st_size && ::ftruncate(fd_, keep) != 0) {
        const std::string e = errno_text();
        ::close(fd_);
        throw Error(path + ": cannot cut its torn last line: " + e);
    }
}

ManifestWriter::~ManifestWriter() {
    if (fd_ >= 0) ::close(fd_);
}

void ManifestWriter::append(const ManifestRecord& record) {
    const std::string line = manifest_line(record) + "\n";
    // One write for the line (O_APPEND: at the end, whole); fsync before the next item starts.
    std::size_t done = 0;
    while (done < line.size()) {
        const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw Error(path_ + ": writing the manifest failed: " + errno_text());
        done += std::size_t(n);
    }
    if (::fsync(fd_) != 0) throw Error(path_ + ": fsync of the manifest failed: " + errno_text());
}

} // namespace glance
