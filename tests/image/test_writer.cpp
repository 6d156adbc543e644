// The writer's policy (src/image/atomic_file.cpp): what a target may be, links, modes and owners,
// access and the sticky rule, outputs that are inputs, durability, long names, signals, failed
// writes. Library-level tests first, then the same rules through the glance program.
#include "support.h"

#include "../../src/image/formats.h" // the policy's internal pieces: temp names, the sticky rule

#include <glance/core/error.h>
#include <glance/image/image.h>

#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <grp.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using glance::Image;

constexpr uid_t kNobody = 65534;

Image gradient(int w, int h) {
    Image img(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = img.at(x, y);
            p[0] = float(x) / float(w);
            p[1] = float(y) / float(h);
            p[2] = 0.25f;
        }
    return img;
}

struct stat stat_of(const std::string& path) {
    struct stat st {};
    EXPECT_EQ(stat(path.c_str(), &st), 0) << path;
    return st;
}

struct stat lstat_of(const std::string& path) {
    struct stat st {};
    EXPECT_EQ(lstat(path.c_str(), &st), 0) << path;
    return st;
}

mode_t mode_of(const std::string& path) { return stat_of(path).st_mode & 07777; }

bool is_one_line(const std::string& err) { return !err.empty() && err.find('\n') == err.size() - 1; }

// Runs fn in a child process (as the user `as`, when given and this process may switch to it)
// and returns the child's glance::Error message ("" if none), or "<status N>" if it died.
template <class Fn> std::string in_child(Fn&& fn, uid_t as = uid_t(-1)) {
    int pipefd[2];
    if (pipe(pipefd) != 0) return "<pipe failed>";
    const pid_t pid = fork();
    if (pid == 0) {
        close(pipefd[0]);
        if (as != uid_t(-1) && (setgroups(0, nullptr) != 0 || setgid(as) != 0 || setuid(as) != 0)) _exit(90);
        std::string message;
        try {
            fn();
        } catch (const glance::Error& e) {
            message = e.what();
        } catch (...) {
            _exit(91);
        }
        const ssize_t n = write(pipefd[1], message.data(), message.size());
        _exit(n == ssize_t(message.size()) ? 0 : 92);
    }
    close(pipefd[1]);
    std::string message;
    char buf[512];
    for (ssize_t n; (n = read(pipefd[0], buf, sizeof buf)) > 0;) message.append(buf, std::size_t(n));
    close(pipefd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        return "<status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)) + ">";
    return message;
}

// A scratch folder that the user nobody can enter (and, with sticky, write: mode 1777).
void open_to_everyone(const test::ScratchDir& dir, mode_t mode) { ASSERT_EQ(chmod(dir.path.c_str(), mode), 0); }

} // namespace

// ---- 1. only regular files are replaced ---------------------------------------------------------

TEST(ImageWriter, AFifoIsRefusedAndStaysAFifo) {
    test::ScratchDir dir;
    const std::string fifo = dir / "pipe.png";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
    const std::string err = test::error_of([&] { glance::check_writable(fifo); });
    EXPECT_NE(err.find(fifo + ": is a FIFO (named pipe), not a regular file"), std::string::npos) << err;
    EXPECT_NE(test::error_of([&] { glance::write_image(fifo, gradient(2, 2)); }), "");
    EXPECT_TRUE(S_ISFIFO(lstat_of(fifo).st_mode));
    EXPECT_EQ(dir.file_count(), 1u) << "no temporary file left";
}

TEST(ImageWriter, DevicesAreRefusedAndStayDevices) {
    for (const char* name : {"/dev/null", "/dev/full"}) {
        const std::string dev = name;
        const struct stat before = lstat_of(dev);
        ASSERT_TRUE(S_ISCHR(before.st_mode)) << dev;
        const std::string err = test::error_of([&] { glance::check_writable(dev); });
        EXPECT_EQ(err, dev + ": is a character device, not a regular file");
        EXPECT_NE(test::error_of([&] { glance::write_text_atomic(dev, "text"); }), "");
        const struct stat after = lstat_of(dev);
        EXPECT_TRUE(S_ISCHR(after.st_mode)) << dev;
        EXPECT_EQ(after.st_rdev, before.st_rdev);
        EXPECT_EQ(after.st_ino, before.st_ino) << dev << " was not replaced";
    }
}

