// The one policy for every file glance writes (images, sheets, plots, tables), and the file reader.
//
// A write goes to a temporary file in the target's folder, written through its descriptor,
// fsync'ed, renamed over the target, and the folder fsync'ed. Before a byte is rendered (and
// again when the file is created) the target is checked:
//
// * a symbolic link is followed (realpath): the file it points to is replaced, the link stays;
//   a dangling link is refused (as cp(1) does), so a link never creates a file somewhere new;
// * an existing target must be a regular file: a device, FIFO, socket or folder is refused;
// * the real user must be able to write an existing target and to write and search its folder
//   (access(2)); in a folder with the sticky bit a file owned by someone else, in a folder owned
//   by someone else, is refused unless the process has CAP_FOWNER (the kernel's own rule);
// * the file name must fit the folder's NAME_MAX; the temporary name is shortened to fit;
// * the new file keeps the old one's permission bits (not setuid/setgid) and, when the process
//   runs as root, its owner and group; a new file gets 0666 & ~umask (default ACLs apply).
//
// A fatal signal removes the temporary file of every write in progress, then ends the process
// with the signal's default action.
#include "formats.h"

#include "glance/core/error.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <linux/capability.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>
#include <fcntl.h>

namespace glance::detail {

namespace {
std::string errno_text(int e) { return std::strerror(e); }
std::string errno_text() { return errno_text(errno); }

// ---- temporary files, for the signal handler ------------------------------------------------
// Fixed slots (a folder descriptor and a name that fits NAME_MAX), so that the handler touches
// nothing but lock-free atomics and async-signal-safe calls. state: 0 free, 1 being filled,
// 2 live. More concurrent writes than slots go unprotected (they still clean up on errors).
constexpr int kSlots = 32;
struct TempSlot {
    std::atomic<int> state{0};
    int dirfd = -1;
    char name[NAME_MAX + 1] = {};
};
TempSlot g_slots[kSlots];

int register_temp(int dirfd, const std::string& name) {
    if (name.size() > NAME_MAX) return -1;
    for (int i = 0; i < kSlots; ++i) {
        int expected = 0;
        if (!g_slots[i].state.compare_exchange_strong(expected, 1)) continue;
        g_slots[i].dirfd = dirfd;
        std::memcpy(g_slots[i].name, name.c_str(), name.size() + 1);
        g_slots[i].state.store(2);
        return i;
    }
    return -1;
}
void unregister_temp(int slot) {
    if (slot >= 0) g_slots[slot].state.store(0);
}

// Every signal whose default action ends the process and that a handler can catch.
const int kFatalSignals[] = {SIGHUP,  SIGINT,  SIGQUIT,   SIGILL,  SIGTRAP, SIGABRT, SIGBUS,  SIGFPE,
                             SIGUSR1, SIGSEGV, SIGUSR2,   SIGPIPE, SIGALRM, SIGTERM, SIGXCPU, SIGXFSZ,
                             SIGVTALRM, SIGPROF, SIGPOLL, SIGSYS,
#ifdef SIGSTKFLT
                             SIGSTKFLT,
#endif
#ifdef SIGPWR
                             SIGPWR,
#endif
};

sigset_t fatal_signal_set() {
    sigset_t set;
    sigemptyset(&set);
    for (const int sig : kFatalSignals) sigaddset(&set, sig);
    for (int sig = SIGRTMIN; sig <= SIGRTMAX; ++sig) sigaddset(&set, sig);
    return set;
}

extern "C" void on_fatal_signal(int sig) {
    for (TempSlot& s : g_slots)
        if (s.state.load() == 2) unlinkat(s.dirfd, s.name, 0);
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(sig, &dfl, nullptr);
    sigset_t self;
    sigemptyset(&self);
    sigaddset(&self, sig);
    sigprocmask(SIG_UNBLOCK, &self, nullptr);
    raise(sig);      // the default action: the process ends as if the handler had not been there
    _exit(128 + sig); // not reached
}

// Blocks the fatal signals while a temporary file is created and registered (or unregistered
// and removed), so that no signal can fall between the two.
class SignalsBlocked {
  public:
    SignalsBlocked() {
        const sigset_t set = fatal_signal_set();
        pthread_sigmask(SIG_BLOCK, &set, &old_);
    }
    ~SignalsBlocked() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
    SignalsBlocked(const SignalsBlocked&) = delete;
    SignalsBlocked& operator=(const SignalsBlocked&) = delete;

