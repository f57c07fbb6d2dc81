// SHA-256 against the FIPS 180-4 / NIST example vectors, incremental updates at every split, and
// the system's sha256sum on a file the test writes (an independent implementation).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/core/random.hpp"
#include "crowdwalk/eval/sha256.hpp"

namespace crowdwalk::eval {
namespace {

TEST(Sha256, NistVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqrlmnopqrs"
                       "mnopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, IncrementalUpdatesEqualOneShot) {
  // Lengths around the 55/56/64-byte padding boundaries, split at every position.
  for (const std::size_t length : {0u, 1u, 55u, 56u, 57u, 63u, 64u, 65u, 119u, 120u, 128u, 200u}) {
    std::string message(length, '\0');
    for (std::size_t i = 0; i < length; ++i) message[i] = static_cast<char>((i * 37 + 11) & 0xff);
    const std::string expected = sha256_hex(message);
    for (std::size_t split = 0; split <= length; ++split) {
      Sha256 h;
      h.update(std::string_view(message).substr(0, split));
      h.update(std::string_view(message).substr(split));
      ASSERT_EQ(h.hex_digest(), expected) << "length " << length << " split " << split;
    }
  }
}

TEST(Sha256, DigestTwiceIsAnError) {
  Sha256 h;
  h.update("x");
  (void)h.digest();
  EXPECT_THROW((void)h.digest(), std::logic_error);
  EXPECT_THROW(h.update("y"), std::logic_error);
}

TEST(Sha256, FileMatchesTheSystemSha256sum) {
  const auto path = std::filesystem::path(CROWDWALK_BINARY_DIR) / "test_eval_sha256.bin";
  std::string data(300000, '\0');
  Random random(7);
  for (auto& c : data) c = static_cast<char>(random.next_u64() & 0xff);
  std::ofstream(path, std::ios::binary) << data;
  FILE* pipe = ::popen(("sha256sum '" + path.string() + "' 2>/dev/null").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  char buffer[128] = {};
  const std::size_t k = std::fread(buffer, 1, 64, pipe);
  ::pclose(pipe);
  if (k != 64) GTEST_SKIP() << "sha256sum is not available";
  EXPECT_EQ(sha256_file_hex(path), std::string(buffer, 64));
  EXPECT_EQ(sha256_hex(data), std::string(buffer, 64));
  std::filesystem::remove(path);
  EXPECT_THROW((void)sha256_file_hex(path), InvalidInput);
}

}  // namespace
}  // namespace crowdwalk::eval