TEST(ImageWriter, SocketsAndFoldersAreRefused) {
    test::ScratchDir dir;
    const std::string sock = dir / "s.png";
    const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    ASSERT_LT(sock.size(), sizeof addr.sun_path);
    std::memcpy(addr.sun_path, sock.c_str(), sock.size() + 1);
    ASSERT_EQ(bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
    EXPECT_NE(test::error_of([&] { glance::check_writable(sock); }).find("is a socket, not a regular file"), std::string::npos);
    EXPECT_TRUE(S_ISSOCK(lstat_of(sock).st_mode));
    close(fd);

    fs::create_directory(dir / "folder.png");
    EXPECT_NE(test::error_of([&] { glance::write_image(dir / "folder.png", gradient(2, 2)); }).find("is a directory, not a regular file"),
              std::string::npos);
    EXPECT_TRUE(fs::is_directory(dir / "folder.png"));
    EXPECT_EQ(dir.file_count(), 2u);
}

// ---- 2. symbolic links ------------------------------------------------------------------------

TEST(ImageWriter, ASymlinkIsFollowedAndStaysALink) {
    test::ScratchDir dir;
    fs::create_directory(dir / "real");
    test::write_bytes(dir / "real/out.pfm", "old");
    fs::create_symlink("real/out.pfm", dir / "link.pfm");
    glance::write_image(dir / "link.pfm", gradient(3, 2));
    EXPECT_TRUE(S_ISLNK(lstat_of(dir / "link.pfm").st_mode)) << "the link stays a link";
    EXPECT_EQ(fs::read_symlink(dir / "link.pfm"), "real/out.pfm");
    EXPECT_EQ(glance::load_image(dir / "real/out.pfm").width, 3) << "the file it points to was replaced";
    EXPECT_EQ(dir.file_count(), 2u) << "no temporary file beside the link";
    std::size_t in_real = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir / "real")) ++in_real;
    EXPECT_EQ(in_real, 1u) << "no temporary file beside the target";
}

TEST(ImageWriter, ADanglingSymlinkOrALoopIsRefused) {
    test::ScratchDir dir;
    fs::create_symlink("nowhere.png", dir / "dangling.png");
    const std::string err = test::error_of([&] { glance::check_writable(dir / "dangling.png"); });
    EXPECT_NE(err.find("is a symbolic link to 'nowhere.png', which does not exist"), std::string::npos) << err;
    EXPECT_NE(test::error_of([&] { glance::write_image(dir / "dangling.png", gradient(2, 2)); }), "");
    EXPECT_FALSE(fs::exists(dir / "nowhere.png"));
    EXPECT_TRUE(S_ISLNK(lstat_of(dir / "dangling.png").st_mode));

    fs::create_symlink("b.png", dir / "a.png");
    fs::create_symlink("a.png", dir / "b.png");
    EXPECT_NE(test::error_of([&] { glance::check_writable(dir / "a.png"); }).find("cannot follow the symbolic link"), std::string::npos);
    EXPECT_EQ(dir.file_count(), 3u);
}

// ---- 3. modes and owners ----------------------------------------------------------------------

TEST(ImageWriter, AnExistingFileKeepsItsMode) {
    test::ScratchDir dir;
    for (const mode_t mode : {mode_t(0600), mode_t(0640), mode_t(0664), mode_t(0755)}) {
        const std::string path = dir / "out.pfm";
        test::write_bytes(path, "old");
        ASSERT_EQ(chmod(path.c_str(), mode), 0);
        glance::write_image(path, gradient(2, 2));
        EXPECT_EQ(mode_of(path), mode);
        EXPECT_EQ(glance::load_image(path).width, 2);
    }
    const std::string path = dir / "out.pfm";
    ASSERT_EQ(chmod(path.c_str(), 06755), 0);
    glance::write_image(path, gradient(2, 2));
    EXPECT_EQ(mode_of(path), mode_t(0755)) << "setuid and setgid are not carried over to new contents";
}