  private:
    sigset_t old_;
};

// ---- the target -----------------------------------------------------------------------------

bool has_cap_fowner() {
    __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
    __user_cap_data_struct data[_LINUX_CAPABILITY_U32S_3] = {};
    if (syscall(SYS_capget, &header, data) != 0) return geteuid() == 0;
    return (data[CAP_FOWNER / 32].effective & (1u << (CAP_FOWNER % 32))) != 0;
}

std::string temp_suffix() {
    static constexpr char kChars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    unsigned char r[6] = {};
    if (getrandom(r, sizeof r, GRND_NONBLOCK) != ssize_t(sizeof r)) {
        static std::atomic<unsigned> counter{0};
        const unsigned long long x = (static_cast<unsigned long long>(getpid()) << 32) ^
                                     static_cast<unsigned long long>(std::clock()) ^ (counter++ * 2654435761u);
        for (int i = 0; i < 6; ++i) r[i] = static_cast<unsigned char>(x >> (8 * i));
    }
    std::string s;
    for (const unsigned char b : r) s += kChars[b % (sizeof kChars - 1)];
    return s;
}

} // namespace

std::string_view describe_file_type(mode_t mode) {
    if (S_ISREG(mode)) return "a regular file";
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISSOCK(mode)) return "a socket";
    if (S_ISLNK(mode)) return "a symbolic link";
    return "not a regular file";
}

bool sticky_forbids(mode_t dir_mode, uid_t dir_uid, uid_t file_uid, uid_t uid, bool cap_fowner) {
    return (dir_mode & S_ISVTX) != 0 && file_uid != uid && dir_uid != uid && !cap_fowner;
}

std::string temp_name_for(const std::string& name, long name_max) {
    constexpr std::size_t kAdded = 1 + 5 + 6; // "." name ".tmp-" XXXXXX
    const std::size_t limit = name_max > long(kAdded) + 1 ? std::size_t(name_max) : std::size_t(NAME_MAX);
    std::size_t keep = std::min(name.size(), limit - kAdded);
    // Never cut a UTF-8 sequence in two.
    while (keep > 0 && keep < name.size() && (static_cast<unsigned char>(name[keep]) & 0xC0) == 0x80) --keep;
    std::string temp(1, '.');
    temp.append(name, 0, keep);
    temp.append(".tmp-");
    temp.append(temp_suffix());
    return temp;
}

