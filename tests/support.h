// Helpers shared by the tests: scratch folders, files, and running the glance program.
#pragma once

#include <glance/core/error.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace test {

namespace fs = std::filesystem;

/// A fresh folder under the system temp folder, removed at scope exit.
struct ScratchDir {
    fs::path path;
    ScratchDir() {
        std::string tmpl = (fs::temp_directory_path() / "glance-test-XXXXXX").string();
        path = mkdtemp(tmpl.data());
    }
    ~ScratchDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::string operator/(const std::string& name) const { return (path / name).string(); }
    std::size_t file_count() const {
        std::size_t n = 0;
        for ([[maybe_unused]] const auto& e : fs::directory_iterator(path)) ++n;
        return n;
    }
};

inline void write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

inline std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct RunResult {
    int status = -1; ///< exit status, or 128 + signal
    std::string out, err;
};

/// Runs the glance program with a shell-quoted argument string.
inline RunResult run_glance(const std::string& args, const std::string& cwd = ".") {
    static int counter = 0;
    const fs::path base = fs::temp_directory_path() / ("glance-run-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    const std::string cmd = "cd '" + cwd + "' && '" GLANCE_EXE "' " + args + " >'" + base.string() + ".out' 2>'" +
                            base.string() + ".err' </dev/null";
    const int raw = std::system(cmd.c_str());
    RunResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.out = read_bytes(base.string() + ".out");
    r.err = read_bytes(base.string() + ".err");
    fs::remove(base.string() + ".out");
    fs::remove(base.string() + ".err");
    return r;
}

/// The message of the glance::Error that fn throws, or "" if it throws none.
template <class Fn> std::string error_of(Fn&& fn) {
    try {
        fn();
    } catch (const glance::Error& e) {
        return e.what();
    }
    return "";
}

inline std::string shared_data(const std::string& rel) { return std::string(GLANCE_SHARED_DATA) + "/" + rel; }

#define SKIP_WITHOUT_SHARED_DATA(rel)                                                              \
    if (!std::filesystem::exists(test::shared_data(rel))) GTEST_SKIP() << "no " << test::shared_data(rel)

} // namespace test