TEST(ImageWriter, ANewFileGets0666LessTheUmask) {
    test::ScratchDir dir;
    const mode_t old_mask = umask(027);
    glance::write_image(dir / "a.pfm", gradient(2, 2));
    umask(002);
    glance::write_text_atomic(dir / "b.txt", "b");
    umask(old_mask);
    EXPECT_EQ(mode_of(dir / "a.pfm"), mode_t(0640));
    EXPECT_EQ(mode_of(dir / "b.txt"), mode_t(0664));
}

TEST(ImageWriter, AsRootTheOwnerAndGroupAreKept) {
    if (geteuid() != 0) GTEST_SKIP() << "needs root to give a file to another user";
    test::ScratchDir dir;
    const std::string path = dir / "theirs.pfm";
    test::write_bytes(path, "old");
    ASSERT_EQ(chown(path.c_str(), kNobody, kNobody), 0);
    ASSERT_EQ(chmod(path.c_str(), 0604), 0);
    glance::write_image(path, gradient(2, 2));
    const struct stat st = stat_of(path);
    EXPECT_EQ(st.st_uid, kNobody);
    EXPECT_EQ(st.st_gid, gid_t(kNobody));
    EXPECT_EQ(st.st_mode & 07777, mode_t(0604));
    EXPECT_EQ(glance::load_image(path).width, 2);
}

// ---- 4. access and the sticky rule ------------------------------------------------------------

TEST(ImageWriter, StickyRuleDecision) {
    using glance::detail::sticky_forbids;
    const mode_t sticky = S_IFDIR | 01777, plain = S_IFDIR | 0777;
    EXPECT_TRUE(sticky_forbids(sticky, 0, 1000, 1001, false)) << "someone else's file in someone else's sticky folder";
    EXPECT_FALSE(sticky_forbids(sticky, 0, 1001, 1001, false)) << "one's own file";
    EXPECT_FALSE(sticky_forbids(sticky, 1001, 1000, 1001, false)) << "one's own folder";
    EXPECT_FALSE(sticky_forbids(sticky, 0, 1000, 1001, true)) << "CAP_FOWNER";
    EXPECT_FALSE(sticky_forbids(plain, 0, 1000, 1001, false)) << "no sticky bit";
}

TEST(ImageWriter, AReadOnlyFileIsRefusedForANormalUser) {
    test::ScratchDir dir;
    const std::string path = dir / "ro.pfm";
    test::write_bytes(path, "old");
    ASSERT_EQ(chmod(path.c_str(), 0444), 0);
    std::string err;
    if (geteuid() == 0) {
        open_to_everyone(dir, 0777);
        ASSERT_EQ(chown(path.c_str(), kNobody, kNobody), 0);
        err = in_child([&] { glance::check_writable(path); }, kNobody);
        EXPECT_NE(in_child([&] { glance::write_image(path, gradient(2, 2)); }, kNobody), "");
    } else {
        err = test::error_of([&] { glance::check_writable(path); });
        EXPECT_NE(test::error_of([&] { glance::write_image(path, gradient(2, 2)); }), "");
    }
    EXPECT_EQ(err, path + ": the file cannot be written (Permission denied)");
    EXPECT_EQ(test::read_bytes(path), "old");
    EXPECT_EQ(dir.file_count(), 1u);
}

TEST(ImageWriter, AFolderOneCannotWriteIsRefused) {
    test::ScratchDir dir;
    std::string err;
    if (geteuid() == 0) {
        open_to_everyone(dir, 0755); // root's folder: nobody may enter, not write
        err = in_child([&] { glance::check_writable(dir / "new.pfm"); }, kNobody);
    } else {
        open_to_everyone(dir, 0555);
        err = test::error_of([&] { glance::check_writable(dir / "new.pfm"); });
        open_to_everyone(dir, 0700);
    }
    EXPECT_NE(err.find("cannot create files in the folder"), std::string::npos) << err;
    EXPECT_EQ(dir.file_count(), 0u);
}