WriteTarget::WriteTarget(const std::string& path) : given(path), shown(path) {
    if (path.empty()) throw Error("output: the file name is empty");
    std::string real = path;
    struct stat lst {};
    if (lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode)) {
        char buf[PATH_MAX];
        if (realpath(path.c_str(), buf) == nullptr) {
            const int e = errno;
            if (e == ENOENT) {
                char to[PATH_MAX] = {};
                const ssize_t n = readlink(path.c_str(), to, sizeof to - 1);
                throw Error(path + ": is a symbolic link to '" + std::string(to, n > 0 ? std::size_t(n) : 0) +
                            "', which does not exist (a dangling link is not followed to create a file)");
            }
            throw Error(path + ": cannot follow the symbolic link (" + errno_text(e) + ")");
        }
        real = buf;
        shown = path + " (a link to " + real + ")";
    }
    const std::filesystem::path p(real);
    name = p.filename().string();
    folder = p.has_parent_path() ? p.parent_path().string() : std::string(".");
    if (name.empty() || name == "." || name == "..") {
        struct stat st {};
        if (stat(real.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw Error(shown + ": is a directory, not a regular file");
        throw Error(shown + ": names a folder, not a file");
    }

    dirfd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirfd < 0 && errno == EACCES) { // a folder one may write but not list: -wx
        dirfd = open(folder.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
        folder_syncable = false;
    }
    if (dirfd < 0) {
        const int e = errno;
        if (e == ENOENT) throw Error(shown + ": the folder " + folder + " does not exist");
        if (e == ENOTDIR) throw Error(shown + ": " + folder + " is not a folder");
        throw Error(shown + ": cannot open the folder " + folder + " (" + errno_text(e) + ")");
    }
    name_max = fpathconf(dirfd, _PC_NAME_MAX);
    if (name_max <= 0) name_max = NAME_MAX;
    if (long(name.size()) > name_max)
        throw Error(shown + ": the file name is " + std::to_string(name.size()) + " bytes long, more than the " +
                    std::to_string(name_max) + " its folder allows");

    struct stat st {};
    if (fstatat(dirfd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0) {
        exists = true;
        old = st;
        if (!S_ISREG(st.st_mode))
            throw Error(shown + ": is " + std::string(describe_file_type(st.st_mode)) + ", not a regular file");
    } else if (errno != ENOENT) {
        throw Error(shown + ": " + errno_text());
    }

    // access(2) semantics (the real user and group), as the shell's test -w.
    if (faccessat(dirfd, ".", W_OK | X_OK, 0) != 0)
        throw Error(shown + ": cannot create files in the folder " + folder + " (" + errno_text() + ")");
    if (exists && faccessat(dirfd, name.c_str(), W_OK, 0) != 0)
        throw Error(shown + ": the file cannot be written (" + errno_text() + ")");
    struct stat dst {};
    if (fstat(dirfd, &dst) != 0) throw Error(shown + ": cannot stat the folder " + folder + " (" + errno_text() + ")");
    if (exists && sticky_forbids(dst.st_mode, dst.st_uid, st.st_uid, geteuid(), has_cap_fowner()))
        throw Error(shown + ": belongs to another user, in a folder with the sticky bit (" + folder +
                    "), so only its owner may replace it");
}

WriteTarget::~WriteTarget() {
    if (dirfd >= 0) close(dirfd);
}

AtomicFile::AtomicFile(const std::string& target) : target_(target) {
    const WriteTarget& t = target_;
    // Replacing a file: start private (0600), take its owner, then its permission bits, all before
    // a byte is written. A new file: 0666, less the umask (and as the folder's default ACL says).
    const mode_t create_mode = t.exists ? 0600 : 0666;
    {
        const SignalsBlocked blocked;
        for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
            const std::string name = temp_name_for(t.name, t.name_max);
            fd_ = openat(t.dirfd, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, create_mode);
            if (fd_ >= 0) temp_ = name;
            else if (errno != EEXIST)
                throw Error(t.shown + ": cannot create a file in the folder " + t.folder + " (" + errno_text() + ")");
        }
        if (fd_ < 0) throw Error(t.shown + ": cannot create a temporary file in the folder " + t.folder);
        slot_ = register_temp(t.dirfd, temp_);
    }
    if (!t.exists) return;
    try {
        struct stat now {};
        if (fstat(fd_, &now) != 0) throw Error(t.shown + ": cannot stat the new file (" + errno_text() + ")");
        if (now.st_uid != t.old.st_uid || now.st_gid != t.old.st_gid) {
            if (geteuid() == 0) {
                if (fchown(fd_, t.old.st_uid, t.old.st_gid) != 0)
                    throw Error(t.shown + ": cannot give the new file the old one's owner (" + errno_text() + ")");
            } else if (now.st_gid != t.old.st_gid) {
                [[maybe_unused]] const int ignored = fchown(fd_, uid_t(-1), t.old.st_gid); // the group, if allowed
            }
        }
        if ((now.st_mode & 07777) != (t.old.st_mode & 0777) && fchmod(fd_, t.old.st_mode & 0777) != 0)
            throw Error(t.shown + ": cannot give the new file the old one's permissions (" + errno_text() + ")");
    } catch (...) {
        discard(); // the destructor does not run for a constructor that throws
        throw;
    }
}

void AtomicFile::discard() {
    if (fd_ >= 0) close(fd_);
    fd_ = -1;
    if (!committed_ && !temp_.empty()) {
        const SignalsBlocked blocked;
        unlinkat(target_.dirfd, temp_.c_str(), 0);
        temp_.clear();
    }
    unregister_temp(slot_);
    slot_ = -1;
}

AtomicFile::~AtomicFile() { discard(); }

std::string AtomicFile::temp_path() const { return (std::filesystem::path(target_.folder) / temp_).string(); }

void AtomicFile::write(const unsigned char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd_, data, std::min<std::size_t>(size, std::size_t(1) << 30));
        if (n < 0) {
            if (errno == EINTR) continue;
            throw Error(target_.shown + ": write failed (" + errno_text() + ")");
        }
        if (n == 0) throw Error(target_.shown + ": write failed (no progress)");
        data += n;
        size -= std::size_t(n);
    }
}

