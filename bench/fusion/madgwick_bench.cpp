// ns per sample of the Madgwick IMU and MARG updates (issue 5, acceptance 5; goal <= 70 ns for
// MARG). Inputs are 4096 pre-generated, realistic samples (fixed seed) cycled, so the loop
// measures the update, not the input generation. items_per_second = samples per second.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include <bbx/fusion/fuse.hpp>
#include <bbx/fusion/bbx_ahrs.hpp>
#include <bbx/fusion/madgwick.hpp>
#include <bbx/fusion/mahony.hpp>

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

// Times one update per iteration, cycling through the 4096 inputs.
template <class Filter, class Step>
void cycle(benchmark::State& state, const Inputs& in, Filter& filter, Step step) {
  std::size_t k = 0;
  for (auto _ : state) {
    step(filter, in.gyro[k], in.accel[k], in.mag[k]);
    k = (k + 1) & 4095;
    benchmark::DoNotOptimize(filter.state());
  }
  state.SetItemsProcessed(state.iterations());
}

const auto madgwick_marg = [](auto& f, const auto& g, const auto& a, const auto& m) { f.update_marg(g, a, m); };
const auto bbx_or_mahony = [](auto& f, const auto& g, const auto& a, const auto& m) { f.update(g, a, m, true); };

void BM_MadgwickImuUpdate(benchmark::State& state) {
  bbx::fusion::Madgwick filter(bbx::fusion::MadgwickParams{}, 0.01);
  cycle(state, inputs(), filter, [](auto& f, const auto& g, const auto& a, const auto&) { f.update_imu(g, a); });
}
BENCHMARK(BM_MadgwickImuUpdate);

void BM_MadgwickMargUpdate(benchmark::State& state) {
  bbx::fusion::Madgwick filter(bbx::fusion::MadgwickParams{}, 0.01);
  cycle(state, inputs(), filter, madgwick_marg);
}
BENCHMARK(BM_MadgwickMargUpdate);

// Issue 13, acceptance 3: the bbx filter's update (9-axis), goal <= 2x BM_MadgwickMargUpdate.
void BM_BbxMargUpdate(benchmark::State& state) {
  bbx::fusion::BbxAhrs filter(bbx::fusion::BbxAhrsParams{}, 0.01);
  cycle(state, inputs(), filter, bbx_or_mahony);
}
BENCHMARK(BM_BbxMargUpdate);

// Consistent inputs (no noise): a device tilted 20 deg turning about the vertical once per 4096
// samples (8.8 deg/s, so the cycle is seamless), gravity and a 66 deg dip field. The filters
// converge, so bbx takes its usual path (small heading error, small-angle tilt step) rather
// than the saturated one the random inputs above drive it into.
const Inputs& turning_inputs() {
  static const Inputs in = [] {
    Inputs r;
    const double dt = 0.01, rate = 2.0 * 3.14159265358979323846 / (4096 * dt);
    const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.35, Eigen::Vector3d(1.0, 1.0, 0.0).normalized()));
    for (int k = 0; k < 4096; ++k) {
      const Eigen::Quaterniond q = Eigen::AngleAxisd(rate * dt * k, Eigen::Vector3d::UnitZ()) * tilt;
      r.gyro.push_back(q.conjugate() * Eigen::Vector3d(0.0, 0.0, rate));
      r.accel.push_back(q.conjugate() * Eigen::Vector3d(0.0, 0.0, 9.81));
      r.mag.push_back(q.conjugate() * Eigen::Vector3d(20.0, 0.0, -45.0));
    }
    return r;
  }();
  return in;
}

void BM_MadgwickMargUpdateTurning(benchmark::State& state) {
  bbx::fusion::Madgwick filter(bbx::fusion::MadgwickParams{}, 0.01);
  cycle(state, turning_inputs(), filter, madgwick_marg);
}
BENCHMARK(BM_MadgwickMargUpdateTurning);

void BM_BbxMargUpdateTurning(benchmark::State& state) {
  bbx::fusion::BbxAhrs filter(bbx::fusion::BbxAhrsParams{}, 0.01);
  cycle(state, turning_inputs(), filter, bbx_or_mahony);
}
BENCHMARK(BM_BbxMargUpdateTurning);

void BM_MahonyMargUpdate(benchmark::State& state) {
  bbx::fusion::Mahony filter(bbx::fusion::MahonyParams{}, 0.01);
  cycle(state, inputs(), filter, bbx_or_mahony);
}
BENCHMARK(BM_MahonyMargUpdate);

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