TEST(ImageWriter, StickyFolderRefusesSomeoneElsesFile) {
    if (geteuid() != 0) GTEST_SKIP() << "needs root to make files of two users";
    test::ScratchDir dir;
    open_to_everyone(dir, 01777); // like /tmp, owned by root
    const std::string roots = dir / "roots.pfm", own = dir / "own.pfm";
    test::write_bytes(roots, "root's");
    ASSERT_EQ(chmod(roots.c_str(), 0666), 0); // writable by all: only the sticky rule stops it
    test::write_bytes(own, "nobody's");
    ASSERT_EQ(chown(own.c_str(), kNobody, kNobody), 0);

    const std::string err = in_child([&] { glance::check_writable(roots); }, kNobody);
    EXPECT_NE(err.find("belongs to another user, in a folder with the sticky bit"), std::string::npos) << err;
    EXPECT_EQ(in_child([&] { glance::write_image(own, gradient(2, 2)); }, kNobody), "") << "one's own file is fine";
    EXPECT_EQ(glance::load_image(own).width, 2);
    EXPECT_EQ(stat_of(own).st_uid, kNobody);
    EXPECT_EQ(test::read_bytes(roots), "root's");
    EXPECT_EQ(dir.file_count(), 2u);
    // Root (CAP_FOWNER) may replace anyone's file there.
    EXPECT_EQ(test::error_of([&] { glance::check_writable(own); }), "");
}

// ---- 5. an output must not be an input --------------------------------------------------------

TEST(ImageWriter, AnOutputThatIsAnInputIsRefused) {
    test::ScratchDir dir;
    const std::string map = dir / "map.hdr";
    glance::write_image(map, gradient(4, 2));
    fs::create_hard_link(map, dir / "hard.hdr");
    fs::create_symlink("map.hdr", dir / "sym.hdr");
    for (const std::string& out : {map, dir / "hard.hdr", dir / "sym.hdr"}) {
        const std::string err = test::error_of([&] { glance::check_not_an_input(out, {"sphere", map}); });
        EXPECT_EQ(err, out + ": is the same file as the input " + map + "; the output must not replace an input");
    }
    // The input named through a link is the same file too.
    EXPECT_NE(test::error_of([&] { glance::check_not_an_input(map, {dir / "sym.hdr"}); }), "");
    EXPECT_EQ(test::error_of([&] { glance::check_not_an_input(dir / "other.hdr", {map}); }), "") << "does not exist";
    test::write_bytes(dir / "other.hdr", "x");
    EXPECT_EQ(test::error_of([&] { glance::check_not_an_input(dir / "other.hdr", {map, "default", "teapot"}); }), "");
}

TEST(ImageWriter, BuiltInNamesAreNotFiles) {
    test::ScratchDir dir;
    test::write_bytes(dir / "teapot", "a file that happens to be called teapot");
    fs::create_symlink("teapot", dir / "out.png");
    const std::string cwd = fs::current_path().string();
    fs::current_path(dir.path);
    const std::string err = test::error_of([&] { glance::check_not_an_input("out.png", {"teapot", "default"}); });
    const std::string err_file = test::error_of([&] { glance::check_not_an_input("out.png", {"./teapot"}); });
    fs::current_path(cwd);
    EXPECT_EQ(err, "") << "the name teapot is the built-in model, not the file";
    EXPECT_NE(err_file, "") << "./teapot is the file";
}

// ---- 7. long names ----------------------------------------------------------------------------

TEST(ImageWriter, TemporaryNamesFitNameMax) {
    for (const std::size_t n : {std::size_t(1), std::size_t(243), std::size_t(244), std::size_t(255)}) {
        const std::string name(n, 'x');
        const std::string temp = glance::detail::temp_name_for(name, 255);
        EXPECT_LE(temp.size(), 255u) << n;
        EXPECT_EQ(temp.rfind(".tmp-"), temp.size() - 11) << temp;
        EXPECT_EQ(temp[0], '.');
    }
    EXPECT_EQ(glance::detail::temp_name_for("a.png", 255).substr(0, 11), ".a.png.tmp-");
    // A shortened name is never cut inside a UTF-8 sequence (é is two bytes).
    std::string accents;
    while (accents.size() < 250) accents += "\xc3\xa9";
    const std::string temp = glance::detail::temp_name_for(accents, 255);
    EXPECT_EQ(temp.size(), 1u + 242u + 11u) << "243 bytes would split the 122nd é";
    EXPECT_EQ(temp.substr(1, 242), accents.substr(0, 242));
}

