// The file-access policy of glance/io/file_access.h, on POSIX.
#include "glance/io/file_access.h"

#include "glance/core/error.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace glance {

namespace {

std::string errno_text(int e) { return std::strerror(e); }

FileKind kind_of(mode_t mode) {
    if (S_ISREG(mode)) return FileKind::Regular;
    if (S_ISDIR(mode)) return FileKind::Directory;
    if (S_ISLNK(mode)) return FileKind::Symlink;
    if (S_ISFIFO(mode)) return FileKind::Fifo;
    if (S_ISCHR(mode)) return FileKind::CharDevice;
    if (S_ISBLK(mode)) return FileKind::BlockDevice;
    if (S_ISSOCK(mode)) return FileKind::Socket;
    return FileKind::Other;
}

std::string mib(std::uint64_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

// Owns a file descriptor.
struct Fd {
    int fd = -1;
    explicit Fd(int f) : fd(f) {}
    ~Fd() {
        if (fd > 2) close(fd);
    }
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
};

// Reads up to `bytes` bytes (all of them unless the file ends first); retries on EINTR.
std::size_t read_up_to(int fd, unsigned char* out, std::size_t bytes, const std::string& name) {
    std::size_t got = 0;
    while (got < bytes) {
        const ssize_t n = ::read(fd, out + got, bytes - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw Error(name + ": read failed (" + errno_text(errno) + ")");
        if (n == 0) break;
        got += std::size_t(n);
    }
    return got;
}

// A stream (FIFO, pipe, terminal on standard input): read until its end, refused past the limit.
std::vector<unsigned char> read_stream(int fd, const std::string& name, const ReadLimits& limits) {
    std::vector<unsigned char> bytes;
    constexpr std::size_t chunk = std::size_t(1) << 20;
    for (;;) {
        const std::size_t old = bytes.size();
        bytes.resize(old + chunk);
        const std::size_t got = read_up_to(fd, bytes.data() + old, chunk, name);
        bytes.resize(old + got);
        if (bytes.size() > limits.max_file_bytes)
            throw Error(name + ": more than the input limit of " + mib(limits.max_file_bytes) + ", refused");
        if (got < chunk) return bytes;
    }
}

class PosixFileSystem final : public FileSystem {
  public:
    std::optional<std::string> real_path(const std::string& path) const override {
        char buf[PATH_MAX];
        if (!::realpath(path.c_str(), buf)) return std::nullopt;
        return std::string(buf);
    }
    FileKind kind(const std::string& real) const override {
        struct stat st {};
        if (::lstat(real.c_str(), &st) != 0) return FileKind::Missing;
        return kind_of(st.st_mode);
    }
    std::uint64_t size(const std::string& real) const override {
        struct stat st {};
        if (::lstat(real.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return 0;
        return std::uint64_t(st.st_size);
    }
    std::vector<unsigned char> read_exactly(const std::string& real, std::uint64_t bytes,
                                            const std::string& prefix) const override {
        // O_NOFOLLOW: the last component must not have become a link; O_NONBLOCK: a FIFO
        // swapped in cannot block the open.
        const Fd f(::open(real.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NOFOLLOW | O_NONBLOCK));
        if (f.fd < 0) throw Error(prefix + ": cannot open (" + errno_text(errno) + ")");
        struct stat st {};
        if (::fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode) || std::uint64_t(st.st_size) < bytes)
            throw Error(prefix + ": changed while it was being opened, refused");
        // The descriptor's own path: a folder on the way must not have been swapped for a link.
        char buf[PATH_MAX];
        const std::string self = "/proc/self/fd/" + std::to_string(f.fd);
        const ssize_t n = ::readlink(self.c_str(), buf, sizeof buf - 1);
        if (n > 0 && std::string(buf, std::size_t(n)) != real)
            throw Error(prefix + ": changed while it was being opened, refused");
        std::vector<unsigned char> out(bytes);
        if (read_up_to(f.fd, out.data(), out.size(), prefix) != bytes)
            throw Error(prefix + ": shrank while it was being read");
        return out;
    }
};

// RFC 3986 §3.1: scheme = ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":".
bool starts_with_scheme(std::string_view s) {
    if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
    for (const char c : s) {
        if (c == ':') return true;
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '-' && c != '.') return false;
    }
    return false;
}

} // namespace

std::string lower_extension(std::string_view path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    return ext;
}

std::string_view describe(FileKind kind) {
    switch (kind) {
    case FileKind::Missing: return "missing";
    case FileKind::Regular: return "a regular file";
    case FileKind::Directory: return "a directory";
    case FileKind::Symlink: return "a symbolic link";
    case FileKind::Fifo: return "a FIFO";
    case FileKind::CharDevice: return "a character device";
    case FileKind::BlockDevice: return "a block device";
    case FileKind::Socket: return "a socket";
    case FileKind::Other: break;
    }
    return "not a regular file";
}

std::vector<unsigned char> read_user_file(const std::string& path, const ReadLimits& limits) {
    if (path == "-") return read_stream(STDIN_FILENO, "standard input", limits);
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) throw Error(path + ": cannot open (" + errno_text(errno) + ")");
    Fd f(fd);
    struct stat st {};
    if (::fstat(f.fd, &st) != 0) throw Error(path + ": cannot read its size (" + errno_text(errno) + ")");
    const FileKind kind = kind_of(st.st_mode);
    if (kind == FileKind::Fifo) {
        // The user chose a FIFO: wait for its writer and read it to the end, on this descriptor.
        // (A second, blocking open would wait for a *new* writer: one that opened while this
        // descriptor held the FIFO, wrote and closed, leaves its bytes here and no writer.)
        // poll() returns once there are bytes, or once a writer has come and gone (POLLHUP).
        pollfd p{f.fd, POLLIN, 0};
        while (::poll(&p, 1, -1) < 0)
            if (errno != EINTR) throw Error(path + ": cannot wait for the FIFO (" + errno_text(errno) + ")");
        const int flags = ::fcntl(f.fd, F_GETFL);
        if (flags < 0 || ::fcntl(f.fd, F_SETFL, flags & ~O_NONBLOCK) != 0)
            throw Error(path + ": cannot read the FIFO (" + errno_text(errno) + ")");
        return read_stream(f.fd, path, limits);
    }
    if (kind != FileKind::Regular) throw Error(path + ": is " + std::string(describe(kind)) + ", not a file");
    const auto size = std::uint64_t(st.st_size);
    if (size > limits.max_file_bytes)
        throw Error(path + ": is " + std::to_string(size) + " bytes, more than the input limit of " +
                    mib(limits.max_file_bytes) + ", refused");
    std::vector<unsigned char> bytes(size);
    if (read_up_to(f.fd, bytes.data(), bytes.size(), path) != size) throw Error(path + ": shrank while it was being read");
    return bytes;
}

const FileSystem& posix_file_system() {
    static const PosixFileSystem fs;
    return fs;
}

// ---- MemoryFileSystem ---------------------------------------------------------------------

namespace {
std::vector<std::string> components(const std::string& path) {
    std::vector<std::string> out;
    std::size_t pos = 0;
    while (pos < path.size()) {
        std::size_t end = path.find('/', pos);
        if (end == std::string::npos) end = path.size();
        if (end > pos) out.push_back(path.substr(pos, end - pos));
        pos = end + 1;
    }
    return out;
}
std::string join(const std::vector<std::string>& parts) {
    std::string out;
    for (const std::string& p : parts) out += "/" + p;
    return out.empty() ? "/" : out;
}
} // namespace

void MemoryFileSystem::add_file(const std::string& path, std::vector<unsigned char> bytes) {
    entries_[path] = Entry{FileKind::Regular, std::move(bytes), {}};
}
void MemoryFileSystem::add_folder(const std::string& path) { entries_[path] = Entry{FileKind::Directory, {}, {}}; }
void MemoryFileSystem::add_link(const std::string& path, std::string target) {
    entries_[path] = Entry{FileKind::Symlink, {}, std::move(target)};
}
void MemoryFileSystem::add_special(const std::string& path, FileKind kind) { entries_[path] = Entry{kind, {}, {}}; }
std::size_t MemoryFileSystem::reads(const std::string& real) const {
    const auto it = reads_.find(real);
    return it == reads_.end() ? 0 : it->second;
}

std::optional<std::string> MemoryFileSystem::real_path(const std::string& path) const {
    // Walk the components as the kernel does: "." stays, ".." goes up, a link is replaced by its
    // target (relative to the link's folder) and walked again; every folder on the way must exist.
    std::vector<std::string> todo = components(path), done;
    std::reverse(todo.begin(), todo.end());
    if (path.empty() || path[0] != '/') return std::nullopt; // absolute paths only
    int links = 0;
    while (!todo.empty()) {
        const std::string part = todo.back();
        todo.pop_back();
        if (part == ".") continue;
        if (part == "..") {
            if (!done.empty()) done.pop_back();
            continue;
        }
        done.push_back(part);
        const auto it = entries_.find(join(done));
        if (it == entries_.end()) return std::nullopt;
        if (it->second.kind == FileKind::Symlink) {
            if (++links > 40) return std::nullopt; // ELOOP
            done.pop_back();
            const std::string& t = it->second.target;
            if (!t.empty() && t[0] == '/') done.clear();
            std::vector<std::string> more = components(t);
            for (auto r = more.rbegin(); r != more.rend(); ++r) todo.push_back(*r);
        } else if (!todo.empty() && it->second.kind != FileKind::Directory) {
            return std::nullopt; // ENOTDIR
        }
    }
    return join(done);
}

FileKind MemoryFileSystem::kind(const std::string& real) const {
    if (real == "/") return FileKind::Directory;
    const auto it = entries_.find(real);
    return it == entries_.end() ? FileKind::Missing : it->second.kind;
}

std::uint64_t MemoryFileSystem::size(const std::string& real) const {
    const auto it = entries_.find(real);
    return it == entries_.end() || it->second.kind != FileKind::Regular ? 0 : it->second.bytes.size();
}

std::vector<unsigned char> MemoryFileSystem::read_exactly(const std::string& real, std::uint64_t bytes,
                                                          const std::string& prefix) const {
    const auto it = entries_.find(real);
    if (it == entries_.end() || it->second.kind != FileKind::Regular || it->second.bytes.size() < bytes)
        throw Error(prefix + ": changed while it was being opened, refused");
    ++reads_[real];
    return {it->second.bytes.begin(), it->second.bytes.begin() + std::ptrdiff_t(bytes)};
}

// ---- the policy -----------------------------------------------------------------------------

namespace {
constexpr std::size_t kMaxNameBytes = 255; // NAME_MAX of Linux's file systems: a longer name cannot exist
} // namespace

std::string check_relative_reference(std::string_view uri, std::string_view referrer, std::string_view what) {
    const auto refuse = [&](std::string_view rule) {
        // printable() here already: a NUL would end the message, which is a C string.
        return Error(std::string(referrer) + ": " + std::string(what) + " '" + printable(uri.substr(0, 200)) +
                     "' refused: " + std::string(rule));
    };
    if (uri.empty()) throw refuse("an empty file name");
    if (uri.find('\0') != std::string_view::npos) throw refuse("a file name with a NUL byte");
    for (const char c : uri)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) throw refuse("a file name with control characters");
    if (uri.find('\\') != std::string_view::npos) throw refuse("a backslash in a file name (use '/')");
    if (uri.front() == '/') throw refuse("an absolute path (only files in the model's folder may be read)");
    if (starts_with_scheme(uri)) throw refuse("a URI scheme (only relative file names and data: URIs are read)");
    std::string out;
    std::size_t pos = 0;
    while (pos <= uri.size()) {
        std::size_t end = uri.find('/', pos);
        if (end == std::string_view::npos) end = uri.size();
        const std::string_view part = uri.substr(pos, end - pos);
        if (part == "..") throw refuse("'..' leaves the model's folder");
        if (part.empty() && end != uri.size()) throw refuse("an empty path component");
        if (part.size() > kMaxNameBytes) throw refuse("a path component longer than 255 bytes, which no file here can have");
        if (!part.empty() && part != ".") {
            if (!out.empty()) out += '/';
            out += part;
        }
        pos = end + 1;
    }
    if (out.empty()) throw refuse("not a file name");
    return out;
}

