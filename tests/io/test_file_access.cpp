// The file-access policy (glance/io/file_access.h), checked arithmetic and printable().
#include "support.h"

#include <glance/core/error.h>
#include <glance/io/file_access.h>

#include <nlohmann/json.hpp>

#include "../../src/io/checked.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <limits>
#include <random>

namespace {

using glance::ReferencedFiles;
__extension__ typedef unsigned __int128 u128; // exact reference arithmetic for the checks

std::string refusal(const ReferencedFiles& refs, const std::string& uri, std::optional<std::uint64_t> size = std::nullopt) {
    return test::error_of([&] { refs.read(uri, size, "buffer 0"); });
}

} // namespace

TEST(RelativeReference, PlainRelativePathsPassAndAreNormalised) {
    EXPECT_EQ(glance::check_relative_reference("a.bin", "m.gltf", "buffer"), "a.bin");
    EXPECT_EQ(glance::check_relative_reference("./sub/./a.bin", "m.gltf", "buffer"), "sub/a.bin");
    EXPECT_EQ(glance::check_relative_reference("./c:d.bin", "m.gltf", "buffer"), "c:d.bin");
}

TEST(RelativeReference, EveryEscapeIsRefusedWithTheRule) {
    const struct {
        std::string uri, rule;
    } cases[] = {
        {"../x.bin", "'..'"},
        {"sub/../../x.bin", "'..'"},
        {"..", "'..'"},
        {"/etc/shadow", "absolute path"},
        {"file:///etc/passwd", "URI scheme"},
        {"http://example.invalid/a.bin", "URI scheme"},
        {"c:d.bin", "URI scheme"},
        {"a\\..\\b", "backslash"},
        {std::string("a\0b", 3), "NUL"},
        {"a\x1b]0;pwned\x07", "control characters"},
        {"a//b", "empty path component"},
        {"", "empty file name"},
        {".", "not a file name"},
    };
    for (const auto& c : cases) {
        const std::string e = test::error_of([&] { glance::check_relative_reference(c.uri, "m.gltf", "buffer 3"); });
        EXPECT_NE(e.find("m.gltf: buffer 3"), std::string::npos) << e;
        EXPECT_NE(e.find(c.rule), std::string::npos) << "uri " << c.uri << ": " << e;
    }
}

TEST(ReferencedFiles, ReadsInsideTheFolderAndRefusesEverythingElse) {
    test::ScratchDir dir;
    const std::string model = dir / "model";
    std::filesystem::create_directories(model + "/sub");
    test::write_bytes(model + "/a.bin", "12345678");
    test::write_bytes(model + "/sub/b.bin", "abcd");
    test::write_bytes(dir / "outside.bin", "SECRET-BYTES");
    symlink((dir / "outside.bin").c_str(), (model + "/escape.bin").c_str());
    symlink("a.bin", (model + "/inside-link.bin").c_str());
    symlink("nowhere.bin", (model + "/dangling.bin").c_str());
    symlink("/dev/zero", (model + "/zero.bin").c_str());
    symlink("..", (model + "/up").c_str());
    mkfifo((model + "/fifo.bin").c_str(), 0600);
    std::filesystem::create_directories(model + "/folder.bin");

    const ReferencedFiles refs(&glance::posix_file_system(), model, "m.gltf");
    const auto a = refs.read("a.bin", 8, "buffer 0");
    EXPECT_EQ(std::string(a.begin(), a.end()), "12345678");
    const auto b = refs.read("sub/b.bin", std::nullopt, "image 1");
    EXPECT_EQ(std::string(b.begin(), b.end()), "abcd");
    const auto l = refs.read("inside-link.bin", 8, "buffer 0"); // a link that stays inside is followed
    EXPECT_EQ(std::string(l.begin(), l.end()), "12345678");

    EXPECT_NE(refusal(refs, "escape.bin").find("not found in the model's folder"), std::string::npos);
    EXPECT_NE(refusal(refs, "up/outside.bin").find("not found in the model's folder"), std::string::npos);
    EXPECT_NE(refusal(refs, "zero.bin").find("not found in the model's folder"), std::string::npos);
    EXPECT_NE(refusal(refs, "fifo.bin").find("a FIFO, not a regular file"), std::string::npos);
    EXPECT_NE(refusal(refs, "folder.bin").find("a directory, not a regular file"), std::string::npos);
    EXPECT_NE(refusal(refs, "dangling.bin").find("not found in the model's folder"), std::string::npos);
    EXPECT_NE(refusal(refs, "missing.bin").find("not found in the model's folder"), std::string::npos);
    EXPECT_NE(refusal(refs, "a.bin", 42).find("is 8 bytes, but the model declares 42"), std::string::npos);
    // No refusal ever quotes the bytes or the size of a file outside the folder.
    for (const std::string uri : {"escape.bin", "up/outside.bin", "../outside.bin"}) {
        const std::string e = refusal(refs, uri, 1);
        EXPECT_EQ(e.find("SECRET"), std::string::npos) << e;
        EXPECT_EQ(e.find("12"), std::string::npos) << e;
    }
}

