#pragma once
// The navigator's input after setup (navigate.cpp): body-frame samples with their clip/pulse
// marks, GPS epochs in the local frame, the Earth and field references, the initial state.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <bbx/nav/navigate.hpp>
#include <bbx/nav/wgs84.hpp>

#include "eskf.hpp"

namespace bbx::nav::detail {

enum Meas : int {
  m_gps_position, m_gps_altitude, m_gps_velocity, m_gps_invalid, m_mag_heading, m_zupt, m_zaru,
  m_nhc, m_course_align, m_gps_velocity_cross, m_gps_reset, m_count
};
inline constexpr std::array<const char*, m_count> meas_names{
    "gps_position", "gps_altitude", "gps_velocity", "gps_fix_quality", "mag_heading",
    "zero_velocity", "zero_rate", "non_holonomic", "gps_course_heading",
    "gps_velocity_cross_track", "gps_divergence_reset"};

struct GpsEpoch {
  double t_epoch_s = 0.0;
  GpsFix fix;
  std::optional<Vec3> ned_m;  ///< valid fix with lat/lon/alt in the local frame
};

struct Prepared {
  std::vector<double> t_s;
  std::vector<std::uint32_t> index;
  std::vector<Vec3> gyro, accel, mag;  ///< body frame, calibrated
  std::vector<std::uint8_t> clipped, pulse, mag_bad;
  /// 1 where a valid GPS fix within 1 s reports more than rest_max_speed_mps: never a rest.
  std::vector<std::uint8_t> gps_moving;
  Earth earth;
  std::vector<GpsEpoch> gps;  ///< sorted by t_epoch_s
  std::optional<Vec3> field_ned_uT;  ///< reference field (true-north NED) for the mag gates
  /// Steady-state sigma of the Gauss-Markov receiver error per axis (m): horizontal, vertical.
  double gps_error_sigma_h_m = 0.0, gps_error_sigma_v_m = 0.0;
  /// White-noise densities of the process noise (measured on the rests or the parameters).
  double gyro_noise_rads_rthz = 0.0, accel_noise_mps2_rthz = 0.0;
  /// Measurement noise sigma per type (SI: m, m/s, rad) where the type has one: the parameters,
  /// rescaled from the innovations by adapt_measurement_noise (noise_adapt.cpp).
  std::array<double, m_count> noise_sigma{};
  Nominal x0;
  Cov p0 = Cov::Identity();
  /// x0's heading came from the magnetometer (init.cpp); false: from nothing or one GPS course.
  bool x0_heading_from_magnetometer = false;
  double x0_heading_sigma_rad = 0.0;  ///< its part of p0 (about the body z axis)
  /// x0's heading is the first course alignment's, carried back (carry_back_course_heading): it
  /// counts as an absolute heading from the start.
  bool x0_heading_carried_back = false;
};

/// What sets a block's process noise (forward.cpp process_noise).
struct NoiseInputs {
  double duration_s = 0.0;
  double rotation_rad = 0.0;        ///< roll/pitch rotation of the block
  double prior_rotation_rad = 0.0;  ///< before it, decayed (NavParams::gyro_scale_coherence_s)
  std::size_t clipped = 0;    ///< clipped samples in the block
};

/// What the smoother needs of one covariance step, and what the outputs need of the filter. The
/// prediction covariance is not stored: P_k|k-1 = Phi P_k-1|k-1 Phi' + Q(noise) is recomputed.
struct Node {
  std::size_t sample = 0;   ///< IMU sample index of the node
  Nominal predicted, filtered;
  PackedCov p_filt;
  Transition phi;           ///< previous node -> this one (identity for node 0)
  NoiseInputs noise;
  bool rest = false;
};

/// The covariance parts the per-sample outputs report (navigate.cpp).
struct OutputCov {
  Mat3 attitude = Mat3::Zero(), velocity = Mat3::Zero();
  double horizontal_position = 0.0;  ///< P_nn + P_ee
  Vec3 gyro_bias = Vec3::Zero(), accel_bias = Vec3::Zero();  ///< variances
  [[nodiscard]] static OutputCov of(const Cov& P);
};

[[nodiscard]] Cov process_noise(const Prepared& in, const NavParams& prm, const NoiseInputs& noise);

struct Counts {
  std::array<std::size_t, m_count> accepted{}, rejected{};
  /// Sum of the normalized innovation squared r' S^-1 r and of the degrees of freedom over the
  /// accepted updates of each type (the covariance matching of noise_adapt.cpp).
  std::array<double, m_count> nis{};
  std::array<std::size_t, m_count> dof{};
  /// Consecutive valid fixes whose position failed the gate (NavParams::gps_reset_rejections).
  std::size_t gps_position_rejected_run = 0;
  /// Epoch times of the first and the last divergence reset (their count: accepted[m_gps_reset]).
  double gps_first_reset_t_s = 0.0, gps_last_reset_t_s = 0.0;
};

/// Initial measurement noise sigmas from the parameters (noise_adapt.cpp).
[[nodiscard]] std::array<double, m_count> prior_noise_sigmas(const NavParams& params);

/// The outcome of the noise adaptation, per type (NavResult::measurement_noise).
struct NoiseAdaptation {
  std::vector<MeasurementNoise> types;
  int passes = 0;  ///< forward passes run before the final one
};

/// The forward filter at its nodes (one per block); the samples between nodes are re-integrated
/// on demand (block_states), so no per-sample state is stored.
struct ForwardRun {
  std::vector<Node> nodes;
  Counts counts;
  /// (node, covariance) that updates at the node added before measuring (the course alignment's
  /// reset, measurements.cpp): part of that node's process noise, ascending by node.
  std::vector<std::pair<std::size_t, Cov>> added_noise;
  /// Node of the first course alignment when no magnetometer heading was accepted before it.
  std::optional<std::size_t> first_course_alignment_node;
};

[[nodiscard]] ForwardRun run_forward(const Prepared& in, const NavParams& params);
/// The same into `out`, reusing its storage.
void run_forward(const Prepared& in, const NavParams& params, ForwardRun& out);
/// run_forward, after up to noise_adapt_passes passes that rescale in.noise_sigma from the
/// innovations (noise_adapt.cpp); the final pass's run.
[[nodiscard]] ForwardRun adapt_measurement_noise(Prepared& in, const NavParams& params, NoiseAdaptation& out);

/// Smoothed nominal state and the reported covariance parts per node.
struct SmoothedRun {
  std::vector<Nominal> nodes;
  std::vector<OutputCov> cov;
  Vec3 gyro_kz_var = Vec3::Zero();  ///< of the first node (a random constant: the whole run's)
  double mag_azimuth_bias_var = 0.0, gps_time_offset_var = 0.0;  ///< likewise
  std::size_t fallbacks = 0;
};
[[nodiscard]] SmoothedRun run_smoother(const Prepared& in, const NavParams& params, const ForwardRun& fwd);

/// States of the samples of block k (nodes[k-1].sample + 1 .. nodes[k].sample, k >= 1) into out:
/// re-integrated from the previous node as the forward pass did, ending at the node's filtered
/// state (forward), or from the smoothed node with the mismatch at node k spread linearly over
/// the block (smoothed, docs/nav.md "Smoother").
void forward_block_states(const Prepared& in, const ForwardRun& fwd, std::size_t k, std::vector<Nominal>& out);
void smoothed_block_states(const Prepared& in, const ForwardRun& fwd, const SmoothedRun& sm, std::size_t k,
                           std::vector<Nominal>& out);

/// Measurement updates at one node (measurements.cpp). `block` = samples since the last node.
struct BlockSummary {
  std::size_t first = 0, last = 0;  ///< sample range (inclusive) of the block
  bool pulse_hold = false;          ///< a pulse sample within pulse_hold_s before the node
  Vec3 accel_ned_mps2 = Vec3::Zero();  ///< mean kinematic acceleration over the block
  /// Mean magnetometer field of the block's samples, each rotated into the node's body frame by
  /// the integrated attitude (R_node' R_i m_i): the plain mean is the field of the block's middle,
  /// half a block before the node (docs/nav.md "Measurements").
  Vec3 mag_body_uT = Vec3::Zero();
};
/// added_noise accumulates what an update added to P as uncertainty (the course alignment's reset):
/// process noise of the node for the smoother.
bool update_node(const Prepared& in, const NavParams& params, const BlockSummary& block,
                 std::size_t& next_gps, double t_node, Nominal& x, Cov& P, Counts& counts, Cov& added_noise);

}  // namespace bbx::nav::detail
