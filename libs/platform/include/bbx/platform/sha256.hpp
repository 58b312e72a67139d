#pragma once
// SHA-256 of input bytes (OpenSSL libcrypto EVP), lower-case hex: the provenance hash written into
// every output file.
#include <memory>
#include <string>
#include <string_view>

namespace bbx::platform {

/// SHA-256 over bytes given in pieces; the digest equals sha256_hex of their concatenation.
/// Every member throws std::runtime_error if libcrypto fails (it does not on valid input).
class Sha256 {
 public:
  Sha256();
  Sha256(Sha256&&) noexcept;
  Sha256& operator=(Sha256&&) noexcept;
  ~Sha256();

  void update(std::string_view bytes);
  /// The digest of every byte given so far; the object is then spent (update/hex_digest throw).
  [[nodiscard]] std::string hex_digest();

 private:
  struct Context;
  std::unique_ptr<Context> ctx_;
};

[[nodiscard]] std::string sha256_hex(std::string_view bytes);

}  // namespace bbx::platform