// Issue 22: a link to an existing file outside the folder and a link to a missing file got
// different messages, telling whoever reads stderr which outside paths exist. One message now,
// byte for byte the same but for the reference's own name, whatever lies outside.
TEST(ReferencedFiles, ALinkOutsideAndAMissingFileGetTheSameMessage) {
    test::ScratchDir dir;
    const std::string model = dir / "model";
    std::filesystem::create_directories(model);
    test::write_bytes(dir / "exists.bin", "x");
    std::filesystem::create_directories(dir / "exists-folder");
    const std::vector<std::string> targets = {dir / "exists.bin", dir / "exists-folder", dir / "missing.bin", "/etc/passwd",
                                              "/dev/null", "/no/such/path", "nowhere"};
    std::vector<std::string> names;
    for (std::size_t i = 0; i < targets.size(); ++i) {
        names.push_back(std::string(1, 'l').append(std::to_string(i)));
        symlink(targets[i].c_str(), (model + "/" + names.back()).c_str());
    }
    const ReferencedFiles refs(&glance::posix_file_system(), model, "m.gltf");
    // The message with the reference's own name taken out.
    const auto words = [&](const std::string& name) {
        std::string e = refusal(refs, name);
        const std::string quoted = "'" + name + "'";
        const std::size_t at = e.find(quoted);
        if (at != std::string::npos) e.erase(at, quoted.size());
        return e;
    };
    const std::string first = words("l0");
    EXPECT_NE(first.find("not found in the model's folder"), std::string::npos) << first;
    for (std::size_t i = 0; i < targets.size(); ++i) EXPECT_EQ(words(names[i]), first) << targets[i];
    EXPECT_EQ(words("l9"), first); // no such entry at all: the same words
}

// Issue 22: a 300-character mtllib name was reported as "missing"; no file can have such a name.
TEST(ReferencedFiles, ANameLongerThanAFileSystemAllowsIsSaidSo) {
    test::ScratchDir dir;
    const ReferencedFiles refs(&glance::posix_file_system(), dir.path.string(), "m.obj");
    const std::string e = refusal(refs, std::string(300, 'a') + ".mtl");
    EXPECT_NE(e.find("longer than 255 bytes"), std::string::npos) << e;
    EXPECT_LT(e.size(), 400u) << e; // the name is cut in the message
    EXPECT_NE(refusal(refs, "sub/" + std::string(256, 'b')).find("longer than 255 bytes"), std::string::npos);
    EXPECT_NE(refusal(refs, std::string(255, 'c')).find("not found"), std::string::npos); // 255 is a valid name
}

// Every file the policy read is in its log, shared by its copies (with_referrer), so that an
// output can be checked against them (Scene::files).
TEST(ReferencedFiles, TheFilesReadAreLogged) {
    test::ScratchDir dir;
    test::write_bytes(dir / "a.bin", "1");
    test::write_bytes(dir / "b.bin", "2");
    const ReferencedFiles refs(&glance::posix_file_system(), dir.path.string(), "m.gltf");
    const ReferencedFiles other = refs.with_referrer("m.mtl");
    (void)refs.read("a.bin", std::nullopt, "buffer 0");
    (void)other.read("b.bin", std::nullopt, "texture");
    (void)refusal(refs, "missing.bin");
    ASSERT_EQ(refs.files_read().size(), 2u);
    EXPECT_EQ(refs.files_read()[0], std::filesystem::canonical(dir / "a.bin").string());
    EXPECT_EQ(refs.files_read()[1], std::filesystem::canonical(dir / "b.bin").string());
}

