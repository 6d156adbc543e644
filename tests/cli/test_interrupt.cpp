// Interrupting a render: SIGINT, SIGTERM, SIGHUP or SIGQUIT leaves neither a partial image nor a
// temporary file, keeps an existing target as it was, and ends the program by the signal (a shell
// sees 128 + signal). tests/image/test_writer.cpp covers every fatal signal during a write.
#include "support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>

extern char** environ;

namespace {
int interrupted_status(int sig, const test::ScratchDir& dir) {
    const std::string out = dir / "out.png";
    std::vector<std::string> args = {GLANCE_EXE, "render", "teapot", "--size", "2400x2400", "--spp", "64",
                                     "--quiet", "-o", out};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    // The child starts with these signals at their default action and unblocked, whatever this
    // process inherited (nohup, a background job), and dumps no core for SIGQUIT.
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t defaults, none;
    sigemptyset(&defaults);
    for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&defaults, s);
    sigemptyset(&none);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, GLANCE_EXE, nullptr, &attr, argv.data(), environ);
    posix_spawnattr_destroy(&attr);
    if (spawned != 0) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(1500)); // well into the render
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// A render killed by sig ends with the shell's 128 + sig and leaves only the old target.
void expect_signal_leaves_the_old_file(int sig) {
    test::ScratchDir dir;
    test::write_bytes(dir / "out.png", "previous image");
    EXPECT_EQ(interrupted_status(sig, dir), 128 + sig);
    EXPECT_EQ(test::read_bytes(dir / "out.png"), "previous image");
    EXPECT_EQ(dir.file_count(), 1u) << "no temporary file remains";
}
} // namespace

TEST(Interrupt, SigintLeavesNoPartialOrTemporaryFile) { expect_signal_leaves_the_old_file(SIGINT); }   // 130
TEST(Interrupt, SigtermLeavesNoPartialOrTemporaryFile) { expect_signal_leaves_the_old_file(SIGTERM); } // 143
TEST(Interrupt, SighupLeavesNoPartialOrTemporaryFile) { expect_signal_leaves_the_old_file(SIGHUP); }   // 129
TEST(Interrupt, SigquitLeavesNoPartialOrTemporaryFile) { expect_signal_leaves_the_old_file(SIGQUIT); } // 131
