#include "sim_drive.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include <bbx/calib/imu_model.hpp>
#include <bbx/parse/records.hpp>
#include <bbx/fusion/fuse.hpp>
#include <bbx/nav/geomagnetic.hpp>
#include <bbx/nav/wgs84.hpp>
#include <bbx/sim/scenario_json.hpp>

namespace navtest {
namespace {

constexpr double deg = 180.0 / std::numbers::pi;

double wrap180(double a) { return std::remainder(a, 360.0); }

std::vector<std::string> fields(const std::string& sentence) {
  std::vector<std::string> out;
  const std::size_t star = sentence.find('*');
  std::stringstream ss(sentence.substr(1, star == std::string::npos ? std::string::npos : star - 1));
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!sentence.empty() && sentence[star - 1] == ',') out.emplace_back();
  return out;
}

std::optional<double> number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  return std::stod(s);
}

// ddmm.mmmm -> degrees
std::optional<double> angle(const std::string& s, const std::string& hemi, int deg_digits) {
  if (s.size() < static_cast<std::size_t>(deg_digits)) return std::nullopt;
  const double d = std::stod(s.substr(0, static_cast<std::size_t>(deg_digits)));
  const double m = std::stod(s.substr(static_cast<std::size_t>(deg_digits)));
  const double v = d + m / 60.0;
  return (hemi == "S" || hemi == "W") ? -v : v;
}

}  // namespace

bbx::nav::NavParams sim_params() {
  bbx::nav::NavParams p;
  p.earth_rotation = false;  // libs/sim has no Earth rate in its gyro model
  return p;
}

bbx::nav::NavInput nav_input(const Drive& d) {
  return {d.calibrated, d.gps, d.scenario.body_from_mpu, d.scenario.earth.gravity_mps2,
          bbx::nav::imu_filter_delay(d.scenario.sensor.dlpf_code, d.scenario.sensor.accel_dlpf_code)};
}

std::vector<bbx::nav::GpsFix> firmware1_gps(const bbx::sim::SimResult& sim, const bbx::sim::Scenario& s) {
  std::vector<bbx::nav::GpsFix> out;
  std::optional<double> alt, hdop, vdop;
  std::optional<int> sats;
  const double period = 0.01;
  for (const auto& n : sim.nmea) {
    const auto f = fields(n.text);
    if (f.empty()) continue;
    const std::string type = f[0].substr(2);
    if (type == "GGA" && f.size() > 9) {
      alt = number(f[9]);
      if (!f[7].empty()) sats = std::stoi(f[7]);
    } else if (type == "GSA" && f.size() > 17) {
      hdop = number(f[16]);
      vdop = number(f[17]);
    } else if (type == "RMC" && f.size() > 9) {
      bbx::nav::GpsFix g;
      const double end_s = n.t_s + static_cast<double>(n.text.size()) * 10.0 / s.gps.baud;
      g.t_record_s = std::floor(end_s / period) * period;  // last sample written when stored
      g.t_fix_s = g.t_record_s - bbx::parse::format1_record_fix_delay_s;  // the parser's format-1 rule
      g.valid = f[2] == "A";
      g.lat_deg = angle(f[3], f[4], 2);
      g.lon_deg = angle(f[5], f[6], 3);
      if (auto kn = number(f[7])) g.speed_mps = *kn * 1852.0 / 3600.0;
      g.course_deg = number(f[8]);
      g.alt_m = alt;
      g.hdop = hdop;
      g.vdop = vdop;
      g.satellites = sats;
      if (f[9].size() == 6 && f[1].size() >= 6) {
        const double sod = std::stod(f[1].substr(0, 2)) * 3600 + std::stod(f[1].substr(2, 2)) * 60 + std::stod(f[1].substr(4));
        g.decimal_year = bbx::nav::decimal_year(2000 + std::stoi(f[9].substr(4, 2)), std::stoi(f[9].substr(2, 2)),
                                                std::stoi(f[9].substr(0, 2)), sod);
      }
      if (!g.lat_deg) g.valid = false;
      out.push_back(g);
    }
  }
  return out;
}

