#include <bbx/fusion/fuse.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace bbx::fusion {

std::vector<std::string> FuseParams::validate() const {
  std::vector<std::string> reasons = madgwick.validate();
  for (auto& r : alignment.validate()) reasons.push_back("alignment: " + r);
  if (init == InitMode::ecompass && !resume_from)
    for (auto& r : ecompass.validate()) reasons.push_back(r);
  if (sample_period_s && (!std::isfinite(*sample_period_s) || *sample_period_s <= 0.0 ||
                          *sample_period_s > 10.0))
    reasons.push_back(fmt::format("sample_period_s = {}: must be in (0, 10] s", *sample_period_s));
  if (init == InitMode::ecompass && mode == FusionMode::imu && !resume_from)
    reasons.push_back("init ecompass needs the magnetometer: use it with the MARG mode");
  if (resume_from && (!resume_from->nwu_from_f.coeffs().allFinite() ||
                      std::abs(resume_from->nwu_from_f.norm() - 1.0) > 1e-6))
    reasons.push_back("resume_from: quaternion is not finite or not of unit norm (1e-6)");
  return reasons;
}

FusionResult fuse(std::span<const imu::ImuSample> samples, const FuseParams& params) {
  FusionResult result;
  result.samples.reserve(samples.size());
  auto streamed = fuse(samples, params, [&result](const OrientationSample& s) {
    result.samples.push_back(s);
  });
  streamed.samples = std::move(result.samples);
  return streamed;
}

FusionResult fuse(std::span<const imu::ImuSample> samples, const FuseParams& params,
                  const OrientationSink& sink) {
  if (const auto reasons = params.validate(); !reasons.empty()) {
    std::string text = "invalid fusion parameters:";
    for (const auto& r : reasons) text += " " + r + ";";
    throw std::invalid_argument(text);
  }
  const bool marg = params.mode == FusionMode::marg;
  const std::size_t n = samples.size();

  for (std::size_t k = 0; k < n; ++k) {
    const auto& s = samples[k];
    if (!s.accel_mps2.allFinite() || !s.gyro_rads.allFinite() || (marg && !s.mag_uT.allFinite()) ||
        !std::isfinite(s.t_s))
      throw std::invalid_argument(fmt::format(
          "non-finite value in sample {} (index {}, line {})", k, s.index, s.line));
  }
  // Alignment: the only place axes are remapped (docs/conventions.md).
  const Eigen::Matrix3d& f_from_mpu = params.alignment.f_from_mpu;
  const Eigen::Matrix3d& f_from_mag = params.alignment.f_from_mag;

  FusionResult result;
  if (params.sample_period_s) {
    result.sample_period_s = *params.sample_period_s;
  } else {
    std::vector<double> t_s(n);
    for (std::size_t k = 0; k < n; ++k) t_s[k] = samples[k].t_s;
    result.period_estimate = estimate_sample_period(t_s);
    result.sample_period_s = result.period_estimate->sample_period_s;
  }

  MadgwickState initial;
  if (params.resume_from) {
    initial = *params.resume_from;  // used as is: renormalising would break bit-exact chunking
  } else if (params.init == InitMode::ecompass) {
    const double window = std::round(params.ecompass.window_s / result.sample_period_s);
    const std::size_t m = std::min(n, static_cast<std::size_t>(std::max(1.0, window)));
    std::vector<Eigen::Vector3d> accel(m), gyro(m), mag(m);
    for (std::size_t k = 0; k < m; ++k) {
      accel[k] = f_from_mpu * samples[k].accel_mps2;
      gyro[k] = f_from_mpu * samples[k].gyro_rads;
      mag[k] = f_from_mag * samples[k].mag_uT;
    }
    result.ecompass = ecompass_init(accel, gyro, mag, params.ecompass);
    initial.nwu_from_f = result.ecompass->nwu_from_f;
  }
  result.initial_state = initial;

  Madgwick filter(params.madgwick, result.sample_period_s, initial);
  OrientationSample out;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& s = samples[k];
    const Eigen::Vector3d accel = f_from_mpu * s.accel_mps2;
    const Eigen::Vector3d gyro = f_from_mpu * s.gyro_rads;
    const UpdateOutcome outcome = marg ? filter.update_marg(gyro, accel, f_from_mag * s.mag_uT)
                                       : filter.update_imu(gyro, accel);
    if (outcome == UpdateOutcome::skipped_zero_accel) ++result.skipped_zero_accel;
    if (outcome == UpdateOutcome::skipped_zero_mag) ++result.skipped_zero_mag;
    out.index = s.index;
    out.t_s = s.t_s;
    out.nwu_from_f = filter.state().nwu_from_f;
    out.euler = euler_zyx_deg(out.nwu_from_f);
    out.outcome = outcome;
    sink(out);
  }
  result.final_state = filter.state();
  return result;
}

}  // namespace bbx::fusion
