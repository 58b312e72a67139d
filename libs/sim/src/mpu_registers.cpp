#include <bbx/sim/mpu_registers.hpp>

#include <cmath>

namespace bbx::sim {

MpuConfig MpuConfig::from_codes(int accel_fs_code, int gyro_fs_code, int dlpf_code,
                                int accel_dlpf_code, int smplrt_div) {
  MpuConfig c;
  c.smplrt_div = static_cast<std::uint8_t>(smplrt_div & 0xFF);
  c.config = static_cast<std::uint8_t>(dlpf_code & 0x07);
  c.gyro_config = static_cast<std::uint8_t>((gyro_fs_code & 0x03) << 3);
  c.accel_config = static_cast<std::uint8_t>((accel_fs_code & 0x03) << 3);
  c.accel_config2 = static_cast<std::uint8_t>(accel_dlpf_code & 0x07);
  return c;
}

std::array<std::uint8_t, 14> MpuOutput::registers() const {
  std::array<std::uint8_t, 14> r{};
  auto put = [&r](std::size_t at, std::int16_t v) {
    const auto u = static_cast<std::uint16_t>(v);
    r[at] = static_cast<std::uint8_t>(u >> 8);
    r[at + 1] = static_cast<std::uint8_t>(u & 0xFF);
  };
  for (std::size_t i = 0; i < 3; ++i) put(2 * i, accel_raw[i]);
  put(6, temp_raw);
  for (std::size_t i = 0; i < 3; ++i) put(8 + 2 * i, gyro_raw[i]);
  return r;
}

double self_test_otp_lsb(std::uint8_t code, int fs_code) {
  // thesis 2.8 / InvenSense self-test application note: code 0 means "no factory value".
  if (code == 0) return 0.0;
  return 2620.0 / static_cast<double>(1 << fs_code) * std::pow(1.01, static_cast<double>(code) - 1.0);
}

}  // namespace bbx::sim
