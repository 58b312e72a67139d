#include <bbx/nav/nav_output.hpp>

#include <fmt/format.h>

namespace bbx::nav {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json bias_json(const NavSample& s, const Eigen::Matrix3d& mpu_from_body) {
  return {{"t_s", s.t_s},
          {"gyro_body_rads", vec(s.gyro_bias_body_rads)},
          {"gyro_mpu_rads", vec(mpu_from_body * s.gyro_bias_body_rads)},
          {"gyro_sigma_body_rads", vec(s.gyro_bias_sigma_rads)},
          {"accel_body_mps2", vec(s.accel_bias_body_mps2)},
          {"accel_mpu_mps2", vec(mpu_from_body * s.accel_bias_body_mps2)},
          {"accel_sigma_body_mps2", vec(s.accel_bias_sigma_mps2)}};
}

}  // namespace

void write_nav_csv(std::ostream& out, const NavResult& r) {
  out << "index,t_s,qw,qx,qy,qz,roll_deg,pitch_deg,heading_deg,vn_mps,ve_mps,vd_mps,speed_kmh,"
         "lat_deg,lon_deg,alt_m,roll_sigma_deg,pitch_sigma_deg,heading_sigma_deg,speed_sigma_kmh,"
         "horizontal_sigma_m\n";
  std::string line;
  for (const auto& s : r.smoothed) {
    line.clear();
    const auto& q = s.ned_from_body;
    const auto& v = s.velocity_ned_mps;
    fmt::format_to(std::back_inserter(line), "{},{:.2f},{:.9f},{:.9f},{:.9f},{:.9f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.3f},",
                   s.index, s.t_s, q.w(), q.x(), q.y(), q.z(), s.roll_deg, s.pitch_deg, s.heading_deg, v.x(), v.y(), v.z(),
                   v.norm() * 3.6);
    if (r.has_origin) fmt::format_to(std::back_inserter(line), "{:.8f},{:.8f},{:.3f},", s.lat_deg, s.lon_deg, s.alt_m);
    else line += ",,,";
    fmt::format_to(std::back_inserter(line), "{:.4f},{:.4f},{:.4f},{:.3f},{:.3f}\n", s.roll_sigma_deg, s.pitch_sigma_deg,
                   s.heading_sigma_deg, s.speed_sigma_mps * 3.6, s.horizontal_position_sigma_m);
    out << line;
  }
}

nlohmann::json summary_json(const NavResult& r, const Eigen::Matrix3d& body_from_mpu) {
  nlohmann::json j;
  const Eigen::Matrix3d mpu_from_body = body_from_mpu.transpose();
  j["samples"] = r.smoothed.size();
  j["origin"] = r.has_origin ? nlohmann::json{{"lat_deg", r.origin_lat_deg}, {"lon_deg", r.origin_lon_deg}, {"alt_m", r.origin_alt_m}}
                             : nlohmann::json(nullptr);
  j["gravity"] = {{"value_mps2", r.gravity_mps2}, {"source", r.gravity_source}};
  j["declination"] = {{"value_deg", r.declination_deg}, {"source", r.declination_source}};
  j["imu_filter_delay"] = {{"gyro_s", r.imu_delay.gyro_s}, {"accel_s", r.imu_delay.accel_s}, {"source", r.imu_delay.source}};
  j["imu_noise"] = {{"gyro_rads_rthz", r.gyro_noise_rads_rthz}, {"accel_mps2_rthz", r.accel_noise_mps2_rthz},
                    {"source", r.noise_source}};
  if (r.field)
    j["reference_field"] = {{"model", r.field->source}, {"total_uT", r.field->total_nT / 1000.0},
                            {"inclination_deg", r.field->inclination_deg}, {"declination_deg", r.field->declination_deg},
                            {"within_model_validity", r.field->within_validity}};
  else
    j["reference_field"] = nullptr;
  if (!r.smoothed.empty())
    j["biases"] = {{"start", bias_json(r.smoothed.front(), mpu_from_body)}, {"end", bias_json(r.smoothed.back(), mpu_from_body)}};
  const auto vec = [](const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
  j["gyro_yaw_column_body"] = {{"value", vec(r.gyro_yaw_column)}, {"sigma", vec(r.gyro_yaw_column_sigma)}};
  j["mag_azimuth_bias_deg"] = {{"value", r.mag_azimuth_bias_deg}, {"sigma", r.mag_azimuth_bias_sigma_deg}};
  j["gps_time_offset_s"] = {{"value", r.gps_time_offset_s}, {"sigma", r.gps_time_offset_sigma_s}};
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& c : r.counts) counts[c.name] = {{"accepted", c.accepted}, {"rejected", c.rejected}};
  j["measurements"] = counts;
  nlohmann::json noise = nlohmann::json::object();
  for (const auto& n : r.measurement_noise)
    noise[n.name] = {{"unit", n.unit}, {"prior_sigma", n.prior_sigma}, {"sigma", n.sigma}, {"nis_per_dof", n.nis_per_dof},
                     {"updates", n.updates}, {"source", n.source}};
  j["measurement_noise"] = {{"passes", r.noise_adapt_passes}, {"types", noise}};
  j["gps_epoch_rate_hz"] = r.gps_epoch_rate_hz;
  j["clipped_samples"] = r.clipped_samples;
  j["pulse_samples"] = r.pulse_samples;
  j["rest_blocks"] = r.rest_blocks;
  j["smoother_fallbacks"] = r.smoother_fallbacks;
  j["warnings"] = r.warnings;
  return j;
}

