// glance/io/file_access.h — the one policy that decides which files glance may read.
//
// Every file is untrusted, and so is every file a file names. Two kinds of file are read:
//
// * A file the user named (the model or the map on the command line): a regular file, whose
//   size is known from fstat before a byte is read and checked against ReadLimits; or, because
//   the user chose it, a FIFO or "-" (standard input), read until the limit and refused past it.
//   Folders, devices and sockets are refused.
// * A file that a file names (a glTF buffer or image, an OBJ's mtllib and its textures):
//   the reference must be a relative path (no absolute path, no "..", no scheme such as file:,
//   no NUL or backslash); it is opened beneath the referring file's folder and must, after
//   every symbolic link is resolved, still lie inside that folder; it must be a regular file;
//   its size comes from fstat and is checked against the size the format declares and against
//   the limits before it is read. A refusal names the reference and the rule, never a byte of
//   the file or its size when it lies outside the folder.
//
// The file system is reached through the FileSystem interface so that the policy can be
// fuzzed over a simulated folder (fuzz/fuzz_gltf.cpp) with symlinks, FIFOs and devices.
#pragma once

#include "glance/core/export.h"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace glance {

/// How many bytes one input file may have (1 GiB by default; the CLI's --max-file-mib).
struct ReadLimits {
    std::uint64_t max_file_bytes = std::uint64_t(1) << 30;
};

/// Reads a file the user named: a regular file (size from fstat, checked before reading), a
/// FIFO, or "-" for standard input (both read up to the limit). Throws glance::Error naming the
/// path and the problem ("cannot open", "is a directory", "is a character device", "is N bytes,
/// more than the limit of M").
GLANCE_API std::vector<unsigned char> read_user_file(const std::string& path, const ReadLimits& limits = {});

/// What a path is, as lstat/fstat says.
enum class FileKind { Missing, Regular, Directory, Symlink, Fifo, CharDevice, BlockDevice, Socket, Other };
GLANCE_API std::string_view describe(FileKind kind); ///< "a regular file", "a FIFO", ...

/// The extension of a path's last component, lower-cased, with its dot (".exr"), or empty: how
/// glance picks a reader or writer by name.
GLANCE_API std::string lower_extension(std::string_view path);

/// The few file-system calls the policy makes. PosixFileSystem is the real one; the fuzzer
/// simulates one.
class GLANCE_API FileSystem {
  public:
    virtual ~FileSystem() = default;
    /// The canonical path (every symlink resolved, like realpath(3)), or nullopt if it does not
    /// resolve (missing, a loop, or a dangling link).
    virtual std::optional<std::string> real_path(const std::string& path) const = 0;
    /// stat(2) of the canonical path: what it is and its size.
    virtual FileKind kind(const std::string& real) const = 0;
    virtual std::uint64_t size(const std::string& real) const = 0;
    /// Reads exactly `bytes` bytes from the start of the regular file at `real`, checking that
    /// the file opened is still that regular file of that size (no swap between check and use);
    /// throws glance::Error(message_prefix + ...) otherwise.
    virtual std::vector<unsigned char> read_exactly(const std::string& real, std::uint64_t bytes,
                                                    const std::string& message_prefix) const = 0;
};

/// The real file system (POSIX: realpath, stat, open with O_NOFOLLOW|O_NONBLOCK, fstat).
GLANCE_API const FileSystem& posix_file_system();

/// A file system in memory: absolute paths to regular files (bytes), folders, symbolic links
/// (resolved as the kernel does, 40 links at most) and special files (a FIFO, a device) that
/// have a kind but no bytes. For programs that hold a model and its buffers in memory, and for
/// the fuzzer and tests of the policy.
class GLANCE_API MemoryFileSystem final : public FileSystem {
  public:
    void add_file(const std::string& path, std::vector<unsigned char> bytes);
    void add_folder(const std::string& path);
    void add_link(const std::string& path, std::string target);
    void add_special(const std::string& path, FileKind kind);
    /// How many times read_exactly was called for each canonical path.
    std::size_t reads(const std::string& real) const;

    std::optional<std::string> real_path(const std::string& path) const override;
    FileKind kind(const std::string& real) const override;
    std::uint64_t size(const std::string& real) const override;
    std::vector<unsigned char> read_exactly(const std::string& real, std::uint64_t bytes,
                                            const std::string& message_prefix) const override;

  private:
    struct Entry {
        FileKind kind = FileKind::Regular;
        std::vector<unsigned char> bytes;
        std::string target; ///< for a link
    };
    std::map<std::string, Entry> entries_;
    mutable std::map<std::string, std::size_t> reads_;
};

/// The references made by one file, resolved under its folder by the policy above.
class GLANCE_API ReferencedFiles {
  public:
    /// folder: the referring file's folder; referrer: its name for messages. A null fs means
    /// that no file may be referenced at all (data embedded in the file only).
    ReferencedFiles(const FileSystem* fs, std::string folder, std::string referrer, ReadLimits limits = {});

    /// Checks the reference by the rule above and reads it. expected_size: the size the format
    /// declares (a glTF buffer's byteLength), or nullopt when it declares none. what: "buffer 0",
    /// "image 2", for messages.
    std::vector<unsigned char> read(std::string_view uri, std::optional<std::uint64_t> expected_size,
                                    std::string_view what) const;

    /// The same checks without reading: the canonical path, or throws.
    std::string resolve(std::string_view uri, std::string_view what) const;

    const std::string& referrer() const { return referrer_; }
    /// The canonical path of every file read so far by this policy or a copy of it
    /// (with_referrer), in the order read: the files a model named, which its outputs must not
    /// replace (check_not_an_input).
    const std::vector<std::string>& files_read() const { return *read_; }
    /// The same policy (file system, folder, limits) with messages naming another referrer: for
    /// a file this one names whose own references resolve against the same folder (an OBJ's
    /// .mtl and its textures), or for a line ("m.obj:12").
    ReferencedFiles with_referrer(std::string referrer) const {
        ReferencedFiles r = *this;
        r.referrer_ = std::move(referrer);
        return r;
    }

  private:
    const FileSystem* fs_;
    std::string folder_, referrer_;
    ReadLimits limits_;
    std::shared_ptr<std::vector<std::string>> read_; ///< shared by the copies: one model's log
};

/// The refusal of a reference that does not resolve to a file inside the model's folder: the
/// same words for a missing file and for a link that leads outside.
inline constexpr std::string_view kNotInFolder =
    "not found in the model's folder (missing, or a link that leads nowhere or outside the folder)";

/// The syntactic half of the rule: a relative path of plain components (no "", ".." or
/// absolute start, no scheme, no NUL, backslash or control characters). Returns the path with
/// "." components dropped, or throws glance::Error naming the referrer, what and the reference.
GLANCE_API std::string check_relative_reference(std::string_view uri, std::string_view referrer, std::string_view what);

} // namespace glance
