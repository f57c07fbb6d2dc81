// SHA-256 (FIPS 180-4) of bytes, for the hashes of sweep files, crowd files and runs.csv in a
// sweep's manifest.json and for run ids. Self-contained; checked against the NIST vectors.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace crowdwalk::eval {

/// Incremental SHA-256: update() any number of times, then digest() once.
class Sha256 {
 public:
  Sha256();
  /// Appends bytes to the message.
  void update(std::string_view bytes);
  /// The 32-byte digest of everything appended. Finalizes: no update() afterwards (std::logic_error).
  [[nodiscard]] std::array<std::uint8_t, 32> digest();
  /// digest() as 64 lower-case hexadecimal characters.
  [[nodiscard]] std::string hex_digest();

 private:
  void compress(const std::uint8_t* block);

  std::array<std::uint32_t, 8> state_{};
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;  ///< bytes appended
  bool finished_ = false;
};

/// SHA-256 of `bytes` as 64 lower-case hex characters.
[[nodiscard]] std::string sha256_hex(std::string_view bytes);
/// SHA-256 of a file's bytes. Throws crowdwalk::InvalidInput "<path>: cannot read" when unreadable.
[[nodiscard]] std::string sha256_file_hex(const std::filesystem::path& path);

}  // namespace crowdwalk::eval