nlohmann::json params_json(const NavParams& p) {
  nlohmann::json j;
#define BBX_NAV_P(name) j[#name] = p.name
  BBX_NAV_P(block_samples); BBX_NAV_P(gyro_noise_rads_rthz); BBX_NAV_P(accel_noise_mps2_rthz); BBX_NAV_P(noise_from_rests); BBX_NAV_P(noise_min_rest_s);
  BBX_NAV_P(gyro_bias_walk_rads_rts); BBX_NAV_P(accel_bias_walk_mps2_rts); BBX_NAV_P(gyro_scale_uncertainty);
  BBX_NAV_P(earth_rotation); BBX_NAV_P(forward_samples); BBX_NAV_P(initial_tilt_sigma_deg); BBX_NAV_P(initial_heading_sigma_deg);
  BBX_NAV_P(initial_velocity_sigma_mps); BBX_NAV_P(initial_gyro_bias_sigma_rads); BBX_NAV_P(initial_accel_bias_sigma_mps2);
  BBX_NAV_P(init_window_s); BBX_NAV_P(gps_uere_m); BBX_NAV_P(gps_min_position_sigma_m);
  BBX_NAV_P(gps_error_correlation_s); BBX_NAV_P(gps_white_sigma_m);
  BBX_NAV_P(gps_velocity_sigma_mps); BBX_NAV_P(gps_velocity_cross_sigma_mps); BBX_NAV_P(gps_min_satellites); BBX_NAV_P(gps_max_hdop); BBX_NAV_P(gps_gate_chi2); BBX_NAV_P(gps_reset_rejections); BBX_NAV_P(gps_reset_tilt_sigma_deg);
  BBX_NAV_P(gps_altitude_lag_s); BBX_NAV_P(course_align_heading_sigma_deg);
  BBX_NAV_P(course_align_min_speed_mps); BBX_NAV_P(course_align_sigma_deg); BBX_NAV_P(course_align_max_yaw_rate_rads); BBX_NAV_P(use_magnetometer); BBX_NAV_P(mag_heading_sigma_deg);
  BBX_NAV_P(declination_sigma_deg); BBX_NAV_P(gps_time_offset_sigma_s); BBX_NAV_P(mag_field_tolerance); BBX_NAV_P(mag_dip_tolerance_deg); BBX_NAV_P(rest_gyro_rads);
  BBX_NAV_P(rest_accel_std_mps2); BBX_NAV_P(rest_max_speed_mps); BBX_NAV_P(rest_max_horizontal_accel_mps2); BBX_NAV_P(gyro_scale_coherence_s); BBX_NAV_P(zupt_sigma_mps); BBX_NAV_P(zaru_sigma_rads); BBX_NAV_P(nhc_min_speed_mps);
  BBX_NAV_P(nhc_sigma_mps); BBX_NAV_P(nhc_max_lateral_accel_mps2); BBX_NAV_P(nhc_max_yaw_rate_rads);
  BBX_NAV_P(clip_fraction); BBX_NAV_P(pulse_accel_mps2); BBX_NAV_P(pulse_hold_s); BBX_NAV_P(clipped_velocity_sigma_mps);
  BBX_NAV_P(noise_adapt_passes); BBX_NAV_P(noise_adapt_tolerance); BBX_NAV_P(noise_adapt_min_updates); BBX_NAV_P(gps_white_sigma_min_m); BBX_NAV_P(gps_white_sigma_max_m);
  BBX_NAV_P(gps_velocity_sigma_min_mps); BBX_NAV_P(gps_velocity_sigma_max_mps); BBX_NAV_P(nhc_sigma_min_mps); BBX_NAV_P(nhc_sigma_max_mps);
  BBX_NAV_P(mag_heading_sigma_min_deg); BBX_NAV_P(mag_heading_sigma_max_deg);
#undef BBX_NAV_P
  j["declination_deg"] = p.declination_deg ? nlohmann::json(*p.declination_deg) : nlohmann::json(nullptr);
  j["gps_latency_s"] = p.gps_latency_s ? nlohmann::json(*p.gps_latency_s) : nlohmann::json(nullptr);
  j["gravity_mps2"] = p.gravity_mps2 ? nlohmann::json(*p.gravity_mps2) : nlohmann::json(nullptr);
  return j;
}

}  // namespace bbx::nav
