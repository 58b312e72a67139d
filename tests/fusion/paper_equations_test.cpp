// Acceptance 1: the first steps of both filters, computed here independently from Madgwick's
// 2010 report, agree with bbx::fusion::Madgwick to 1e-12.
// Independence: the test writes the report's objective functions (Madgwick2010 (25), Madgwick2010
// (29)) itself and gets
// their Jacobians by forward-mode automatic differentiation (exact to rounding) instead of
// using a hand expansion, so a wrong term in the library's expanded Madgwick2010 (26),
// Madgwick2010 (30) -- or the C
// version's missing factor 2 in the field terms -- would show up. Quaternion products are
// written out from thesis 2.33.
#include <array>
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <bbx/fusion/madgwick.hpp>

namespace {

using Ad = Eigen::AutoDiffScalar<Eigen::Vector4d>;

template <typename T>
using Quat = std::array<T, 4>;  // w, x, y, z

// Hamilton product, thesis 2.33 / Madgwick2010 (3) (written out independently of the library).
template <typename T>
Quat<T> mul(const Quat<T>& a, const Quat<T>& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
template <typename T>
Quat<T> conj(const Quat<T>& q) {
  return {q[0], -q[1], -q[2], -q[3]};
}

// Madgwick2010 (25) (gravity, E g = [0 0 0 1]) and Madgwick2010 (29) (field,
// E b = [0 bx 0 bz]) as printed,
// in the report's 1-based q1..q4 = w, x, y, z. They are Madgwick2010 (24) (q* (x) d (x) q - s)
// simplified
// with |q| = 1; the test checks that equivalence separately below.
template <typename T>
std::array<T, 3> f_g(const Quat<T>& q, const Eigen::Vector3d& a) {
  const T &q1 = q[0], &q2 = q[1], &q3 = q[2], &q4 = q[3];
  return {T(2.0 * (q2 * q4 - q1 * q3) - a[0]), T(2.0 * (q1 * q2 + q3 * q4) - a[1]),
          T(2.0 * (0.5 - q2 * q2 - q3 * q3) - a[2])};
}
template <typename T>
std::array<T, 3> f_b(const Quat<T>& q, double bx, double bz, const Eigen::Vector3d& m) {
  const T &q1 = q[0], &q2 = q[1], &q3 = q[2], &q4 = q[3];
  return {T(2.0 * bx * (0.5 - q3 * q3 - q4 * q4) + 2.0 * bz * (q2 * q4 - q1 * q3) - m[0]),
          T(2.0 * bx * (q2 * q3 - q1 * q4) + 2.0 * bz * (q1 * q2 + q3 * q4) - m[1]),
          T(2.0 * bx * (q1 * q3 + q2 * q4) + 2.0 * bz * (0.5 - q2 * q2 - q3 * q3) - m[2])};
}

// Value and Jacobian (Madgwick2010 (26), Madgwick2010 (30), here by forward-mode autodiff instead
// of the printed
// expansion) of an objective. The reference b is held constant, as in the report.
template <typename F>
void value_and_jacobian(const Eigen::Vector4d& q, F&& fn, Eigen::Vector3d& f,
                        Eigen::Matrix<double, 3, 4>& j) {
  Quat<Ad> qa;
  for (int i = 0; i < 4; ++i) qa[static_cast<std::size_t>(i)] = Ad(q[i], 4, i);
  const std::array<Ad, 3> r = fn(qa);
  for (int i = 0; i < 3; ++i) {
    f[i] = r[static_cast<std::size_t>(i)].value();
    j.row(i) = r[static_cast<std::size_t>(i)].derivatives().transpose();
  }
}

Eigen::Vector4d reference_step(const Eigen::Vector4d& q, const Eigen::Vector3d& gyro_rads,
                               const Eigen::Vector3d& accel, const Eigen::Vector3d* mag,
                               double beta, double dt_s) {
  const Eigen::Vector3d a = accel / accel.norm();  // Madgwick2010 (25) uses normalised measurements
  Eigen::Vector3d fg;
  Eigen::Matrix<double, 3, 4> jg;
  value_and_jacobian(q, [&a](const Quat<Ad>& qa) { return f_g(qa, a); }, fg, jg);
  Eigen::Vector4d grad = jg.transpose() * fg;  // Madgwick2010 (20)
  if (mag != nullptr) {
    const Eigen::Vector3d m = *mag / mag->norm();
    const Quat<double> qq{q[0], q[1], q[2], q[3]};
    const Quat<double> h = mul(mul(qq, Quat<double>{0.0, m[0], m[1], m[2]}), conj(qq));  // Madgwick2010 (45)
    const double bx = std::sqrt(h[1] * h[1] + h[2] * h[2]), bz = h[3];                  // Madgwick2010 (46)
    Eigen::Vector3d fb;
    Eigen::Matrix<double, 3, 4> jb;
    value_and_jacobian(q, [&](const Quat<Ad>& qa) { return f_b(qa, bx, bz, m); }, fb, jb);
    grad += jb.transpose() * fb;  // Madgwick2010 (34): J_gb^T f_gb = J_g^T f_g + J_b^T f_b
  }
  const Quat<double> qq{q[0], q[1], q[2], q[3]};
  const Quat<double> qw = mul(qq, Quat<double>{0.0, gyro_rads[0], gyro_rads[1], gyro_rads[2]});
  const Eigen::Vector4d q_dot = 0.5 * Eigen::Vector4d(qw[0], qw[1], qw[2], qw[3]) -
                                beta * grad / grad.norm();  // Madgwick2010 (12), Madgwick2010 (43)
  const Eigen::Vector4d q_next = q + q_dot * dt_s;          // Madgwick2010 (42)
  return q_next / q_next.norm();
}

Eigen::Vector4d wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

struct Case {
  const char* name;
  Eigen::Vector4d q0;  // initial w, x, y, z
  double beta;
  double dt_s;
};

class PaperEquations : public ::testing::TestWithParam<Case> {};

TEST_P(PaperEquations, FirstStepsAgreeTo1e12) {
  const Case& c = GetParam();
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> n01(0.0, 1.0);
  const Eigen::Vector4d q0 = c.q0.normalized();
  bbx::fusion::MadgwickParams params;
  params.beta = c.beta;
  const bbx::fusion::MadgwickState init{Eigen::Quaterniond(q0[0], q0[1], q0[2], q0[3])};
  bbx::fusion::Madgwick imu(params, c.dt_s, init), marg(params, c.dt_s, init);
  Eigen::Vector4d ref_imu = q0, ref_marg = q0;
  for (int step = 0; step < 25; ++step) {
    const Eigen::Vector3d gyro(0.3 * n01(rng), 0.3 * n01(rng), 0.3 * n01(rng));
    const Eigen::Vector3d accel(2.0 * n01(rng), 2.0 * n01(rng), 9.8 + 2.0 * n01(rng));
    const Eigen::Vector3d mag(20.0 + 3.0 * n01(rng), 3.0 * n01(rng), -15.0 + 3.0 * n01(rng));
    ref_imu = reference_step(ref_imu, gyro, accel, nullptr, c.beta, c.dt_s);
    ref_marg = reference_step(ref_marg, gyro, accel, &mag, c.beta, c.dt_s);
    ASSERT_EQ(imu.update_imu(gyro, accel), bbx::fusion::UpdateOutcome::updated);
    ASSERT_EQ(marg.update_marg(gyro, accel, mag), bbx::fusion::UpdateOutcome::updated);
    const Eigen::Vector4d lib_imu = wxyz(imu.state().nwu_from_f);
    const Eigen::Vector4d lib_marg = wxyz(marg.state().nwu_from_f);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(lib_imu[i], ref_imu[i], 1e-12) << c.name << " IMU step " << step << " q" << i;
      EXPECT_NEAR(lib_marg[i], ref_marg[i], 1e-12) << c.name << " MARG step " << step << " q" << i;
    }
  }
  // The filter must actually have moved away from the start (guards against a no-op).
  EXPECT_GT((ref_marg - q0).norm(), 1e-3);
}

// Madgwick2010 (25), Madgwick2010 (29) are Madgwick2010 (24) simplified with |q| = 1: check that
// on unit quaternions.
TEST(PaperEquations, SimplifiedObjectivesEqualQuaternionForm) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    Eigen::Vector4d v(n01(rng), n01(rng), n01(rng), n01(rng));
    v.normalize();
    const Quat<double> q{v[0], v[1], v[2], v[3]};
    const double bx = std::abs(n01(rng)), bz = n01(rng);
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    const auto g = mul(mul(conj(q), Quat<double>{0, 0, 0, 1}), q);
    const auto b = mul(mul(conj(q), Quat<double>{0, bx, 0, bz}), q);
    const auto fg = f_g(q, zero);
    const auto fb = f_b(q, bx, bz, zero);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(fg[i], g[i + 1], 1e-14);
      EXPECT_NEAR(fb[i], b[i + 1], 1e-14);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Madgwick2010, PaperEquations,
    ::testing::Values(Case{"identity_beta0.1_100Hz", {1, 0, 0, 0}, 0.1, 0.01},
                      Case{"tilted_beta0.1_100Hz", {0.8, 0.3, -0.4, 0.33}, 0.1, 0.01},
                      Case{"tilted_beta2_50Hz", {0.2, -0.7, 0.5, 0.45}, 2.0, 0.02}),
    [](const auto& param_info) {
      std::string s = param_info.param.name;
      for (auto& ch : s)
        if (ch == '.') ch = '_';
      return s;
    });

}  // namespace