ReferencedFiles::ReferencedFiles(const FileSystem* fs, std::string folder, std::string referrer, ReadLimits limits)
    : fs_(fs), folder_(std::move(folder)), referrer_(std::move(referrer)), limits_(limits),
      read_(std::make_shared<std::vector<std::string>>()) {}

std::string ReferencedFiles::resolve(std::string_view uri, std::string_view what) const {
    const std::string rel = check_relative_reference(uri, referrer_, what);
    const std::string name = referrer_ + ": " + std::string(what) + " '" + printable(uri.substr(0, 200)) + "'";
    if (!fs_) throw Error(name + " refused: this file may only embed its data (no file access here)");
    const std::optional<std::string> root = fs_->real_path(folder_.empty() ? "." : folder_);
    if (!root) throw Error(name + ": the model's folder cannot be resolved");
    // One message for a missing file and for a link that leads outside the folder: two would tell
    // whoever reads the message which paths outside the folder exist.
    const std::optional<std::string> real = fs_->real_path(*root + "/" + rel);
    const std::string inside = *root == "/" ? "/" : *root + "/";
    if (!real || real->compare(0, inside.size(), inside) != 0 || real->size() == inside.size())
        throw Error(name + ": " + std::string(kNotInFolder));
    const FileKind kind = fs_->kind(*real);
    if (kind != FileKind::Regular)
        throw Error(name + " refused: it is " + std::string(describe(kind)) + ", not a regular file");
    return *real;
}

std::vector<unsigned char> ReferencedFiles::read(std::string_view uri, std::optional<std::uint64_t> expected_size,
                                                 std::string_view what) const {
    const std::string real = resolve(uri, what);
    const std::string name = referrer_ + ": " + std::string(what) + " '" + printable(uri.substr(0, 200)) + "'";
    const std::uint64_t size = fs_->size(real);
    if (expected_size && size != *expected_size)
        throw Error(name + ": is " + std::to_string(size) + " bytes, but the model declares " +
                    std::to_string(*expected_size));
    if (size > limits_.max_file_bytes)
        throw Error(name + ": is " + std::to_string(size) + " bytes, more than the input limit of " +
                    mib(limits_.max_file_bytes) + ", refused");
    std::vector<unsigned char> bytes = fs_->read_exactly(real, size, name);
    read_->push_back(real);
    return bytes;
}

} // namespace glance
