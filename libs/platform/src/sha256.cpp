#include <bbx/platform/sha256.hpp>

#include <array>
#include <stdexcept>

#include <openssl/evp.h>

namespace bbx::platform {

struct Sha256::Context {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> evp{EVP_MD_CTX_new(), &EVP_MD_CTX_free};
  bool spent = false;
};

namespace {
[[noreturn]] void fail(const char* what) { throw std::runtime_error(std::string("SHA-256: ") + what); }
}  // namespace

Sha256::Sha256() : ctx_(std::make_unique<Context>()) {
  if (!ctx_->evp || EVP_DigestInit_ex(ctx_->evp.get(), EVP_sha256(), nullptr) != 1)
    fail("OpenSSL EVP digest init failed");
}
Sha256::Sha256(Sha256&&) noexcept = default;
Sha256& Sha256::operator=(Sha256&&) noexcept = default;
Sha256::~Sha256() = default;

void Sha256::update(std::string_view bytes) {
  if (!ctx_ || ctx_->spent) fail("update after the digest was taken");
  if (EVP_DigestUpdate(ctx_->evp.get(), bytes.data(), bytes.size()) != 1) fail("OpenSSL EVP digest update failed");
}

std::string Sha256::hex_digest() {
  if (!ctx_ || ctx_->spent) fail("the digest was already taken");
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int len = 0;
  if (EVP_DigestFinal_ex(ctx_->evp.get(), digest.data(), &len) != 1) fail("OpenSSL EVP digest final failed");
  ctx_->spent = true;
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * len);
  for (unsigned int i = 0; i < len; ++i) {
    out.push_back(hex[digest[i] >> 4]);
    out.push_back(hex[digest[i] & 0x0F]);
  }
  return out;
}

std::string sha256_hex(std::string_view bytes) {
  Sha256 sha;
  sha.update(bytes);
  return sha.hex_digest();
}

}  // namespace bbx::platform
