// glance/io/sha256.h — SHA-256 (FIPS 180-4), for the batch manifest's checksums of its outputs.
//
// glance links no cryptography library (OpenSSL, nettle); a checksum of files glance itself
// wrote needs no more than this (src/io/sha256.cpp, tested against FIPS 180-4's vectors).
#pragma once

#include "glance/core/export.h"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace glance {

/// Incremental SHA-256: update() any number of times, then digest() once.
class GLANCE_API Sha256 {
  public:
    Sha256();
    void update(std::span<const unsigned char> bytes);
    void update(std::string_view text) { update({reinterpret_cast<const unsigned char*>(text.data()), text.size()}); }
    /// The 32-byte digest; the object is spent afterwards.
    std::array<unsigned char, 32> digest();

  private:
    void block(const unsigned char* p);
    std::array<std::uint32_t, 8> h_;
    std::array<unsigned char, 64> buffer_{};
    std::size_t buffered_ = 0;
    std::uint64_t length_ = 0; ///< bytes so far
};

/// The digest of bytes as 64 lower-case hex digits.
GLANCE_API std::string sha256_hex(std::span<const unsigned char> bytes);
/// The digest of a file's contents as 64 hex digits; throws glance::Error naming the file.
GLANCE_API std::string sha256_file(const std::string& path);

} // namespace glance
