#include <bbx/sim/ak8963_registers.hpp>

namespace bbx::sim {

std::uint8_t MagOutput::st1() const {
  return static_cast<std::uint8_t>((drdy ? 0x01 : 0x00) | (dor ? 0x02 : 0x00));
}

std::uint8_t MagOutput::st2() const {
  return static_cast<std::uint8_t>((hofl ? 0x08 : 0x00) | (bitm ? 0x10 : 0x00));
}

std::array<std::uint8_t, 8> MagOutput::registers() const {
  std::array<std::uint8_t, 8> r{};
  r[0] = st1();
  for (std::size_t i = 0; i < 3; ++i) {
    const auto u = static_cast<std::uint16_t>(h_raw[i]);
    r[1 + 2 * i] = static_cast<std::uint8_t>(u & 0xFF);  // little-endian (datasheet 8.3.4)
    r[2 + 2 * i] = static_cast<std::uint8_t>(u >> 8);
  }
  r[7] = st2();
  return r;
}

}  // namespace bbx::sim
