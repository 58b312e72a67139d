#pragma once
// MPU-9250 register map: ACCEL_CONFIG 2 (A_DLPF_CFG, ACCEL_FCHOICE_B = 0) and CONFIG (DLPF_CFG,
// FCHOICE_B = 0): 3 dB bandwidth (Hz) and delay (ms) per code 0..7.
#include <algorithm>
#include <array>
#include <cstddef>

namespace bbx::event::detail {

struct Dlpf {
  double bandwidth_hz;
  double delay_ms;
};

inline constexpr std::array<Dlpf, 8> accel_dlpf_table{{{218.1, 1.88}, {218.1, 1.88}, {99.0, 2.88},
    {44.8, 4.88}, {21.2, 8.87}, {10.2, 16.83}, {5.05, 32.48}, {420.0, 1.38}}};
inline constexpr std::array<Dlpf, 8> gyro_dlpf_table{{{250.0, 0.97}, {184.0, 2.9}, {92.0, 3.9},
    {41.0, 5.9}, {20.0, 9.9}, {10.0, 17.85}, {5.0, 33.48}, {3600.0, 0.17}}};

[[nodiscard]] inline Dlpf accel_dlpf(int code) {
  return accel_dlpf_table[static_cast<std::size_t>(std::clamp(code, 0, 7))];
}
[[nodiscard]] inline Dlpf gyro_dlpf(int code) {
  return gyro_dlpf_table[static_cast<std::size_t>(std::clamp(code, 0, 7))];
}

}  // namespace bbx::event::detail
