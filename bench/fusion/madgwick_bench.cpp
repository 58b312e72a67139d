// ns per sample of the Madgwick IMU and MARG updates (issue 5, acceptance 5; goal <= 70 ns for
// MARG). Inputs are 4096 pre-generated, realistic samples (fixed seed) cycled, so the loop
// measures the update, not the input generation. items_per_second = samples per second.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include <bbx/fusion/fuse.hpp>
#include <bbx/fusion/madgwick.hpp>

namespace {

struct Inputs {
  std::vector<Eigen::Vector3d> gyro, accel, mag;
};

const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs r;
    std::mt19937_64 rng(42);
    std::normal_distribution<double> n01(0.0, 1.0);
    for (int k = 0; k < 4096; ++k) {
      r.gyro.emplace_back(0.5 * n01(rng), 0.5 * n01(rng), 0.5 * n01(rng));
      r.accel.emplace_back(n01(rng), n01(rng), 9.8 + n01(rng));
      r.mag.emplace_back(18.0 + n01(rng), n01(rng), -14.0 + n01(rng));
    }
    return r;
  }();
  return in;
}

void BM_MadgwickImuUpdate(benchmark::State& state) {
  const Inputs& in = inputs();
  bbx::fusion::Madgwick filter(bbx::fusion::MadgwickParams{}, 0.01);
  std::size_t k = 0;
  for (auto _ : state) {
    filter.update_imu(in.gyro[k], in.accel[k]);
    k = (k + 1) & 4095;
    benchmark::DoNotOptimize(filter.state());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MadgwickImuUpdate);

void BM_MadgwickMargUpdate(benchmark::State& state) {
  const Inputs& in = inputs();
  bbx::fusion::Madgwick filter(bbx::fusion::MadgwickParams{}, 0.01);
  std::size_t k = 0;
  for (auto _ : state) {
    filter.update_marg(in.gyro[k], in.accel[k], in.mag[k]);
    k = (k + 1) & 4095;
    benchmark::DoNotOptimize(filter.state());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MadgwickMargUpdate);

// The whole library path per sample (alignment, update, Euler, output vector) on 100k samples.
void BM_FuseMarg100k(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<bbx::imu::ImuSample> samples(100000);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    samples[k].index = static_cast<std::uint32_t>(k);
    samples[k].t_s = static_cast<double>(k) * 0.01;
    samples[k].gyro_rads = in.gyro[k & 4095];
    samples[k].accel_mps2 = in.accel[k & 4095];
    samples[k].mag_uT = in.mag[k & 4095];
  }
  bbx::fusion::FuseParams p;
  p.sample_period_s = 0.01;
  for (auto _ : state) benchmark::DoNotOptimize(bbx::fusion::fuse(samples, p));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples.size()));
}
BENCHMARK(BM_FuseMarg100k)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
