#include <bbx/nav/imu_delay.hpp>

#include <array>

#include <fmt/format.h>

namespace bbx::nav {
namespace {
// MPU-9250 Register Map rev 1.4, "Delay (ms)" columns of the CONFIG and ACCEL_CONFIG_2 tables.
constexpr std::array<double, 8> gyro_delay_ms{0.97, 2.9, 3.9, 5.9, 9.9, 17.85, 33.48, 0.17};
constexpr std::array<double, 8> accel_delay_ms{1.88, 1.88, 2.88, 4.88, 8.87, 16.83, 32.48, 1.38};
}  // namespace

std::optional<double> gyro_dlpf_delay_s(int c) {
  if (c < 0 || c > 7) return std::nullopt;
  return gyro_delay_ms[static_cast<std::size_t>(c)] * 1e-3;
}

std::optional<double> accel_dlpf_delay_s(int c) {
  if (c < 0 || c > 7) return std::nullopt;
  return accel_delay_ms[static_cast<std::size_t>(c)] * 1e-3;
}

std::optional<ImuFilterDelay> imu_filter_delay(int dlpf_cfg, int a_dlpf_cfg) {
  const auto g = gyro_dlpf_delay_s(dlpf_cfg), a = accel_dlpf_delay_s(a_dlpf_cfg);
  if (!g || !a) return std::nullopt;
  return ImuFilterDelay{*g, *a, fmt::format("MPU-9250 register map: DLPF_CFG {}, A_DLPF_CFG {}", dlpf_cfg, a_dlpf_cfg)};
}

std::optional<ImuFilterDelay> imu_filter_delay(const parse::ParseResult& dump) {
  const auto g = dump.imu.header.integer("gyro_dlpf_cfg"), a = dump.imu.header.integer("accel_dlpf_cfg");
  if (!g || !a) return std::nullopt;
  auto d = imu_filter_delay(static_cast<int>(*g), static_cast<int>(*a));
  if (d) d->source = "dump m header: " + d->source;
  return d;
}

}  // namespace bbx::nav
