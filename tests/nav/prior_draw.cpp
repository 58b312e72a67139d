#include "prior_draw.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <bbx/calib/imu_model.hpp>

namespace navtest {
namespace {

// Standard normal draws from mt19937_64 by Box-Muller: the engine's sequence is fixed by the
// standard, std::normal_distribution's is not, so the draws are the same with every library.
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 engine_;
};

Eigen::Vector3d draw3(Normal& n, double sigma) { return Eigen::Vector3d(n(), n(), n()) * sigma; }

// White-equivalent sigma of the truth's lateral and vertical body velocity while rolling, at the
// navigator's block rate: sigma sqrt((1 + phi) / (1 - phi)) with phi the lag-one autocorrelation
// (a first-order Markov error carries that much less information about a constant than white
// noise of the same sigma; BrownHwang2012 ch. 2).
double constraint_sigma_mps(const Drive& d, const bbx::nav::NavParams& params) {
  const auto bs = static_cast<std::size_t>(params.block_samples);
  double s2 = 0.0, lag = 0.0;
  std::size_t n = 0, pairs = 0;
  Eigen::Vector2d prev = Eigen::Vector2d::Zero();
  bool have_prev = false;
  for (std::size_t i = 0; i < d.sim.truth.size(); i += bs) {
    const auto& t = d.sim.truth[i];
    const Eigen::Vector3d vb = t.ned_from_body.conjugate() * t.velocity_ned_mps;
    if (vb.norm() < params.nhc_min_speed_mps) {
      have_prev = false;
      continue;
    }
    const Eigen::Vector2d e = vb.tail<2>();
    s2 += e.squaredNorm();
    n += 2;
    if (have_prev) {
      lag += e.dot(prev);
      pairs += 2;
    }
    prev = e;
    have_prev = true;
  }
  if (n == 0 || pairs == 0 || s2 <= 0.0) return params.nhc_sigma_mps;
  const double var = s2 / static_cast<double>(n);
  const double phi = std::clamp(lag / static_cast<double>(pairs) / var, 0.0, 0.99);
  return std::max(1e-3, std::sqrt(var * (1.0 + phi) / (1.0 - phi)));
}

}  // namespace

DrawnDrive simulate_drive_from_priors(const std::string& name, std::uint64_t seed, bbx::nav::NavParams params) {
  Normal normal(seed ^ 0x9e3779b97f4a7c15ULL);  // a stream apart from the simulator's noise
  PriorDraw draw;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) draw.gyro_scale_misalignment(r, c) += params.gyro_scale_uncertainty * normal();
  draw.gyro_bias_rads = draw3(normal, params.initial_gyro_bias_sigma_rads);
  draw.accel_bias_mps2 = draw3(normal, params.initial_accel_bias_sigma_mps2);
  draw.declination_error_deg = params.declination_sigma_deg * normal();
  draw.gps_fix_time_error_s = params.gps_time_offset_sigma_s * normal();

  auto scenario = load_drive_scenario(name);
  scenario.errors.gyro.scale_misalignment = draw.gyro_scale_misalignment;
  auto& gps = scenario.gps;
  gps.horizontal_sigma_m = gps.hdop * params.gps_uere_m;
  gps.vertical_sigma_m = gps.vdop * params.gps_uere_m;
  gps.position_correlation_s = params.gps_error_correlation_s;
  gps.speed_sigma_mps = 0.0;
  gps.velocity_sigma_mps = params.gps_velocity_sigma_mps;
  // Heading noise of a block mean: (noise / sqrt(samples)) / horizontal field, per sample at
  // 100 Hz (mag_mode 6).
  const double horizontal_uT = scenario.earth.field_ned_uT().head<2>().norm();
  scenario.errors.mag.noise_uT = params.mag_heading_sigma_deg * std::numbers::pi / 180.0 * horizontal_uT *
                                 std::sqrt(static_cast<double>(params.block_samples));
  DrawnDrive out{simulate_scenario(std::move(scenario), seed), params, draw};
  Drive& d = out.drive;
  // The calibration subtracts the true bias plus the draw: the draw is left with the sign flipped
  // (the prior is symmetric).
  auto calibration = true_calibration(d.sim.errors);
  calibration.gyro.bias_rads += draw.gyro_bias_rads;
  calibration.accel.offset_mps2 += draw.accel_bias_mps2;
  d.calibrated = bbx::calib::apply_calibration(calibration, d.sim.samples);
  for (auto& fix : d.gps) fix.t_fix_s += draw.gps_fix_time_error_s;
  out.params.declination_deg = d.scenario.earth.declination_deg + draw.declination_error_deg;
  // The two parts the truth cannot draw from the model, set in the navigator to the truth's:
  out.params.nhc_sigma_mps = constraint_sigma_mps(d, params);
  // the simulator's receiver error is all Gauss-Markov but for the NMEA rounding, largest on the
  // altitude (0.1 m steps: 0.1 / sqrt(12)).
  out.params.gps_white_sigma_m = 0.1 / std::sqrt(12.0);
  return out;
}

}  // namespace navtest