void AtomicFile::commit() {
    const WriteTarget& t = target_;
    while (fsync(fd_) != 0)
        if (errno != EINTR) throw Error(t.shown + ": cannot flush the file to disk (" + errno_text() + ")");
    const int closed = close(fd_);
    fd_ = -1;
    if (closed != 0 && errno != EINTR) throw Error(t.shown + ": write failed on close (" + errno_text() + ")");
    // The target may have changed since it was checked: never rename over anything but a file.
    struct stat st {};
    if (fstatat(t.dirfd, t.name.c_str(), &st, AT_SYMLINK_NOFOLLOW) == 0 && !S_ISREG(st.st_mode))
        throw Error(t.shown + ": is now " + std::string(describe_file_type(st.st_mode)) + ", not a regular file");
    if (renameat(t.dirfd, temp_.c_str(), t.dirfd, t.name.c_str()) != 0)
        throw Error(t.shown + ": cannot rename the finished file into place (" + errno_text() + ")");
    committed_ = true;
    unregister_temp(slot_);
    slot_ = -1;
    if (t.folder_syncable && fsync(t.dirfd) != 0 && errno != EINVAL)
        throw Error(t.shown + ": written, but the folder could not be flushed to disk (" + errno_text() + ")");
}

void install_signal_handlers() {
    struct sigaction sa {};
    sa.sa_handler = on_fatal_signal;
    sa.sa_mask = fatal_signal_set(); // one cleanup at a time
    auto install = [&sa](int sig) {
        struct sigaction old {};
        // Only where the action is still the default: a signal the parent ignores (nohup, a
        // background job's SIGINT) stays ignored, and a handler someone else set (a sanitizer's
        // SIGSEGV) stays theirs.
        if (sigaction(sig, nullptr, &old) == 0 && !(old.sa_flags & SA_SIGINFO) && old.sa_handler == SIG_DFL)
            sigaction(sig, &sa, nullptr);
    };
    for (const int sig : kFatalSignals) install(sig);
    for (int sig = SIGRTMIN; sig <= SIGRTMAX; ++sig) install(sig);
}

void write_file_atomic(const std::string& path, const std::vector<unsigned char>& bytes) {
    AtomicFile file(path);
    file.write(bytes.data(), bytes.size());
    file.commit();
}

} // namespace glance::detail

void glance::install_interrupt_cleanup() { detail::install_signal_handlers(); }

void glance::check_not_an_input(const std::string& output, const std::vector<std::string>& inputs) {
    struct stat out {};
    if (output == "-") {
        // Standard output appended or redirected onto an input file (`-o - >> map.png`), as cat
        // refuses "input file is output file"; a pipe or a terminal is never an input file.
        if (fstat(STDOUT_FILENO, &out) != 0 || !S_ISREG(out.st_mode)) return;
    } else if (output.empty() || stat(output.c_str(), &out) != 0) {
        return; // nothing there yet: no input can be it
    }
    const std::string shown = output == "-" ? std::string("-o - (standard output)") : printable(output);
    for (const std::string& in : inputs) {
        if (in.empty() || in == "default" || in == "sphere" || in == "torus" || in == "teapot") continue; // built in
        struct stat st {};
        const bool known = in == "-" ? fstat(STDIN_FILENO, &st) == 0 : stat(in.c_str(), &st) == 0;
        if (known && st.st_dev == out.st_dev && st.st_ino == out.st_ino)
            throw Error(shown + ": is the same file as the input " + (in == "-" ? std::string("(standard input)") : printable(in)) +
                        "; the output must not replace an input");
    }
}