TEST(ReferencedFiles, SizeIsCheckedAgainstTheLimitBeforeReading) {
    test::ScratchDir dir;
    const int fd = ::open((dir / "big.bin").c_str(), O_CREAT | O_WRONLY, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(ftruncate(fd, off_t(5) << 30), 0); // 5 GiB, sparse: reading it would take a minute
    close(fd);
    const ReferencedFiles refs(&glance::posix_file_system(), dir.path.string(), "m.gltf");
    EXPECT_NE(refusal(refs, "big.bin", 42).find("but the model declares 42"), std::string::npos);
    EXPECT_NE(refusal(refs, "big.bin").find("more than the input limit"), std::string::npos);
}

TEST(ReferencedFiles, WithoutAFileSystemNothingIsOpened) {
    const ReferencedFiles refs(nullptr, "/", "m.gltf");
    EXPECT_NE(refusal(refs, "etc/passwd").find("may only embed its data"), std::string::npos);
}

TEST(ReadUserFile, RegularFilesFifosAndStandardInputAreRead) {
    alarm(60); // a hang fails in a minute
    test::ScratchDir dir;
    test::write_bytes(dir / "a.txt", "hello");
    const auto a = glance::read_user_file(dir / "a.txt");
    EXPECT_EQ(std::string(a.begin(), a.end()), "hello");
    // A FIFO the user named is read to its end.
    ASSERT_EQ(mkfifo((dir / "p").c_str(), 0600), 0);
    const pid_t child = fork();
    if (child == 0) {
        const int w = ::open((dir / "p").c_str(), O_WRONLY);
        const ssize_t n = ::write(w, "piped", 5);
        _exit(n == 5 ? 0 : 1);
    }
    const auto p = glance::read_user_file(dir / "p");
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_EQ(std::string(p.begin(), p.end()), "piped");
    alarm(0);
}

// The race CI once lost (a hang): the writer opens while the FIFO has a reader, writes and is gone
// before glance looks. Its bytes wait in the FIFO with no writer left; they must be read, not
// waited past. Here a second reader holds the FIFO so the writer can finish first, every time.
TEST(ReadUserFile, AFifoWhoseWriterHasAlreadyGoneIsReadNotWaitedOn) {
    alarm(60); // a regression hangs: let it fail in a minute rather than at ctest's timeout
    test::ScratchDir dir;
    ASSERT_EQ(mkfifo((dir / "p").c_str(), 0600), 0);
    const int keeper = ::open((dir / "p").c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(keeper, 0);
    const int w = ::open((dir / "p").c_str(), O_WRONLY | O_NONBLOCK);
    ASSERT_GE(w, 0);
    ASSERT_EQ(::write(w, "early", 5), 5);
    close(w);
    const auto p = glance::read_user_file(dir / "p");
    close(keeper);
    alarm(0);
    EXPECT_EQ(std::string(p.begin(), p.end()), "early");
}

TEST(ReadUserFile, FoldersDevicesAndOversizeFilesAreRefusedBeforeReading) {
    test::ScratchDir dir;
    EXPECT_NE(test::error_of([&] { glance::read_user_file(dir.path.string()); }).find("is a directory, not a file"),
              std::string::npos);
    EXPECT_NE(test::error_of([] { glance::read_user_file("/dev/zero"); }).find("/dev/zero: is a character device"),
              std::string::npos);
    EXPECT_NE(test::error_of([&] { glance::read_user_file(dir / "none"); }).find("cannot open"), std::string::npos);
    test::write_bytes(dir / "ten", "0123456789");
    EXPECT_NE(test::error_of([&] { glance::read_user_file(dir / "ten", {9}); }).find("more than the input limit"),
              std::string::npos);
    EXPECT_EQ(glance::read_user_file(dir / "ten", {10}).size(), 10u);
}

TEST(Checked, ArithmeticNeverWraps) {
    using namespace glance::checked;
    constexpr std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
    EXPECT_EQ(add(1, 2), 3u);
    EXPECT_FALSE(add(max, 1));
    EXPECT_FALSE(mul(std::uint64_t(1) << 32, std::uint64_t(1) << 32));
    EXPECT_EQ(span_end(10, 0, 4, 4), 10u);
    EXPECT_EQ(span_end(10, 3, 12, 4), 10u + 24u + 4u);
    // The glTF case of the review: an offset near 2^64 must not wrap past the check.
    EXPECT_FALSE(span_fits(max - 7, 1, 12, 12, 100));
    EXPECT_FALSE(span_fits(0, max, 12, 12, max));
    EXPECT_TRUE(span_fits(0, 3, 12, 12, 36));
    EXPECT_FALSE(span_fits(0, 3, 12, 12, 35));
    EXPECT_EQ(whole(42.0), 42u);
    EXPECT_FALSE(whole(-1.0));
    EXPECT_FALSE(whole(1e300));
    EXPECT_FALSE(whole(0.5));
    EXPECT_FALSE(whole(std::numeric_limits<double>::quiet_NaN()));
    // Against 128-bit arithmetic on random operands.
    std::mt19937_64 rng(7);
    for (int i = 0; i < 100000; ++i) {
        const std::uint64_t o = rng() >> (rng() % 64), c = rng() >> (rng() % 64), s = rng() >> (rng() % 64), e = rng() % 64;
        const u128 exact = c == 0 ? u128(o) : u128(o) + u128(c - 1) * s + e;
        const auto got = span_end(o, c, s, e);
        if (exact > max) EXPECT_FALSE(got);
        else {
            ASSERT_TRUE(got);
            EXPECT_EQ(*got, std::uint64_t(exact));
        }
    }
}

TEST(Printable, TerminalControlsAreMadeVisible) {
    using glance::printable;
    EXPECT_EQ(printable("plain name.obj"), "plain name.obj");
    EXPECT_EQ(printable("caf\xc3\xa9 \xe2\x98\x80"), "caf\xc3\xa9 \xe2\x98\x80"); // UTF-8 text stays
    EXPECT_EQ(printable("a\x1b]0;title\x07z"), "a\\e]0;title\\x07z");
    EXPECT_EQ(printable("line\nbreak\r\t"), "line\\nbreak\\r\\t");
    EXPECT_EQ(printable("\x7f"), "\\x7f");
    EXPECT_EQ(printable("\xc2\x9b" "2J"), "\\u{009b}2J");            // C1 CSI in UTF-8
    EXPECT_EQ(printable("x\xe2\x80\xaey"), "x\\u{202e}y");            // right-to-left override
    EXPECT_EQ(printable("\xff\xfe"), "\\xff\\xfe");                   // not UTF-8
    EXPECT_EQ(printable("\xe0\x80\x80"), "\\xe0\\x80\\x80");          // overlong
    EXPECT_EQ(printable("back\\slash"), "back\\slash");
    const std::string nasty = "a\x1b[2J\n\xff\xc2\x9b";
    EXPECT_EQ(printable(printable(nasty)), printable(nasty)); // idempotent
    // Nothing below 0x20 or at 0x7f survives, whatever the input.
    std::mt19937 rng(3);
    for (int i = 0; i < 2000; ++i) {
        std::string s(std::size_t(rng() % 40), '\0');
        for (char& c : s) c = char(rng());
        for (const char c : printable(s)) EXPECT_TRUE(static_cast<unsigned char>(c) >= 0x20 && c != 0x7f);
    }
}

TEST(PrintableCli, FileNamesWithEscapesNeverReachTheTerminalRaw) {
    test::ScratchDir dir;
    const std::string evil = "evil\x1b]0;pwned\x07\n.hdr";
    const test::RunResult r = test::run_glance("info '" + dir / evil + "'");
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\\e]0;pwned\\x07\\n.hdr"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err; // one line
}

TEST(ReadUserFileCli, AModelOrMapThatIsADeviceIsRefusedAtOnce) {
    // The review's /dev/zero as a model read until memory ran out.
    test::ScratchDir dir;
    symlink("/dev/zero", (dir / "zero.obj").c_str());
    symlink("/dev/zero", (dir / "zero.hdr").c_str());
    for (const std::string args : {"info zero.obj", "render zero.obj -o out.png -q", "render sphere --env zero.hdr -o out.png -q"}) {
        const test::RunResult r = test::run_glance(args, dir.path.string());
        EXPECT_EQ(r.status, 1) << args;
        EXPECT_NE(r.err.find("is a character device, not a file"), std::string::npos) << args << ": " << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
}

TEST(ReadUserFileCli, AFourGigabyteSparseModelIsRefusedFromItsSize) {
    // The review's 4 GiB sparse OBJ was parsed for 171 s; now its size is checked before reading.
    test::ScratchDir dir;
    {
        std::ofstream touch(dir / "big.obj");
    }
    std::filesystem::resize_file(dir / "big.obj", std::uintmax_t(4) << 30);
    const auto t0 = std::chrono::steady_clock::now();
    const test::RunResult r = test::run_glance("info big.obj", dir.path.string());
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("big.obj: is 4294967296 bytes, more than the input limit of 1024 MiB"), std::string::npos) << r.err;
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(20));
}

