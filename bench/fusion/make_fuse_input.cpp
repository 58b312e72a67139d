// Writes an imu.csv (bbx-parse columns, SI only) with N samples at 100 Hz for timing bbx-fuse end
// to end (bench/README.md). Deterministic: fixed seed, fixed formatting.
//   bbx_fusion_make_input <samples> <out.csv>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include <fmt/format.h>
#include <fmt/os.h>

int main(int argc, char** argv) {
  if (argc != 3) {
    fmt::print(stderr, "usage: {} <samples> <out.csv>\n", argv[0]);
    return 2;
  }
  std::size_t n = 0;
  const char* end = argv[1] + std::strlen(argv[1]);
  if (std::from_chars(argv[1], end, n).ptr != end || n == 0) {
    fmt::print(stderr, "samples must be a positive integer\n");
    return 2;
  }
  std::mt19937_64 rng(2021);
  std::normal_distribution<double> n01(0.0, 1.0);
  auto out = fmt::output_file(argv[2]);
  out.print("index,t_s,ax_mps2,ay_mps2,az_mps2,gx_rads,gy_rads,gz_rads,mx_uT,my_uT,mz_uT\n");
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * 0.01;
    out.print("{},{:.2f},{:.6f},{:.6f},{:.6f},{:.7f},{:.7f},{:.7f},{:.4f},{:.4f},{:.4f}\n", k, t,
              0.05 * n01(rng), 0.05 * n01(rng), 9.80665 + 0.05 * n01(rng),
              0.3 * std::sin(0.1 * t) + 0.002 * n01(rng), 0.002 * n01(rng), 0.002 * n01(rng),
              18.0 + 0.3 * n01(rng), 0.3 * n01(rng), -14.0 + 0.3 * n01(rng));
  }
  return 0;
}
