#include <bbx/sim/scenario.hpp>

#include <algorithm>
#include <cmath>

#include <Eigen/LU>
#include <fmt/format.h>

#include "utc.hpp"

namespace bbx::sim {

namespace {

double pulse_duration(const CrashSegment& c) {
  if (c.shape == PulseShape::recorded && c.recorded.size() >= 2) {
    return c.recorded.back()[0] - c.recorded.front()[0];
  }
  return c.duration_s;
}

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

double segment_duration_s(const Segment& segment) {
  if (const auto* c = std::get_if<CrashSegment>(&segment)) {
    const double tp = pulse_duration(*c);
    const double rot = c->rotation_s > 0.0 ? c->rotation_s : tp;
    return std::max(tp + c->stop_s, rot);
  }
  return std::visit([](const auto& s) -> double {
    using T = std::decay_t<decltype(s)>;
    if constexpr (std::is_same_v<T, CrashSegment>) {
      return 0.0;
    } else {
      return s.duration_s;
    }
  }, segment);
}

double Scenario::duration_s() const {
  double t = 0.0;
  for (const Segment& s : segments) t += segment_duration_s(s);
  return t;
}

std::vector<std::string> Scenario::validate() const {
  std::vector<std::string> out;
  auto bad = [&out](const std::string& path, const std::string& why) {
    out.push_back(path + ": " + why);
  };
  if (segments.empty()) bad("/segments", "at least one segment is needed");
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::string p = fmt::format("/segments/{}", i);
    const Segment& seg = segments[i];
    if (const auto* c = std::get_if<CrashSegment>(&seg)) {
      if (c->delta_v_kmh && c->peak_g) bad(p, "give either delta_v_kmh or peak_g, not both");
      if (c->delta_v_kmh && !(*c->delta_v_kmh >= 0.0)) bad(p + "/delta_v_kmh", "must be >= 0");
      if (c->peak_g && !(*c->peak_g > 0.0)) bad(p + "/peak_g", "must be > 0");
      if (!(c->stop_s >= 0.0)) bad(p + "/stop_s", "must be >= 0");
      if (!(c->rotation_s >= 0.0)) bad(p + "/rotation_s", "must be >= 0");
      if (c->shape == PulseShape::recorded) {
        if (c->recorded.size() < 2) {
          bad(p + "/recorded", "needs at least two [t_s, accel] points");
        } else {
          double area = 0.0;
          for (std::size_t k = 0; k + 1 < c->recorded.size(); ++k) {
            if (!(c->recorded[k + 1][0] > c->recorded[k][0])) {
              bad(p + "/recorded", "times must increase strictly");
              break;
            }
            area += 0.5 * (c->recorded[k + 1][0] - c->recorded[k][0]) *
                    (c->recorded[k][1] + c->recorded[k + 1][1]);
          }
          if (!(area > 0.0)) bad(p + "/recorded", "the pulse area must be positive");
        }
      } else if (!(c->duration_s > 0.0)) {
        bad(p + "/duration_s", "must be > 0");
      }
      continue;
    }
    const double d = segment_duration_s(seg);
    if (!(d > 0.0) || !std::isfinite(d)) bad(p + "/duration_s", "must be > 0");
    if (const auto* pose = std::get_if<PoseSegment>(&seg)) {
      if (!(pose->transition_s >= 0.0)) bad(p + "/transition_s", "must be >= 0");
    } else if (const auto* r = std::get_if<RotationSegment>(&seg)) {
      if (!(r->axis_body.norm() > 0.0) || !finite3(r->axis_body)) bad(p + "/axis_body", "must be a non-zero vector");
      if (!(r->ramp_s >= 0.0)) bad(p + "/ramp_s", "must be >= 0");
    } else if (const auto* rr = std::get_if<RandomRotationSegment>(&seg)) {
      if (rr->components < 1) bad(p + "/components", "must be >= 1");
      if (!(rr->max_frequency_hz > 0.0)) bad(p + "/max_frequency_hz", "must be > 0");
      if (!(rr->rms_rate_dps >= 0.0)) bad(p + "/rms_rate_dps", "must be >= 0");
      if (!(rr->ramp_s >= 0.0)) bad(p + "/ramp_s", "must be >= 0");
    } else if (const auto* t = std::get_if<TumbleSegment>(&seg)) {
      if (!(t->tilt_max_deg >= 0.0 && t->tilt_max_deg <= 180.0)) bad(p + "/tilt_max_deg", "must be in [0, 180]");
      if (!(t->tilt_cycles >= 0.0)) bad(p + "/tilt_cycles", "must be >= 0");
      if (!(t->ramp_s >= 0.0)) bad(p + "/ramp_s", "must be >= 0");
    } else if (const auto* dr = std::get_if<DriveSegment>(&seg)) {
      if (!(dr->speed_end_kmh >= 0.0)) bad(p + "/speed_end_kmh", "must be >= 0");
      if (!(std::abs(dr->slope_deg) < 45.0)) bad(p + "/slope_deg", "must be within +-45 deg");
    }
  }
  const Eigen::Matrix3d m = body_from_mpu;
  if (!m.allFinite() || (m.transpose() * m - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
      std::abs(m.determinant() - 1.0) > 1e-6) {
    bad("/body_from_mpu", "must be a rotation matrix (orthonormal, det +1)");
  }
  if (sensor.accel_fs_code < 0 || sensor.accel_fs_code > 3) bad("/sensor/accel_fs_code", "must be 0..3");
  if (sensor.gyro_fs_code < 0 || sensor.gyro_fs_code > 3) bad("/sensor/gyro_fs_code", "must be 0..3");
  if (sensor.dlpf_code < 0 || sensor.dlpf_code > 7) bad("/sensor/dlpf_code", "must be 0..7");
  if (sensor.accel_dlpf_code < 0 || sensor.accel_dlpf_code > 7) bad("/sensor/accel_dlpf_code", "must be 0..7");
  if (sensor.smplrt_div < 0 || sensor.smplrt_div > 255) bad("/sensor/smplrt_div", "must be 0..255");
  if (sensor.mag_output_bits != 14 && sensor.mag_output_bits != 16) bad("/sensor/mag_output_bits", "must be 14 or 16");
  if (sensor.mag_mode != 0 && sensor.mag_mode != 2 && sensor.mag_mode != 6) {
    bad("/sensor/mag_mode", "offline runs support 0 (power-down), 2 (8 Hz) and 6 (100 Hz)");
  }
  if (!(earth.gravity_mps2 > 0.0)) bad("/earth/gravity_mps2", "must be > 0");
  if (!(earth.field_total_uT >= 0.0)) bad("/earth/field_total_uT", "must be >= 0");
  if (!(std::abs(earth.inclination_deg) <= 90.0)) bad("/earth/inclination_deg", "must be within +-90");
  if (!(gps.rate_hz > 0.0 && gps.rate_hz <= 10.0)) bad("/gps/rate_hz", "must be in (0, 10]");
  if (gps.baud <= 0) bad("/gps/baud", "must be > 0");
  if (!(gps.velocity_sigma_mps >= 0.0)) bad("/gps/velocity_sigma_mps", "must be >= 0");
  if (!detail::parse_utc(gps.utc_start)) bad("/gps/utc_start", "must be YYYY-MM-DDTHH:MM:SSZ");
  if (!(std::abs(gps.origin_lat_deg) < 89.0)) bad("/gps/origin_lat_deg", "must be within +-89");
  for (std::size_t i = 0; i < gps.fix_loss.size(); ++i) {
    if (!(gps.fix_loss[i].t_end_s > gps.fix_loss[i].t_start_s)) {
      bad(fmt::format("/gps/fix_loss/{}", i), "t_end_s must be > t_start_s");
    }
  }
  for (std::size_t i = 0; i < vibration.size(); ++i) {
    if (!(vibration[i].t_end_s > vibration[i].t_start_s)) {
      bad(fmt::format("/vibration/{}", i), "t_end_s must be > t_start_s");
    }
  }
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (!(events[i].t_s >= 0.0)) bad(fmt::format("/events/{}/t_s", i), "must be >= 0");
  }
  const DeviceErrors& e = errors;
  if (e.gyro.noise_density_dps_rthz < 0.0 || e.gyro.bias_random_walk_dps_rts < 0.0 ||
      e.accel.noise_density_g_rthz < 0.0 || e.accel.offset_random_walk_mps2_rts < 0.0 ||
      e.mag.noise_uT < 0.0) {
    bad("/errors", "noise and random-walk terms must be >= 0");
  }
  if (!(std::abs(e.mag.soft_iron.determinant()) > 1e-6)) bad("/errors/mag/soft_iron", "must be invertible");
  if (!(e.temp_warmup_tau_s > 0.0)) bad("/errors/temp_warmup_tau_s", "must be > 0");
  return out;
}

}  // namespace bbx::sim
