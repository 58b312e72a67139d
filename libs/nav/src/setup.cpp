// Setup of a navigation run (docs/nav.md "Inputs", "Initialisation"): body-frame samples with
// clip and pulse marks, GPS epochs, gravity, the reference field, the initial state.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "setup.hpp"

namespace bbx::nav::detail {
namespace {

constexpr double rad = std::numbers::pi / 180.0;
// docs/conventions.md "Sensor frames": x_mag = y_mpu, y_mag = x_mpu, z_mag = -z_mpu.
const Mat3 mpu_from_mag = (Mat3() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished();

void check_input(const NavInput& in) {
  if (in.imu.size() < 2) throw std::invalid_argument("navigate: fewer than 2 IMU samples");
  const Mat3& r = in.body_from_mpu;
  if (!r.allFinite() || (r * r.transpose() - Mat3::Identity()).norm() > 1e-6 || r.determinant() < 0.0)
    throw std::invalid_argument("navigate: body_from_mpu is not a rotation matrix");
  for (std::size_t i = 0; i < in.imu.size(); ++i) {
    const auto& s = in.imu[i];
    if (!std::isfinite(s.t_s) || !s.accel_mps2.allFinite() || !s.gyro_rads.allFinite() || !s.mag_uT.allFinite())
      throw std::invalid_argument(fmt::format("navigate: sample {} (index {}) is not finite", i, s.index));
    if (i > 0 && !(s.t_s > in.imu[i - 1].t_s))
      throw std::invalid_argument(fmt::format("navigate: t_s not increasing at sample {} (index {})", i, s.index));
  }
}

bool raw_clipped(const imu::RawTriple& r, double fraction) {
  const double lim = fraction * 32767.0;
  return std::any_of(r.xyz.begin(), r.xyz.end(), [&](std::int16_t v) { return std::abs(static_cast<double>(v)) >= lim; });
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Steady-state sigma of the correlated receiver error: median DOP of the usable fixes x UERE
// (HDOP 3 and VDOP 2 HDOP when the receiver gives none, as for the white model), at least the floor.
void gps_error_sigmas(Prepared& p, const NavParams& prm) {
  if (prm.gps_error_correlation_s <= 0.0) return;  // white model: no error state
  std::vector<double> h, v;
  for (const auto& e : p.gps) {
    if (!e.fix.valid || !e.ned_m) continue;
    h.push_back(e.fix.hdop.value_or(3.0));
    v.push_back(e.fix.vdop.value_or(2.0 * e.fix.hdop.value_or(3.0)));
  }
  if (h.empty()) return;
  p.gps_error_sigma_h_m = std::max(prm.gps_min_position_sigma_m, median(h) * prm.gps_uere_m);
  p.gps_error_sigma_v_m = std::max(prm.gps_min_position_sigma_m, median(v) * prm.gps_uere_m);
}

// Prepared::gps_moving: the samples within 1 s of a valid fix reporting more than
// rest_max_speed_mps (the rest tests of the noise measurement and of the filter).
void mark_gps_moving(Prepared& p, const NavParams& prm) {
  p.gps_moving.assign(p.t_s.size(), 0);
  for (const auto& e : p.gps) {
    if (!e.fix.valid || !e.fix.speed_mps || *e.fix.speed_mps <= prm.rest_max_speed_mps) continue;
    auto i = std::lower_bound(p.t_s.begin(), p.t_s.end(), e.t_epoch_s - 1.0);
    for (; i != p.t_s.end() && *i <= e.t_epoch_s + 1.0; ++i) p.gps_moving[static_cast<std::size_t>(i - p.t_s.begin())] = 1;
  }
}

}  // namespace

Setup prepare(const NavInput& input, const NavParams& prm) {
  check_input(input);
  Setup s;
  Prepared& p = s.prepared;
  const std::size_t n = input.imu.size();
  const Mat3 body_from_mag = input.body_from_mpu * mpu_from_mag;
  p.t_s.resize(n);
  p.index.resize(n);
  p.gyro.resize(n);
  p.accel.resize(n);
  p.mag.resize(n);
  p.clipped.resize(n);
  p.pulse.resize(n);
  p.mag_bad.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& q = input.imu[i];
    p.t_s[i] = q.t_s;
    p.index[i] = q.index;
    p.gyro[i] = input.body_from_mpu * q.gyro_rads;
    p.accel[i] = input.body_from_mpu * q.accel_mps2;
    p.mag[i] = body_from_mag * q.mag_uT;
    p.clipped[i] = (q.flags & imu::flag_accel_saturated) || raw_clipped(q.accel_raw, prm.clip_fraction);
    const bool gyro_clip = (q.flags & imu::flag_gyro_saturated) || raw_clipped(q.gyro_raw, prm.clip_fraction);
    p.pulse[i] = p.clipped[i] || gyro_clip || p.accel[i].norm() > prm.pulse_accel_mps2;
    p.mag_bad[i] = (q.flags & imu::flag_mag_overflow) != 0;
    if (p.clipped[i]) ++s.clipped_samples;
    if (p.pulse[i]) ++s.pulse_samples;
  }

  if (input.imu_delay) {
    s.imu_delay = *input.imu_delay;
    compensate_filter_delay(p, s.imu_delay);
  } else {
    s.imu_delay.source = "none (DLPF codes unknown)";
    s.warnings.push_back("gyro/accel filter delay unknown (no DLPF codes): not compensated");
  }

  // Origin: the first valid fix with a position.
  const GpsFix* first = nullptr;
  for (const auto& f : input.gps)
    if (f.valid && f.lat_deg && f.lon_deg && f.alt_m) { first = &f; break; }
  if (first) s.frame.emplace(*first->lat_deg, *first->lon_deg, *first->alt_m);
  else s.warnings.push_back("no valid GPS fix: position and velocity are inertial only (unbounded error)");

  // Gravity: override, the dump's recorded value, WGS84 normal gravity at the origin, standard.
  if (prm.gravity_mps2) { s.gravity_mps2 = *prm.gravity_mps2; s.gravity_source = "parameter"; }
  else if (input.recorded_gravity_mps2) { s.gravity_mps2 = *input.recorded_gravity_mps2; s.gravity_source = "dump (recorded local gravity)"; }
  else if (first) {
    s.gravity_mps2 = normal_gravity_mps2(*first->lat_deg, *first->alt_m);
    s.gravity_source = fmt::format("WGS84 normal gravity at {:.5f}, {:.5f}, {:.0f} m", *first->lat_deg, *first->lon_deg, *first->alt_m);
  } else {
    s.gravity_mps2 = 9.80665;
    s.gravity_source = "standard gravity (no position known)";
    s.warnings.push_back("gravity: standard value used, no GPS position");
  }
  p.earth.gravity_ned_mps2 = Vec3(0, 0, s.gravity_mps2);
  if (prm.earth_rotation && first)
    p.earth.rate_ned_rads = earth_rate_rads * Vec3(std::cos(*first->lat_deg * rad), 0.0, -std::sin(*first->lat_deg * rad));

  // Reference field and declination.
  const GpsFix* dated = nullptr;
  for (const auto& f : input.gps)
    if (f.valid && f.lat_deg && f.lon_deg && f.decimal_year) { dated = &f; break; }
  if (dated) s.field = igrf13(*dated->lat_deg, *dated->lon_deg, dated->alt_m.value_or(0.0), *dated->decimal_year);
  if (s.field) {
    s.declination_deg = s.field->declination_deg;
    s.declination_source = fmt::format("IGRF-13 at {:.5f}, {:.5f}, year {:.3f}", *dated->lat_deg, *dated->lon_deg, *dated->decimal_year);
    if (!s.field->within_validity) s.warnings.push_back("IGRF-13 used outside 2015-2025: secular variation extrapolated");
  }
  if (prm.declination_deg) { s.declination_deg = *prm.declination_deg; s.declination_source = "parameter"; }
  if (s.field) {
    const double d = s.declination_deg * rad, inc = s.field->inclination_deg * rad, F = s.field->total_nT / 1000.0;
    p.field_ned_uT = Vec3(F * std::cos(inc) * std::cos(d), F * std::cos(inc) * std::sin(d), F * std::sin(inc));
  } else {
    s.warnings.push_back("no reference field (no dated GPS fix): magnetometer heading not used");
    if (s.declination_source.empty()) s.declination_source = "none";
  }

  // GPS epochs.
  for (const auto& f : input.gps) {
    GpsEpoch e;
    e.t_epoch_s = prm.gps_latency_s ? f.t_record_s - *prm.gps_latency_s : f.t_fix_s;
    e.fix = f;
    if (s.frame && f.valid && f.lat_deg && f.lon_deg && f.alt_m) e.ned_m = s.frame->ned_m(*f.lat_deg, *f.lon_deg, *f.alt_m);
    p.gps.push_back(e);
  }
  std::stable_sort(p.gps.begin(), p.gps.end(), [](const GpsEpoch& a, const GpsEpoch& b) { return a.t_epoch_s < b.t_epoch_s; });
  if (p.gps.size() >= 2) {
    const double span = p.gps.back().t_epoch_s - p.gps.front().t_epoch_s;
    if (span > 0) s.gps_rate_hz = static_cast<double>(p.gps.size() - 1) / span;
  }
  gps_error_sigmas(p, prm);
  mark_gps_moving(p, prm);
  p.noise_sigma = prior_noise_sigmas(prm);
  s.noise_source = measure_noise(p, prm);
  initial_state(s, prm);
  return s;
}

}  // namespace bbx::nav::detail