bbx::calib::Calibration true_calibration(const bbx::sim::DeviceErrors& e) {
  bbx::calib::Calibration c;
  c.gyro.calibrated = c.accel.calibrated = c.mag.calibrated = true;
  c.gyro.bias_rads = e.gyro.bias_rads;
  c.accel.offset_mps2 = e.accel.offset_mps2;
  c.accel.matrix = e.accel.scale_misalignment.inverse();
  c.mag.hard_iron_uT = e.mag.hard_iron_uT;
  c.mag.soft_iron = e.mag.soft_iron.inverse();
  return c;
}

bbx::sim::Scenario load_drive_scenario(const std::string& name) {
  return bbx::sim::load_scenario_file(std::string(BBX_TESTDATA_DIR) + "/scenarios/" + name + ".json");
}

Drive simulate_drive(const std::string& name, std::uint64_t seed) {
  return simulate_scenario(load_drive_scenario(name), seed);
}

Drive simulate_scenario(bbx::sim::Scenario scenario, std::uint64_t seed) {
  Drive d;
  d.scenario = std::move(scenario);
  d.sim = bbx::sim::simulate(d.scenario, seed == 0 ? d.scenario.seed : seed);
  d.calibrated = bbx::calib::apply_calibration(true_calibration(d.sim.errors), d.sim.samples);
  d.gps = firmware1_gps(d.sim, d.scenario);
  return d;
}

Metrics compare(const Drive& d, const std::vector<bbx::nav::NavSample>& est, double t_from_s) {
  return compare(d.scenario, d.sim.truth, est, t_from_s);
}

Metrics compare(const bbx::sim::Scenario& scenario, const std::vector<bbx::sim::TruthState>& truth,
                const std::vector<bbx::nav::NavSample>& est, double t_from_s) {
  Metrics m;
  const auto& g = scenario.gps;
  const bbx::nav::LocalFrame truth_frame(g.origin_lat_deg, g.origin_lon_deg, g.origin_alt_m);
  double r2 = 0, p2 = 0, h2 = 0, s2 = 0, x2 = 0, sx2 = 0, nees = 0, t_first = -1, t_last = 0;
  std::size_t n = 0, inside = 0;
  for (std::size_t i = 0; i < est.size() && i < truth.size(); ++i) {
    const auto& t = truth[i];
    if (t.t_s < t_from_s) continue;
    const auto& e = est[i];
    const double dr = wrap180(e.roll_deg - t.roll_deg), dp = wrap180(e.pitch_deg - t.pitch_deg);
    const double dh = wrap180(e.heading_deg - t.heading_deg);
    const double ds = (e.velocity_ned_mps.norm() - t.velocity_ned_mps.norm()) * 3.6;
    const Eigen::Vector3d pos = truth_frame.ned_m(e.lat_deg, e.lon_deg, e.alt_m);
    const double dx = (pos - t.position_ned_m).head<2>().norm();
    r2 += dr * dr; p2 += dp * dp; h2 += dh * dh; s2 += ds * ds; x2 += dx * dx;
    sx2 += e.horizontal_position_sigma_m * e.horizontal_position_sigma_m;
    m.roll_max_deg = std::max(m.roll_max_deg, std::abs(dr));
    m.pitch_max_deg = std::max(m.pitch_max_deg, std::abs(dp));
    m.heading_max_deg = std::max(m.heading_max_deg, std::abs(dh));
    m.speed_max_kmh = std::max(m.speed_max_kmh, std::abs(ds));
    const Eigen::Quaterniond err = e.ned_from_body.conjugate() * t.ned_from_body;
    const Eigen::AngleAxisd aa(err);
    const Eigen::Vector3d v = aa.axis() * aa.angle();
    const double q = v.dot(e.attitude_cov_rad2.ldlt().solve(v));
    nees += q;
    for (int a = 0; a < 3; ++a) m.nees_axis[a] += v[a] * v[a] / e.attitude_cov_rad2(a, a);
    if (q <= 7.815) ++inside;
    if (t_first < 0) t_first = t.t_s;
    t_last = t.t_s;
    ++n;
  }
  const double k = static_cast<double>(std::max<std::size_t>(n, 1));
  m.roll_rms_deg = std::sqrt(r2 / k);
  m.pitch_rms_deg = std::sqrt(p2 / k);
  m.heading_rms_deg = std::sqrt(h2 / k);
  m.speed_rms_kmh = std::sqrt(s2 / k);
  m.position_rms_m = std::sqrt(x2 / k);
  m.position_sigma_rms_m = std::sqrt(sx2 / k);
  m.nees_mean = nees / k;
  for (double& a : m.nees_axis) a /= k;
  m.nees_inside_95 = static_cast<double>(inside) / k;
  m.window_s = t_first < 0 ? 0.0 : t_last - t_first;
  return m;
}