TEST(ImageWriter, A255ByteNameIsWrittenAndA256ByteNameIsRefused) {
    test::ScratchDir dir;
    const std::string longest = dir / (std::string(251, 'n') + ".pfm");
    glance::check_writable(longest);
    glance::write_image(longest, gradient(2, 2));
    EXPECT_EQ(glance::load_image(longest).width, 2);
    glance::write_image(longest, gradient(3, 2)); // and replaced
    EXPECT_EQ(glance::load_image(longest).width, 3);
    EXPECT_EQ(dir.file_count(), 1u);
    const std::string too_long = dir / (std::string(252, 'n') + ".pfm");
    EXPECT_NE(test::error_of([&] { glance::check_writable(too_long); }).find("the file name is 256 bytes long"), std::string::npos);
}

// ---- 8. signals -------------------------------------------------------------------------------

namespace {
// In a child: a write in progress (temporary file created, some bytes written), then sig.
// Returns the child's end: 128 + signal, or its exit status.
int signalled_mid_write(const test::ScratchDir& dir, int sig, bool ignore_first = false) {
    const pid_t pid = fork();
    if (pid == 0) {
        const rlimit no_core{0, 0};
        setrlimit(RLIMIT_CORE, &no_core);
        sigset_t none;
        sigemptyset(&none);
        sigprocmask(SIG_SETMASK, &none, nullptr);
        std::signal(sig, ignore_first ? SIG_IGN : SIG_DFL);
        glance::install_interrupt_cleanup();
        try {
            glance::detail::AtomicFile file(dir / "out.pfm");
            const std::vector<unsigned char> bytes(4096, 'z');
            file.write(bytes.data(), bytes.size());
            if (dir.file_count() != 2) _exit(3); // the temporary file must exist, or the test proves nothing
            raise(sig);
        } catch (...) {
            _exit(4);
        }
        _exit(0); // still alive (an ignored signal): the destructor has removed the temporary file
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}
} // namespace

TEST(ImageWriter, EveryFatalSignalRemovesTheTemporaryFile) {
    for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGALRM, SIGUSR1, SIGUSR2, SIGXCPU, SIGXFSZ,
                          SIGVTALRM, SIGPROF, SIGABRT, SIGSYS, int(SIGRTMIN), int(SIGRTMAX)}) {
        test::ScratchDir dir;
        test::write_bytes(dir / "out.pfm", "previous");
        EXPECT_EQ(signalled_mid_write(dir, sig), 128 + sig) << strsignal(sig) << ": ends by the signal itself";
        EXPECT_EQ(test::read_bytes(dir / "out.pfm"), "previous") << strsignal(sig);
        EXPECT_EQ(dir.file_count(), 1u) << strsignal(sig) << ": the temporary file is removed";
    }
}

TEST(ImageWriter, AnIgnoredSignalStaysIgnored) {
    test::ScratchDir dir;
    test::write_bytes(dir / "out.pfm", "previous");
    EXPECT_EQ(signalled_mid_write(dir, SIGHUP, true), 0) << "nohup's SIG_IGN is kept";
    EXPECT_EQ(dir.file_count(), 1u) << "the destructor removed the unfinished temporary file";
}

// ---- 9. a failing write -------------------------------------------------------------------------

TEST(ImageWriter, AWriteThatFailsLeavesTheOldFileAndNoTemporary) {
    // RLIMIT_FSIZE makes write(2) fail part-way (EFBIG, with SIGXFSZ ignored): a short write, then
    // an error, as on a full disk.
    test::ScratchDir dir;
    test::write_bytes(dir / "out.pfm", "previous");
    const std::string err = in_child([&] {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit small{10000, 10000};
        setrlimit(RLIMIT_FSIZE, &small);
        glance::write_image(dir / "out.pfm", gradient(64, 64)); // 49 KB
    });
    EXPECT_EQ(err, dir / "out.pfm" + ": write failed (File too large)");
    EXPECT_EQ(test::read_bytes(dir / "out.pfm"), "previous");
    EXPECT_EQ(dir.file_count(), 1u);
}

