// Sensor time and white noise taken from the data (docs/nav.md "Sensor time", "Noise from the
// data"): the gyro and accelerometer read at t + their low-pass group delay, and their noise
// densities measured on the dump's rests.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "setup.hpp"

namespace bbx::nav::detail {
namespace {

// series(t_i + d) by linear interpolation between samples (held at the last sample).
void lead(std::vector<Vec3>& series, const std::vector<double>& t, double d) {
  if (d <= 0.0) return;
  const std::vector<Vec3> in = series;
  std::size_t j = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double ti = t[i] + d;
    while (j + 1 < t.size() && t[j + 1] <= ti) ++j;
    if (j + 1 >= t.size()) { series[i] = in.back(); continue; }
    const double w = (ti - t[j]) / (t[j + 1] - t[j]);
    series[i] = (1.0 - w) * in[j] + w * in[j + 1];
  }
}

}  // namespace

void compensate_filter_delay(Prepared& p, const ImuFilterDelay& delay) {
  lead(p.gyro, p.t_s, delay.gyro_s);
  lead(p.accel, p.t_s, delay.accel_s);
}

// Allan variance at tau = one block (IEEE Std 952-1997 annex C; El-Sheimy et al. 2008): for white
// noise of density N, sigma^2(tau) = N^2 / tau = half the expected squared difference of
// consecutive block means. Taken from the median of those squared differences (per axis, pooled;
// median of chi2(1) = 0.4549): the onset of a slow start passes the rest tests for a block or two,
// and its jerk would dominate a mean. Blocks count as rest when no sample is a pulse, every sample's rate
// lies within rest_gyro_rads of the block mean (the bias is not known yet), |f| is steady
// (rest_accel_std_mps2), the block mean rate is within rest_gyro_rads of the previous block's,
// and no GPS epoch within 1 s reports more than rest_max_speed_mps.
std::string measure_noise(Prepared& p, const NavParams& prm) {
  p.gyro_noise_rads_rthz = prm.gyro_noise_rads_rthz;
  p.accel_noise_mps2_rthz = prm.accel_noise_mps2_rthz;
  if (!prm.noise_from_rests) return "parameters (noise_from_rests off)";
  const auto bs = static_cast<std::size_t>(prm.block_samples);
  const std::size_t n = p.t_s.size();
  const double tau = static_cast<double>(bs) * (p.t_s.back() - p.t_s.front()) / static_cast<double>(n - 1);
  std::vector<double> d2_g, d2_a;
  std::size_t pairs = 0;
  bool have_prev = false;
  Vec3 prev_g = Vec3::Zero(), prev_a = Vec3::Zero();
  for (std::size_t first = 0; first + bs <= n; first += bs) {
    const std::size_t last = first + bs - 1;
    Vec3 mg = Vec3::Zero(), ma = Vec3::Zero();
    double s1 = 0.0, s2 = 0.0;
    bool quiet = true;
    for (std::size_t i = first; i <= last && quiet; ++i) {
      quiet = p.pulse[i] == 0 && p.gps_moving[i] == 0;
      mg += p.gyro[i];
      ma += p.accel[i];
      const double f = p.accel[i].norm();
      s1 += f;
      s2 += f * f;
    }
    const double k = static_cast<double>(bs);
    mg /= k;
    ma /= k;
    if (quiet) {
      for (std::size_t i = first; i <= last && quiet; ++i) quiet = (p.gyro[i] - mg).norm() <= prm.rest_gyro_rads;
      quiet = quiet && std::sqrt(std::max(0.0, s2 / k - (s1 / k) * (s1 / k))) <= prm.rest_accel_std_mps2;
    }
    if (quiet && have_prev && (mg - prev_g).norm() <= prm.rest_gyro_rads) {
      for (int a = 0; a < 3; ++a) {
        d2_g.push_back((mg - prev_g)[a] * (mg - prev_g)[a]);
        d2_a.push_back((ma - prev_a)[a] * (ma - prev_a)[a]);
      }
      ++pairs;
    }
    have_prev = quiet;
    prev_g = mg;
    prev_a = ma;
  }
  if (pairs == 0 || static_cast<double>(pairs + 1) * tau < prm.noise_min_rest_s)
    return fmt::format("parameters (rests too short: {:.1f} s, need {:.1f} s)", pairs > 0 ? static_cast<double>(pairs + 1) * tau : 0.0,
                       prm.noise_min_rest_s);
  // sigma^2(tau) = median(d^2) / (2 x 0.4549); N = sigma(tau) sqrt(tau). Floors: the smallest
  // values validate() accepts (a quantised, noiseless record gives zero).
  const auto allan_density = [tau](std::vector<double>& d2, double floor) {
    const auto mid = d2.begin() + static_cast<std::ptrdiff_t>(d2.size() / 2);
    std::nth_element(d2.begin(), mid, d2.end());
    return std::max(floor, std::sqrt(*mid / (2.0 * 0.45494) * tau));
  };
  p.gyro_noise_rads_rthz = allan_density(d2_g, 1e-6);
  p.accel_noise_mps2_rthz = allan_density(d2_a, 1e-5);
  return fmt::format("rests ({:.1f} s, Allan deviation at {:.2f} s)", static_cast<double>(pairs + 1) * tau, tau);
}

}  // namespace bbx::nav::detail
