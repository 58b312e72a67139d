#pragma once
// Internal: the dump resampled onto one uniform grid in the vehicle frame, plus the helpers the
// per-event steps share (gravity reference, attitude integration, GPS speed).
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <bbx/event/analysis.hpp>

namespace bbx::event::detail {

struct BodySeries {
  double t0_s = 0.0;
  double dt_s = 0.01;
  std::vector<Eigen::Vector3d> f_body;   ///< specific force (m/s^2)
  std::vector<Eigen::Vector3d> w_body;   ///< angular rate (rad/s)
  std::vector<Eigen::Vector3d> f_mpu;    ///< specific force in the MPU frame (for clipping)
  std::vector<std::array<bool, 3>> near_fs;  ///< per MPU axis at or near full scale
  double accel_delay_s = 0.0;           ///< accelerometer DLPF delay of the capture
  std::size_t filled = 0;                ///< grid slots without a sample (interpolated)
  Eigen::Matrix3d body_from_mpu = Eigen::Matrix3d::Identity();

  [[nodiscard]] std::size_t size() const { return f_body.size(); }
  [[nodiscard]] double t(std::size_t k) const { return t0_s + dt_s * static_cast<double>(k); }
  /// Nearest grid index of t_s (clamped).
  [[nodiscard]] std::size_t index(double t_s) const;
};

[[nodiscard]] BodySeries make_series(std::span<const imu::ImuSample> s, const CaptureInfo& info,
                                     const Eigen::Matrix3d& body_from_mpu, double clip_fraction);

/// GPS speed (m/s) and course at the fix time, stamp delay removed; linear interpolation.
class GpsTrack {
 public:
  /// Valid fixes with speed, at their fix times (parse: fix_t_s).
  explicit GpsTrack(std::span<const parse::GpsRecord> gps);
  struct Fix {
    double t_s;
    double t_sigma_s;  ///< 1-sigma error of t_s
    double speed_mps;
    std::optional<double> course_deg;
  };
  [[nodiscard]] std::optional<double> speed_at(double t_s, double max_gap_s = 1.5) const;
  [[nodiscard]] std::optional<double> course_at(double t_s, double max_gap_s = 1.5) const;
  /// Last fix at or before t_s / first at or after t_s.
  [[nodiscard]] const Fix* before(double t_s) const;
  [[nodiscard]] const Fix* after(double t_s) const;
  [[nodiscard]] const std::vector<Fix>& fixes() const { return fixes_; }

 private:
  std::vector<Fix> fixes_;
};

/// Gravity in the body frame (m/s^2) at time_zero + window, from the mean specific force over the
/// window minus the kinematic acceleration the GPS and gyro give (dv/dt along x, v r along y).
[[nodiscard]] Eigen::Vector3d gravity_reference(const BodySeries& s, const GpsTrack& gps,
                                                double from_s, double to_s, double g_mps2);

/// Attitude change from the gyro: q(k1) relative to q(k0), body rates integrated (midpoint).
[[nodiscard]] Eigen::Quaterniond integrate_rotation(const BodySeries& s, std::size_t k0, std::size_t k1);

/// Yaw, pitch, roll (ZYX, deg) of a rotation matrix.
[[nodiscard]] Eigen::Vector3d euler_zyx_deg(const Eigen::Matrix3d& r);

}  // namespace bbx::event::detail