TEST(ImageWriter, AWriteKilledBySigxfszLeavesTheOldFileAndNoTemporary) {
    test::ScratchDir dir;
    test::write_bytes(dir / "out.pfm", "previous");
    const std::string err = in_child([&] {
        const rlimit no_core{0, 0};
        setrlimit(RLIMIT_CORE, &no_core);
        std::signal(SIGXFSZ, SIG_DFL);
        glance::install_interrupt_cleanup();
        const rlimit small{10000, 10000};
        setrlimit(RLIMIT_FSIZE, &small);
        glance::write_image(dir / "out.pfm", gradient(64, 64));
    });
    EXPECT_EQ(err, "<status " + std::to_string(128 + SIGXFSZ) + ">");
    EXPECT_EQ(test::read_bytes(dir / "out.pfm"), "previous");
    EXPECT_EQ(dir.file_count(), 1u);
}

TEST(ImageWriter, TheTemporaryFileIsWrittenThroughACloseOnExecDescriptor) {
    test::ScratchDir dir;
    glance::detail::AtomicFile file(dir / "out.pfm");
    int found = 0;
    for (const auto& e : fs::directory_iterator("/proc/self/fd")) {
        std::error_code ec;
        const fs::path to = fs::read_symlink(e.path(), ec);
        if (ec || to != fs::path(file.temp_path())) continue;
        ++found;
        const int fd = std::stoi(e.path().filename().string());
        EXPECT_TRUE(fcntl(fd, F_GETFD) & FD_CLOEXEC);
        EXPECT_EQ(fcntl(fd, F_GETFL) & O_ACCMODE, O_WRONLY);
    }
    EXPECT_EQ(found, 1) << "one descriptor on the temporary file";
}

// ---- the same rules through the glance program ------------------------------------------------

TEST(WriterCli, DevicesAndFifosAreRefusedBeforeRendering) {
    const auto r = test::run_glance("fresnel -o /dev/full");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, "glance: error: /dev/full: is a character device, not a regular file\n");
    EXPECT_TRUE(S_ISCHR(lstat_of("/dev/full").st_mode));

    test::ScratchDir dir;
    ASSERT_EQ(mkfifo((dir / "f.png").c_str(), 0644), 0);
    // A render of some seconds: the refusal must come before it.
    const auto big = test::run_glance("render teapot --size 1000x1000 --spp 16 -o '" + (dir / "f.png") + "'");
    EXPECT_EQ(big.status, 1);
    EXPECT_TRUE(is_one_line(big.err)) << big.err;
    EXPECT_NE(big.err.find("f.png: is a FIFO (named pipe), not a regular file"), std::string::npos) << big.err;
    EXPECT_TRUE(S_ISFIFO(lstat_of(dir / "f.png").st_mode));
    const auto null = test::run_glance("render sphere --size 8x8 -q -o /dev/null");
    EXPECT_EQ(null.status, 1);
    EXPECT_TRUE(S_ISCHR(lstat_of("/dev/null").st_mode));
}

TEST(WriterCli, AnOutputThatIsAnInputIsRefusedBeforeRendering) {
    test::ScratchDir dir;
    const std::string map = dir / "map.hdr";
    glance::write_image(map, gradient(16, 8));
    const std::string before = test::read_bytes(map);
    fs::create_hard_link(map, dir / "hard.hdr");
    fs::create_symlink("map.hdr", dir / "sym.hdr");
    for (const std::string& out : {map, dir / "hard.hdr", dir / "sym.hdr"}) {
        const auto r = test::run_glance("render sphere --size 8x8 -q --env '" + map + "' -o '" + out + "'");
        EXPECT_EQ(r.status, 1) << out;
        EXPECT_TRUE(is_one_line(r.err)) << r.err;
        EXPECT_NE(r.err.find("is the same file as the input " + map), std::string::npos) << r.err;
        EXPECT_EQ(test::read_bytes(map), before) << out;
    }
    glance::write_image(dir / "map.png", gradient(16, 8));
    const auto r = test::run_glance("compare sphere --size 8x8 -q --env '" + (dir / "map.png") + "' -o '" + (dir / "map.png") + "'");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("is the same file as the input"), std::string::npos) << r.err;
    EXPECT_EQ(glance::load_image(dir / "map.png").width, 16);
    // The same map to another output works.
    const auto ok = test::run_glance("render sphere --size 8x8 -q --env '" + map + "' -o '" + (dir / "out.png") + "'");
    EXPECT_EQ(ok.status, 0) << ok.err;
}

