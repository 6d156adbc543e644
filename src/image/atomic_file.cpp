#include "formats.h"

#include "glance/error.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

namespace glance::detail {

namespace {
std::string errno_text() { return std::strerror(errno); }

// The temporary file being written, for the signal handler: a fixed buffer, so the handler
// touches nothing but async-signal-safe calls.
char g_temp_path[4096];
std::atomic<bool> g_temp_active{false};

void register_temp(const std::string& path) {
    if (path.size() >= sizeof g_temp_path) return;
    std::memcpy(g_temp_path, path.c_str(), path.size() + 1);
    g_temp_active.store(true);
}
void unregister_temp() { g_temp_active.store(false); }

extern "C" void on_interrupt(int sig) {
    if (g_temp_active.load()) unlink(g_temp_path);
    _exit(128 + sig);
}

std::string temp_template(const std::string& target) {
    const std::filesystem::path p(target);
    const std::filesystem::path dir = p.has_parent_path() ? p.parent_path() : std::filesystem::path(".");
    std::string name = ".";
    name += p.filename().string();
    name += ".tmp-XXXXXX";
    return (dir / name).string();
}
} // namespace

std::vector<unsigned char> read_file(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path + ": cannot open (" + errno_text() + ")");
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) throw Error(path + ": cannot read the file size");
    constexpr std::streamoff max_size = std::streamoff(4) << 30; // 4 GiB: no sane input is larger
    if (size > max_size) throw Error(path + ": file larger than 4 GiB, refused");
    in.seekg(0, std::ios::beg);
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
        throw Error(path + ": read failed");
    return bytes;
}

AtomicFile::AtomicFile(const std::string& target) : target_(target) {
    std::string tmpl = temp_template(target);
    const int fd = mkstemp(tmpl.data());
    if (fd < 0) throw Error(target + ": cannot create a file there (" + errno_text() + ")");
    close(fd);
    temp_ = tmpl;
    register_temp(temp_);
}

AtomicFile::~AtomicFile() {
    if (!committed_) std::remove(temp_.c_str());
    unregister_temp();
}

void AtomicFile::commit() {
    // mkstemp makes the file 0600; give it the usual permissions of a new file.
    const mode_t mask = umask(0);
    umask(mask);
    std::filesystem::permissions(temp_, static_cast<std::filesystem::perms>(0666 & ~mask));
    if (std::rename(temp_.c_str(), target_.c_str()) != 0)
        throw Error(target_ + ": cannot rename the finished file into place (" + errno_text() + ")");
    committed_ = true;
}

void install_signal_handlers() {
    struct sigaction sa {};
    sa.sa_handler = on_interrupt;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
}

void write_file_atomic(const std::string& path, const std::vector<unsigned char>& bytes) {
    AtomicFile file(path);
    {
        std::ofstream out(file.temp_path(), std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        out.flush();
        if (!out) throw Error(path + ": write failed (disk full?)");
    }
    file.commit();
}

} // namespace glance::detail

void glance::install_interrupt_cleanup() { detail::install_signal_handlers(); }
