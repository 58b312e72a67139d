// Magnetometer fits on 10k points (issue 4, acceptance 6: full ellipsoid fit <= 5 ms).
// Data: Fibonacci-sphere directions, 23.1 uT field, the sim's default-like soft/hard iron,
// 0.3 uT white noise (seed 1).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include <bbx/calib/accel_fit.hpp>
#include <bbx/calib/mag_fit.hpp>

namespace {

std::vector<Eigen::Vector3d> points(int n) {
  Eigen::Matrix3d W;
  W << 0.9596, 0.020, -0.015, 0.020, 1.0911, 0.010, -0.015, 0.010, 0.9494;
  const Eigen::Vector3d V(14.57, 17.14, -38.37);
  std::mt19937 rng(1);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<Eigen::Vector3d> out;
  const double golden = 3.14159265358979323846 * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d u(r * std::cos(golden * i), r * std::sin(golden * i), z);
    out.push_back(W * (23.1 * u) + V + 0.3 * Eigen::Vector3d(n01(rng), n01(rng), n01(rng)));
  }
  return out;
}

void BM_MagEllipsoidSym10k(benchmark::State& state) {
  const auto p = points(10000);
  for (auto _ : state) {
    auto r = bbx::calib::fit_mag_ellipsoid(p, "sym");
    benchmark::DoNotOptimize(r.field_uT);
  }
}
BENCHMARK(BM_MagEllipsoidSym10k)->Unit(benchmark::kMillisecond);

void BM_MagEllipsoidSym10kHuber(benchmark::State& state) {
  const auto p = points(10000);
  bbx::calib::MagFitParams params;
  params.robust_loss = "huber";
  for (auto _ : state) {
    auto r = bbx::calib::fit_mag_ellipsoid(p, "sym", params);
    benchmark::DoNotOptimize(r.field_uT);
  }
}
BENCHMARK(BM_MagEllipsoidSym10kHuber)->Unit(benchmark::kMillisecond);

void BM_MagEllipsoidAuto10k(benchmark::State& state) {
  const auto p = points(10000);
  for (auto _ : state) {
    auto r = bbx::calib::fit_mag_ellipsoid(p, "auto");
    benchmark::DoNotOptimize(r.field_uT);
  }
}
BENCHMARK(BM_MagEllipsoidAuto10k)->Unit(benchmark::kMillisecond);

void BM_MagLq10k(benchmark::State& state) {
  const auto p = points(10000);
  for (auto _ : state) {
    auto r = bbx::calib::fit_mag_lq(p);
    benchmark::DoNotOptimize(r.field_uT);
  }
}
BENCHMARK(BM_MagLq10k)->Unit(benchmark::kMillisecond);

void BM_MagMinMax10k(benchmark::State& state) {
  const auto p = points(10000);
  for (auto _ : state) {
    auto r = bbx::calib::fit_mag_minmax(std::span<const Eigen::Vector3d>(p));
    benchmark::DoNotOptimize(r.field_uT);
  }
}
BENCHMARK(BM_MagMinMax10k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
