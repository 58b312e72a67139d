#pragma once
// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, xorout 0; check("123456789") =
// 0x29B1): the per-line checksum of docs/dump-format.md section 2.
#include <cstdint>
#include <string_view>

namespace bbx::parse {

inline constexpr std::uint16_t crc16_init = 0xFFFF;

/// Continue a CRC over `bytes` (streaming: feed chunks in order, starting from crc16_init).
[[nodiscard]] std::uint16_t crc16_update(std::uint16_t crc, std::string_view bytes) noexcept;

/// CRC of one payload.
[[nodiscard]] inline std::uint16_t crc16(std::string_view bytes) noexcept {
  return crc16_update(crc16_init, bytes);
}

}  // namespace bbx::parse
