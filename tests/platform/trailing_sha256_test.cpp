// TrailingSha256 (worker and plain forms) and Sha256 in pieces give the FIPS 180-2 digests and
// sha256_hex's, whatever the piece sizes, across a settle() and a buffer that moves after it.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include <bbx/platform/sha256.hpp>
#include <bbx/platform/trailing_sha256.hpp>

namespace bbx::platform {
namespace {

TEST(Sha256, InPiecesEqualsWhole) {
  Sha256 sha;
  const std::string a(1000000, 'a');
  for (std::size_t at = 0; at < a.size();) {
    const std::size_t n = std::min<std::size_t>(a.size() - at, 1 + (at * 7919) % 70001);
    sha.update(std::string_view(a).substr(at, n));
    at += n;
  }
  EXPECT_EQ(sha.hex_digest(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  EXPECT_THROW((void)sha.hex_digest(), std::runtime_error);
  EXPECT_THROW(sha.update("x"), std::runtime_error);
}

// Deterministic bytes, published in uneven pieces like a file read; `settle_at` (if below the
// size) settles there and copies the buffer elsewhere, as a regrowth would.
std::string trail(bool worker, const std::string& text, std::size_t settle_at) {
  std::vector<char> buffer(text.begin(), text.end());
  TrailingSha256 hash(worker);
  std::size_t published = 0;
  bool moved = false;
  while (published < text.size()) {
    published = std::min(text.size(), published + 1 + (published * 131) % 65537);
    if (!moved && published >= settle_at) {
      hash.publish(buffer.data(), published);
      hash.settle();
      buffer = std::vector<char>(text.begin(), text.end());  // new storage
      moved = true;
      continue;
    }
    hash.publish(buffer.data(), published);
  }
  return hash.hex_digest();
}

TEST(TrailingSha256, WorkerAndPlainFormsGiveTheWholeDigest) {
  std::string text;
  for (std::size_t i = 0; text.size() < 3000000; ++i) text += std::to_string(i * 2654435761u) + ",";
  const std::string whole = sha256_hex(text);
  for (const bool worker : {false, true}) {
    EXPECT_EQ(trail(worker, text, text.size() + 1), whole) << "worker " << worker;
    EXPECT_EQ(trail(worker, text, text.size() / 3), whole) << "worker " << worker << ", settled";
  }
  TrailingSha256 empty(true);
  EXPECT_EQ(empty.hex_digest(), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(TrailingSha256, AMovedBufferWithoutSettleIsRefused) {
  const std::string a = "abc", b = "abcd";
  TrailingSha256 hash(true);
  hash.publish(a.data(), 3);
  EXPECT_THROW(hash.publish(b.data(), 4), std::logic_error);
  EXPECT_THROW(hash.publish(a.data(), 2), std::logic_error);
  EXPECT_EQ(hash.hex_digest(), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(TrailingSha256, DestroyedUnfinishedDoesNotHang) {
  const std::string text(1 << 20, 'x');
  TrailingSha256 hash(true);
  hash.publish(text.data(), text.size() / 2);
}

}  // namespace
}  // namespace bbx::platform