double chi2_quantile(double dof, double z) {
  const double c = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - c + z * std::sqrt(c), 3);
}

Metrics madgwick_tilt(const Drive& d, double t_from_s) {
  bbx::fusion::FuseParams p;
  p.mode = bbx::fusion::FusionMode::marg;
  p.init = bbx::fusion::InitMode::ecompass;
  p.alignment = bbx::fusion::Alignment::seed();
  const auto r = bbx::fusion::fuse(d.calibrated, p);
  // nwu_from_f -> ned_from_mpu (roll/pitch do not depend on the declination), then the body.
  const Eigen::Matrix3d ned_from_nwu = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Matrix3d f_from_mpu = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  const Eigen::Matrix3d mpu_from_body = d.scenario.body_from_mpu.transpose();
  Metrics m;
  double r2 = 0, p2 = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const auto& t = d.sim.truth[i];
    if (t.t_s < t_from_s) continue;
    const Eigen::Matrix3d R = ned_from_nwu * r.samples[i].nwu_from_f.toRotationMatrix() * f_from_mpu * mpu_from_body;
    const double roll = std::atan2(R(2, 1), R(2, 2)) * deg, pitch = -std::asin(std::clamp(R(2, 0), -1.0, 1.0)) * deg;
    const double dr = wrap180(roll - t.roll_deg), dp = wrap180(pitch - t.pitch_deg);
    r2 += dr * dr; p2 += dp * dp;
    m.roll_max_deg = std::max(m.roll_max_deg, std::abs(dr));
    m.pitch_max_deg = std::max(m.pitch_max_deg, std::abs(dp));
    ++n;
  }
  m.roll_rms_deg = std::sqrt(r2 / static_cast<double>(n));
  m.pitch_rms_deg = std::sqrt(p2 / static_cast<double>(n));
  return m;
}

double gps_position_rms_m(const Drive& d, double t_from_s) {
  const auto& g = d.scenario.gps;
  const bbx::nav::LocalFrame frame(g.origin_lat_deg, g.origin_lon_deg, g.origin_alt_m);
  double s2 = 0;
  std::size_t n = 0;
  for (const auto& f : d.gps) {
    const double te = f.t_fix_s;
    if (!f.valid || !f.lat_deg || te < t_from_s) continue;
    const auto k = static_cast<std::size_t>(std::llround(te / 0.01));
    if (k >= d.sim.truth.size()) continue;
    const Eigen::Vector3d p = frame.ned_m(*f.lat_deg, *f.lon_deg, 0.0);
    s2 += (p - d.sim.truth[k].position_ned_m).head<2>().squaredNorm();
    ++n;
  }
  return std::sqrt(s2 / static_cast<double>(std::max<std::size_t>(n, 1)));
}

std::string describe(const std::string& name, const Metrics& m) {
  return fmt::format("{}: roll {:.2f}/{:.2f} pitch {:.2f}/{:.2f} heading {:.2f}/{:.2f} deg (rms/max); "
                     "speed {:.3f}/{:.3f} km/h; pos {:.2f} m rms (sigma {:.2f}); NEES mean {:.2f} (axes {:.2f} {:.2f} {:.2f}), {:.1f} % <= chi2_95",
                     name, m.roll_rms_deg, m.roll_max_deg, m.pitch_rms_deg, m.pitch_max_deg,
                     m.heading_rms_deg, m.heading_max_deg, m.speed_rms_kmh, m.speed_max_kmh,
                     m.position_rms_m, m.position_sigma_rms_m, m.nees_mean, m.nees_axis[0], m.nees_axis[1], m.nees_axis[2], 100.0 * m.nees_inside_95);
}

}  // namespace navtest
