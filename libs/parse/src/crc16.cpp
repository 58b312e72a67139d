// CRC-16/CCITT-FALSE, slicing-by-8: table[k][b] is the CRC register contribution of byte b followed
// by k zero bytes, so eight bytes are folded per step (same result as the bitwise definition,
// checked in tests/parse/crc16_test.cpp against the standard check value and a bitwise reference).
#include <bbx/parse/crc16.hpp>

#include <array>
#include <cstddef>

namespace bbx::parse {
namespace {

using Tables = std::array<std::array<std::uint16_t, 256>, 8>;

constexpr Tables make_tables() {
  Tables t{};
  for (unsigned b = 0; b < 256; ++b) {
    auto crc = static_cast<std::uint16_t>(b << 8);
    for (int i = 0; i < 8; ++i) {
      const unsigned c = crc;
      crc = static_cast<std::uint16_t>((c & 0x8000u) != 0 ? (c << 1u) ^ 0x1021u : c << 1u);
    }
    t[0][b] = crc;
  }
  for (std::size_t k = 1; k < 8; ++k) {
    for (unsigned b = 0; b < 256; ++b) {
      const std::uint16_t prev = t[k - 1][b];
      t[k][b] = static_cast<std::uint16_t>((static_cast<unsigned>(prev) << 8u) ^ t[0][prev >> 8u]);
    }
  }
  return t;
}

constexpr Tables tables = make_tables();

}  // namespace

std::uint16_t crc16_update(std::uint16_t crc, std::string_view bytes) noexcept {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t n = bytes.size();
  while (n >= 8) {
    // The 16-bit register overlaps the first two bytes of the block.
    const unsigned b0 = static_cast<unsigned>(p[0] ^ (crc >> 8));
    const unsigned b1 = static_cast<unsigned>(p[1] ^ (crc & 0xFFu));
    crc = static_cast<std::uint16_t>(tables[7][b0] ^ tables[6][b1] ^ tables[5][p[2]] ^
                                     tables[4][p[3]] ^ tables[3][p[4]] ^ tables[2][p[5]] ^
                                     tables[1][p[6]] ^ tables[0][p[7]]);
    p += 8;
    n -= 8;
  }
  while (n-- > 0) {
    crc = static_cast<std::uint16_t>((crc << 8) ^ tables[0][((crc >> 8) ^ *p++) & 0xFFu]);
  }
  return crc;
}

}  // namespace bbx::parse
