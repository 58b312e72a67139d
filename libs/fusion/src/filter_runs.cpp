#include <bbx/fusion/filter_runs.hpp>

#include <stdexcept>

namespace bbx::fusion {
namespace {

void check_sizes(const AlignedInputs& in) {
  if (in.accel_mps2.size() != in.gyro_rads.size() ||
      (!in.mag_uT.empty() && in.mag_uT.size() != in.gyro_rads.size()))
    throw std::invalid_argument("filter run: gyro, accel and mag must have the same length");
}

const Eigen::Vector3d& mag_at(const AlignedInputs& in, std::size_t k) {
  static const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  return in.mag_uT.empty() ? zero : in.mag_uT[k];
}

// Runs the bbx filter over samples [0, n) forward or backward (time reversed: the gyro's sign
// flips, so does the bias it carries), storing into out if given.
BbxAhrsState bbx_pass(const AlignedInputs& in, const BbxAhrsParams& params, double dt,
                      const BbxAhrsState& start, bool backward, Orientations* out) {
  BbxAhrs filter(params, dt, start);
  const std::size_t n = in.gyro_rads.size();
  const bool marg = !in.mag_uT.empty();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = backward ? n - 1 - i : i;
    const Eigen::Vector3d gyro = backward ? Eigen::Vector3d(-in.gyro_rads[k]) : in.gyro_rads[k];
    filter.update(gyro, in.accel_mps2[k], mag_at(in, k), marg);
    if (out) (*out)[k] = filter.state().nwu_from_f;
  }
  return filter.state();
}

// The state to start the opposite direction from: same attitude, bias and field reference.
BbxAhrsState reversed(BbxAhrsState s) {
  s.gyro_bias_rads = -s.gyro_bias_rads;
  s.still_s = 0.0;
  s.rest_mag_s = 0.0;
  return s;
}

BbxAhrsState start_state(const std::optional<Eigen::Quaterniond>& initial) {
  BbxAhrsState s;
  if (initial) {
    s.nwu_from_f = *initial;
    s.initialised = true;
  }
  return s;
}

}  // namespace

Orientations run_madgwick(const AlignedInputs& in, const MadgwickParams& params, double dt,
                          const Eigen::Quaterniond& initial) {
  check_sizes(in);
  Madgwick filter(params, dt, MadgwickState{initial});
  Orientations out(in.gyro_rads.size());
  const bool marg = !in.mag_uT.empty();
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (marg)
      filter.update_marg(in.gyro_rads[k], in.accel_mps2[k], in.mag_uT[k]);
    else
      filter.update_imu(in.gyro_rads[k], in.accel_mps2[k]);
    out[k] = filter.state().nwu_from_f;
  }
  return out;
}

Orientations run_mahony(const AlignedInputs& in, const MahonyParams& params, double dt,
                        const Eigen::Quaterniond& initial) {
  check_sizes(in);
  Mahony filter(params, dt, MahonyState{initial, Eigen::Vector3d::Zero()});
  Orientations out(in.gyro_rads.size());
  const bool marg = !in.mag_uT.empty();
  for (std::size_t k = 0; k < out.size(); ++k) {
    filter.update(in.gyro_rads[k], in.accel_mps2[k], mag_at(in, k), marg);
    out[k] = filter.state().nwu_from_f;
  }
  return out;
}

Orientations run_bbx(const AlignedInputs& in, const BbxAhrsParams& params, double dt,
                     const std::optional<Eigen::Quaterniond>& initial) {
  check_sizes(in);
  Orientations out(in.gyro_rads.size());
  bbx_pass(in, params, dt, start_state(initial), false, &out);
  return out;
}

Orientations run_bbx_offline(const AlignedInputs& in, const BbxAhrsParams& params, double dt,
                             const std::optional<Eigen::Quaterniond>& initial) {
  check_sizes(in);
  const std::size_t n = in.gyro_rads.size();
  Orientations backward(n), forward(n);
  const BbxAhrsState end = bbx_pass(in, params, dt, start_state(initial), false, nullptr);
  const BbxAhrsState begin = bbx_pass(in, params, dt, reversed(end), true, &backward);
  bbx_pass(in, params, dt, reversed(begin), false, &forward);
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::Vector4d b = backward[k].coeffs(), f = forward[k].coeffs();
    if (b.dot(f) < 0.0) b = -b;  // same hemisphere before averaging
    const Eigen::Vector4d m = (b + f).normalized();
    forward[k].coeffs() = m;  // Eigen's coefficient order on both sides: no reordering
  }
  return forward;
}

}  // namespace bbx::fusion