TEST(ReadUserFileCli, TheInputLimitIsAnOption) {
    test::ScratchDir dir;
    test::write_bytes(dir / "m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n" + std::string(3 << 20, '#'));
    const test::RunResult r = test::run_glance("render m.obj --size 8x8 -q -o out.png --max-file-mib 2", dir.path.string());
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("m.obj: is 3145760 bytes, more than the input limit of 2 MiB"), std::string::npos) << r.err;
    EXPECT_EQ(test::run_glance("render m.obj --size 8x8 -q -o out.png --max-file-mib 4", dir.path.string()).status, 0);
    EXPECT_EQ(test::run_glance("render m.obj --max-file-mib 0", dir.path.string()).status, 1);
}

TEST(PrintableCli, InfoJsonOfAnEvilFileNameIsValidJsonAndHarmless) {
    test::ScratchDir dir;
    const std::string evil = "e\x1b[31m\xc2\x9b\xff.obj";
    test::write_bytes(dir / evil, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const test::RunResult r = test::run_glance("info --json '" + dir / evil + "'");
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char c : r.out) EXPECT_TRUE(static_cast<unsigned char>(c) >= 0x20 || c == '\n') << int(c);
    const nlohmann::json j = nlohmann::json::parse(r.out); // throws, failing the test, if not JSON
    EXPECT_NE(j["file"].get<std::string>().find("\\e[31m\\u{009b}\\xff.obj"), std::string::npos) << j["file"];
}