TEST(WriterCli, SymlinksModesAndLongNames) {
    test::ScratchDir dir;
    test::write_bytes(dir / "target.png", "old");
    ASSERT_EQ(chmod((dir / "target.png").c_str(), 0600), 0);
    fs::create_symlink("target.png", dir / "link.png");
    const auto r = test::run_glance("render sphere --size 8x8 -q -o link.png", dir.path.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(S_ISLNK(lstat_of(dir / "link.png").st_mode));
    EXPECT_EQ(glance::load_image(dir / "target.png").width, 8);
    EXPECT_EQ(mode_of(dir / "target.png"), mode_t(0600)) << "was 0644 before the fix";

    const std::string longest = std::string(251, 'l') + ".png";
    const auto l = test::run_glance("render sphere --size 8x8 -q -o " + longest, dir.path.string());
    EXPECT_EQ(l.status, 0) << l.err;
    EXPECT_EQ(glance::load_image(dir / longest).width, 8);
    EXPECT_EQ(dir.file_count(), 3u);
}

TEST(WriterCli, AReadOnlyFileIsRefusedForNobody) {
    if (geteuid() != 0) GTEST_SKIP() << "needs root to run the program as another user";
    if (std::system("command -v runuser >/dev/null 2>&1") != 0) GTEST_SKIP() << "no runuser";
    if (std::system("runuser -u nobody -- '" GLANCE_EXE "' --version >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "nobody cannot run " GLANCE_EXE;
    test::ScratchDir dir;
    open_to_everyone(dir, 0777);
    const std::string path = dir / "ro.png";
    test::write_bytes(path, "old");
    ASSERT_EQ(chown(path.c_str(), kNobody, kNobody), 0);
    ASSERT_EQ(chmod(path.c_str(), 0444), 0);
    const std::string err_file = dir / "err.txt";
    const int raw = std::system(("runuser -u nobody -- '" GLANCE_EXE "' render sphere --size 8x8 -q -o '" + path + "' 2>'" +
                                 err_file + "'").c_str());
    EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 1);
    EXPECT_EQ(test::read_bytes(err_file), "glance: error: " + path + ": the file cannot be written (Permission denied)\n");
    EXPECT_EQ(test::read_bytes(path), "old");
}

TEST(WriterCli, TheDataAndTheFolderAreSyncedAroundTheRename) {
    if (std::system("command -v strace >/dev/null 2>&1") != 0) GTEST_SKIP() << "no strace";
    test::ScratchDir dir;
    const std::string log = dir / "trace.txt";
    // LeakSanitizer cannot run under ptrace: a sanitizer build traces without it.
    const int raw = std::system(("cd '" + dir.path.string() + "' && ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" strace -f -qq -o '" + log +
                                 "' -e trace=fsync,fdatasync,rename,renameat,renameat2 '" GLANCE_EXE
                                 "' render sphere --size 8x8 -q -o out.png >/dev/null 2>&1")
                                    .c_str());
    if (!WIFEXITED(raw) || WEXITSTATUS(raw) != 0) GTEST_SKIP() << "strace cannot trace here";
    const std::string trace = test::read_bytes(log);
    const std::size_t rename = trace.find("\"out.png\"");
    ASSERT_NE(rename, std::string::npos) << trace;
    const std::size_t before = trace.rfind("fsync(", rename), after = trace.find("fsync(", rename);
    EXPECT_NE(before, std::string::npos) << "the data is fsync'ed before the rename:\n" << trace;
    EXPECT_NE(after, std::string::npos) << "the folder is fsync'ed after the rename:\n" << trace;
}
