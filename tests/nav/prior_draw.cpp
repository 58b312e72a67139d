#include "prior_draw.hpp"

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
  return out;
}

}  // namespace navtest
