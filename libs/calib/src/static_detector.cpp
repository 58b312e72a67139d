#include <bbx/calib/static_detector.hpp>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace bbx::calib {

std::vector<std::string> StaticDetectorParams::validate() const {
  std::vector<std::string> errors;
  if (half_window_samples < 2) errors.emplace_back("half_window_samples must be >= 2");
  if (!(threshold_factor > 1.0)) errors.emplace_back("threshold_factor must be > 1");
  if (!(gyro_variance_floor_rads2 >= 0.0)) errors.emplace_back("gyro_variance_floor_rads2 < 0");
  if (!(accel_variance_floor_mps4 >= 0.0)) errors.emplace_back("accel_variance_floor_mps4 < 0");
  if (min_interval_samples < 2) errors.emplace_back("min_interval_samples must be >= 2");
  return errors;
}

namespace {

// Moving variance (sum over axes) over the window [i-h, i+h] clipped to the data, from running
// sums; O(n). Means are subtracted per window, so a constant offset has no variance.
std::vector<double> moving_variance(std::span<const Eigen::Vector3d> x, std::size_t h) {
  const std::size_t n = x.size();
  std::vector<Eigen::Vector3d> s1(n + 1, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> s2(n + 1, Eigen::Vector3d::Zero());
  // Subtract the first sample to limit cancellation in the running sums.
  const Eigen::Vector3d ref = n > 0 ? x[0] : Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = x[i] - ref;
    s1[i + 1] = s1[i] + d;
    s2[i + 1] = s2[i] + d.cwiseProduct(d);
  }
  std::vector<double> v(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i >= h ? i - h : 0;
    const std::size_t hi = std::min(n, i + h + 1);
    const double m = static_cast<double>(hi - lo);
    const Eigen::Vector3d mean = (s1[hi] - s1[lo]) / m;
    const Eigen::Vector3d var = (s2[hi] - s2[lo]) / m - mean.cwiseProduct(mean);
    v[i] = std::max(0.0, var.sum());
  }
  return v;
}

}  // namespace

StaticDetection detect_static_intervals(std::span<const Eigen::Vector3d> gyro_rads,
                                        std::span<const Eigen::Vector3d> accel_mps2,
                                        const StaticDetectorParams& params) {
  if (const auto errors = params.validate(); !errors.empty()) {
    throw std::invalid_argument("StaticDetectorParams: " + errors.front());
  }
  if (gyro_rads.size() != accel_mps2.size()) {
    throw std::invalid_argument("detect_static_intervals: gyro and accel lengths differ");
  }
  StaticDetection out;
  const std::size_t n = gyro_rads.size();
  out.is_static.assign(n, false);
  if (n == 0) return out;

  const std::vector<double> vg = moving_variance(gyro_rads, params.half_window_samples);
  const std::vector<double> va = moving_variance(accel_mps2, params.half_window_samples);
  // The quietest window is searched among windows of full width only (edge windows are short
  // and their variance estimate is biased low).
  const std::size_t h = params.half_window_samples;
  double qg = std::numeric_limits<double>::infinity();
  double qa = std::numeric_limits<double>::infinity();
  if (n >= 2 * h + 1) {
    for (std::size_t i = h; i + h < n; ++i) {
      qg = std::min(qg, vg[i]);
      qa = std::min(qa, va[i]);
    }
  } else {
    qg = *std::min_element(vg.begin(), vg.end());
    qa = *std::min_element(va.begin(), va.end());
  }
  out.quiet_gyro_variance_rads2 = qg;
  out.quiet_accel_variance_mps4 = qa;
  out.gyro_threshold_rads2 = std::max(params.threshold_factor * qg, params.gyro_variance_floor_rads2);
  out.accel_threshold_mps4 =
      std::max(params.threshold_factor * qa, params.accel_variance_floor_mps4);

  for (std::size_t i = 0; i < n; ++i) {
    out.is_static[i] = vg[i] <= out.gyro_threshold_rads2 && va[i] <= out.accel_threshold_mps4;
    if (!out.is_static[i]) ++out.moving_samples;
  }

  std::size_t i = 0;
  while (i < n) {
    if (!out.is_static[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && out.is_static[j]) ++j;
    // Trim only at ends that border motion, not at the capture's own ends.
    const std::size_t b = i == 0 ? i : i + params.trim_samples;
    const std::size_t e = j == n ? j : (j > params.trim_samples ? j - params.trim_samples : 0);
    if (e > b && e - b >= params.min_interval_samples) {
      StaticInterval iv;
      iv.begin = b;
      iv.end = e;
      for (std::size_t k = b; k < e; ++k) {
        iv.accel_mean_mps2 += accel_mps2[k];
        iv.gyro_mean_rads += gyro_rads[k];
      }
      iv.accel_mean_mps2 /= static_cast<double>(e - b);
      iv.gyro_mean_rads /= static_cast<double>(e - b);
      out.intervals.push_back(iv);
    }
    i = j;
  }
  return out;
}

}  // namespace bbx::calib
