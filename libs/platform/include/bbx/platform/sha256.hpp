#pragma once
// SHA-256 of input bytes (OpenSSL libcrypto EVP), lower-case hex: the provenance hash written into
// every output file.
#include <string>
#include <string_view>

namespace bbx::platform {

/// Throws std::runtime_error if libcrypto fails (it does not on valid input).
[[nodiscard]] std::string sha256_hex(std::string_view bytes);

}  // namespace bbx::platform
