#pragma once
// MPU-9250 digital low-pass filter model (register map RM-MPU-9250A-00 rev 1.4, registers 26
// CONFIG and 29 ACCEL_CONFIG_2; thesis Table 3.2 for code 6).
//
// Model: the chip's response is a first-order low-pass followed by a pure transport delay. This
// reproduces both columns of the register map's tables (-3 dB bandwidth and delay) for codes 1..6
// with about 2 ms of extra delay. The pole is solved numerically for the exact -3 dB point of the
// discrete filter at the 1 kHz internal rate; the remaining delay (integer + linear-interpolated
// fraction) makes the low-frequency group delay equal to the table's delay. Codes whose bandwidth
// is at or above the 1 kHz internal Nyquist (gyro 7 = 3600 Hz, FCHOICE_B != 0) pass the input
// through with the delay only (documented limitation: the chip's 8/32 kHz paths are not modelled).
#include <cstddef>
#include <optional>
#include <vector>

namespace bbx::sim {

/// One row of the register map's DLPF tables.
struct DlpfSpec {
  double bandwidth_hz = 0.0;  ///< -3 dB bandwidth
  double delay_s = 0.0;       ///< delay column of the table
  double rate_hz = 0.0;       ///< the table's internal sample rate (Fs)
};

/// Gyroscope DLPF_CFG 0..7 with FCHOICE_B = 0 (register 26 table). nullopt for codes out of range.
[[nodiscard]] std::optional<DlpfSpec> gyro_dlpf_spec(int dlpf_cfg);
/// Accelerometer A_DLPF_CFG 0..7 with ACCEL_FCHOICE_B = 0 (register 29 table).
[[nodiscard]] std::optional<DlpfSpec> accel_dlpf_spec(int a_dlpf_cfg);
/// Temperature channel (register 26 table, "Temperature Sensor" column), used for TEMP_OUT.
[[nodiscard]] std::optional<DlpfSpec> temp_dlpf_spec(int dlpf_cfg);

/// Internal sample rate of the model (the chip's 1 kHz gyro/accel clock).
inline constexpr double internal_rate_hz = 1000.0;

/// Discrete DLPF at internal_rate_hz: u[n] = (1-mu) x[n-d] + mu x[n-d-1] (delay of d + mu samples,
/// linear-interpolation fractional part), y[n] = a u[n] + (1-a) y[n-1] (first-order low-pass).
class Dlpf {
 public:
  /// Designs the filter for a table row (see the file comment).
  explicit Dlpf(const DlpfSpec& spec);
  /// Pushes one internal sample, returns the filtered output for that instant.
  double step(double x);
  /// Sets the state as if the input had been x forever (no start-up transient).
  void reset(double x);
  [[nodiscard]] double pole_gain() const { return alpha_; }    ///< a
  [[nodiscard]] std::size_t delay_samples() const { return delay_.size() - 2; }  ///< d
  [[nodiscard]] double fractional_delay() const { return mu_; }                  ///< mu
  /// Theoretical -3 dB frequency and DC group delay of the designed discrete filter.
  [[nodiscard]] double design_bandwidth_hz() const;
  [[nodiscard]] double design_delay_s() const;

 private:
  double alpha_ = 1.0;
  double mu_ = 0.0;
  std::vector<double> delay_;  // ring buffer of the last d + 2 inputs
  std::size_t head_ = 0;
  double y_ = 0.0;
};

}  // namespace bbx::sim
