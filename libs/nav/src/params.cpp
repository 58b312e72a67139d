#include <bbx/nav/params.hpp>

#include <cmath>

#include <fmt/format.h>

namespace bbx::nav {
namespace {
void check(std::vector<std::string>& out, const char* name, double v, double lo, double hi) {
  if (!std::isfinite(v) || v < lo || v > hi)
    out.push_back(fmt::format("{} = {} is outside [{}, {}]", name, v, lo, hi));
}
}  // namespace

std::vector<std::string> NavParams::validate() const {
  std::vector<std::string> e;
  check(e, "block_samples", block_samples, 1, 50);
  check(e, "gyro_noise_rads_rthz", gyro_noise_rads_rthz, 1e-6, 0.1);
  check(e, "accel_noise_mps2_rthz", accel_noise_mps2_rthz, 1e-5, 1.0);
  check(e, "noise_min_rest_s", noise_min_rest_s, 0.5, 600.0);
  check(e, "gyro_bias_walk_rads_rts", gyro_bias_walk_rads_rts, 0.0, 1e-2);
  check(e, "gyro_scale_uncertainty", gyro_scale_uncertainty, 0.0, 0.1);
  check(e, "accel_bias_walk_mps2_rts", accel_bias_walk_mps2_rts, 0.0, 1.0);
  check(e, "initial_tilt_sigma_deg", initial_tilt_sigma_deg, 0.01, 45.0);
  check(e, "initial_heading_sigma_deg", initial_heading_sigma_deg, 0.01, 90.0);
  check(e, "initial_velocity_sigma_mps", initial_velocity_sigma_mps, 1e-3, 100.0);
  check(e, "initial_gyro_bias_sigma_rads", initial_gyro_bias_sigma_rads, 1e-6, 1.0);
  check(e, "initial_accel_bias_sigma_mps2", initial_accel_bias_sigma_mps2, 1e-5, 5.0);
  check(e, "init_window_s", init_window_s, 0.01, 10.0);
  if (gps_latency_s) check(e, "gps_latency_s", *gps_latency_s, 0.0, 1.0);
  check(e, "gps_uere_m", gps_uere_m, 0.01, 100.0);
  check(e, "gps_time_offset_sigma_s", gps_time_offset_sigma_s, 1e-4, 0.5);
  check(e, "gps_min_position_sigma_m", gps_min_position_sigma_m, 0.0, 100.0);
  check(e, "gps_error_correlation_s", gps_error_correlation_s, 0.0, 3600.0);
  check(e, "gps_white_sigma_m", gps_white_sigma_m, 0.01, 100.0);
  check(e, "gps_velocity_sigma_mps", gps_velocity_sigma_mps, 1e-3, 10.0);
  check(e, "gps_velocity_cross_sigma_mps", gps_velocity_cross_sigma_mps, 1e-3, 10.0);
  check(e, "gps_min_satellites", gps_min_satellites, 0, 40);
  check(e, "gps_max_hdop", gps_max_hdop, 0.5, 99.0);
  check(e, "gps_gate_chi2", gps_gate_chi2, 1.0, 1e6);
  check(e, "gps_altitude_lag_s", gps_altitude_lag_s, 0.0, 2.0);
  check(e, "mag_heading_sigma_deg", mag_heading_sigma_deg, 0.05, 90.0);
  check(e, "course_align_heading_sigma_deg", course_align_heading_sigma_deg, 0.1, 180.0);
  check(e, "course_align_min_speed_mps", course_align_min_speed_mps, 0.5, 100.0);
  check(e, "course_align_sigma_deg", course_align_sigma_deg, 0.1, 45.0);
  check(e, "course_align_max_yaw_rate_rads", course_align_max_yaw_rate_rads, 0.001, 5.0);
  check(e, "mag_field_tolerance", mag_field_tolerance, 0.0, 1.0);
  check(e, "mag_dip_tolerance_deg", mag_dip_tolerance_deg, 0.0, 90.0);
  if (declination_deg) check(e, "declination_deg", *declination_deg, -180.0, 180.0);
  check(e, "declination_sigma_deg", declination_sigma_deg, 0.01, 20.0);
  check(e, "rest_gyro_rads", rest_gyro_rads, 0.0, 1.0);
  check(e, "rest_accel_std_mps2", rest_accel_std_mps2, 0.0, 5.0);
  check(e, "rest_max_speed_mps", rest_max_speed_mps, 0.0, 10.0);
  check(e, "rest_max_horizontal_accel_mps2", rest_max_horizontal_accel_mps2, 0.0, 10.0);
  check(e, "gyro_scale_coherence_s", gyro_scale_coherence_s, 0.1, 3600.0);
  check(e, "gps_reset_rejections", gps_reset_rejections, 0, 100);
  check(e, "gps_reset_tilt_sigma_deg", gps_reset_tilt_sigma_deg, 0.1, 90.0);
  check(e, "zupt_sigma_mps", zupt_sigma_mps, 1e-4, 1.0);
  check(e, "zaru_sigma_rads", zaru_sigma_rads, 1e-6, 0.1);
  check(e, "nhc_min_speed_mps", nhc_min_speed_mps, 0.0, 50.0);
  check(e, "nhc_sigma_mps", nhc_sigma_mps, 1e-3, 5.0);
  check(e, "nhc_max_lateral_accel_mps2", nhc_max_lateral_accel_mps2, 0.1, 100.0);
  check(e, "nhc_max_yaw_rate_rads", nhc_max_yaw_rate_rads, 0.01, 20.0);
  check(e, "clip_fraction", clip_fraction, 0.5, 1.0);
  check(e, "pulse_accel_mps2", pulse_accel_mps2, 10.0, 2000.0);
  check(e, "pulse_hold_s", pulse_hold_s, 0.0, 10.0);
  check(e, "clipped_velocity_sigma_mps", clipped_velocity_sigma_mps, 0.0, 100.0);
  check(e, "noise_adapt_passes", noise_adapt_passes, 0, 8);
  check(e, "noise_adapt_tolerance", noise_adapt_tolerance, 0.001, 1.0);
  check(e, "noise_adapt_min_updates", noise_adapt_min_updates, 1, 1e6);
  check(e, "gps_white_sigma_min_m", gps_white_sigma_min_m, 0.001, gps_white_sigma_max_m);
  check(e, "gps_white_sigma_max_m", gps_white_sigma_max_m, gps_white_sigma_min_m, 100.0);
  check(e, "gps_velocity_sigma_min_mps", gps_velocity_sigma_min_mps, 1e-4, gps_velocity_sigma_max_mps);
  check(e, "gps_velocity_sigma_max_mps", gps_velocity_sigma_max_mps, gps_velocity_sigma_min_mps, 10.0);
  check(e, "nhc_sigma_min_mps", nhc_sigma_min_mps, 1e-4, nhc_sigma_max_mps);
  check(e, "nhc_sigma_max_mps", nhc_sigma_max_mps, nhc_sigma_min_mps, 10.0);
  check(e, "mag_heading_sigma_min_deg", mag_heading_sigma_min_deg, 0.01, mag_heading_sigma_max_deg);
  check(e, "mag_heading_sigma_max_deg", mag_heading_sigma_max_deg, mag_heading_sigma_min_deg, 90.0);
  if (gravity_mps2) check(e, "gravity_mps2", *gravity_mps2, 9.7, 9.9);
  return e;
}

}  // namespace bbx::nav
