// The block-structured covariance step and the packed covariance storage (libs/nav/src/eskf.hpp)
// against the plain dense formulas, on random matrices.
#include <random>

#include <gtest/gtest.h>

#include "eskf.hpp"

namespace {

using bbx::nav::detail::Cov;
using bbx::nav::detail::Mat3;

Mat3 random3(std::mt19937& g) {
  std::normal_distribution<double> n(0.0, 1.0);
  Mat3 m;
  for (int i = 0; i < 9; ++i) m(i) = n(g);
  return m;
}

Cov random_spd(std::mt19937& g) {
  std::normal_distribution<double> n(0.0, 1.0);
  Cov a;
  for (Eigen::Index i = 0; i < a.size(); ++i) a(i) = n(g);
  const Cov s = a * a.transpose() + Cov::Identity();
  return 0.5 * (s + s.transpose());  // exactly symmetric
}

TEST(Transition, BlockProductsEqualDense) {
  std::mt19937 g(7);
  for (int trial = 0; trial < 20; ++trial) {
    bbx::nav::detail::Transition F;
    F.tt = random3(g); F.tbg = random3(g); F.tkz = random3(g); F.vkz = random3(g); F.pkz = random3(g);
    F.vt = random3(g); F.vbg = random3(g); F.vba = random3(g);
    F.pt = random3(g); F.pbg = random3(g); F.pba = random3(g);
    F.pv = 0.1 * (trial + 1);
    F.gps_decay = 1.0 - 0.01 * trial;
    const Cov D = F.dense();
    // The dense form has exactly the documented sparsity: identity where no block is stored.
    EXPECT_EQ((D.block<3, 3>(3, 3) - Mat3::Identity()).norm(), 0.0);
    EXPECT_EQ((D.block<3, 3>(6, 3) - Mat3::Identity() * F.pv).norm(), 0.0);
    EXPECT_EQ((D.block<6, 21>(9, 0) - Cov::Identity().block<6, 21>(9, 0)).norm(), 0.0);
    EXPECT_EQ((D.block<3, 21>(15, 0) - Cov::Identity().block<3, 21>(15, 0) * F.gps_decay).norm(), 0.0);
    EXPECT_EQ((D.block<3, 21>(18, 0) - Cov::Identity().block<3, 21>(18, 0)).norm(), 0.0);
    const double zeros = D.block(0, 3, 3, 6).norm() + D.block(0, 12, 3, 6).norm() + D.block(3, 15, 6, 3).norm() + D.block(3, 6, 3, 3).norm();
    EXPECT_EQ(zeros, 0.0);
    const Cov P = random_spd(g), Q = random_spd(g);
    const Cov M = random_spd(g) - Cov::Identity() * 3.0;  // not symmetric-positive: apply is general
    EXPECT_LE((F.apply(M) - D * M).norm(), 1e-12 * (D * M).norm());
    const Cov dense = D * P * D.transpose() + Q;
    EXPECT_LE((F.propagate(P, Q) - dense).norm(), 1e-12 * dense.norm());
  }
}

TEST(PackedCov, RoundTripOfSymmetricMatrix) {
  std::mt19937 g(11);
  const Cov P = random_spd(g);
  EXPECT_EQ((bbx::nav::detail::PackedCov(P).unpack() - P).norm(), 0.0);
}

}  // namespace
