// Interrupting a render: SIGINT or SIGTERM leaves neither a partial image nor a temporary file,
// keeps an existing target as it was, and exits with 128 + signal.
#include "support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <spawn.h>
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
    pid_t pid = 0;
    if (posix_spawn(&pid, GLANCE_EXE, nullptr, nullptr, argv.data(), environ) != 0) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(1500)); // well into the render
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void expect_only_the_old_file(const test::ScratchDir& dir) {
    EXPECT_EQ(test::read_bytes(dir / "out.png"), "previous image");
    EXPECT_EQ(dir.file_count(), 1u) << "no temporary file remains";
}
} // namespace

TEST(Interrupt, SigintLeavesNoPartialOrTemporaryFile) {
    test::ScratchDir dir;
    test::write_bytes(dir / "out.png", "previous image");
    EXPECT_EQ(interrupted_status(SIGINT, dir), 130);
    expect_only_the_old_file(dir);
}

TEST(Interrupt, SigtermLeavesNoPartialOrTemporaryFile) {
    test::ScratchDir dir;
    test::write_bytes(dir / "out.png", "previous image");
    EXPECT_EQ(interrupted_status(SIGTERM, dir), 143);
    expect_only_the_old_file(dir);
}
