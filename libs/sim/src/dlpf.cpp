#include <bbx/sim/dlpf.hpp>

#include <algorithm>
#include <cmath>
#include <complex>

namespace bbx::sim {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Register map rev 1.4, register 26 (CONFIG), FCHOICE_B = 00: gyro bandwidth, delay, Fs.
constexpr DlpfSpec kGyro[8] = {{250.0, 0.97e-3, 8000.0}, {184.0, 2.9e-3, 1000.0},
                               {92.0, 3.9e-3, 1000.0},   {41.0, 5.9e-3, 1000.0},
                               {20.0, 9.9e-3, 1000.0},   {10.0, 17.85e-3, 1000.0},
                               {5.0, 33.48e-3, 1000.0},  {3600.0, 0.17e-3, 8000.0}};
// Same table, temperature sensor columns.
constexpr DlpfSpec kTemp[8] = {{4000.0, 0.04e-3, 8000.0}, {188.0, 1.9e-3, 1000.0},
                               {98.0, 2.8e-3, 1000.0},    {42.0, 4.8e-3, 1000.0},
                               {20.0, 8.3e-3, 1000.0},    {10.0, 13.4e-3, 1000.0},
                               {5.0, 18.6e-3, 1000.0},    {4000.0, 0.04e-3, 8000.0}};
// Register 29 (ACCEL_CONFIG_2), ACCEL_FCHOICE_B = 0: 3-dB bandwidth, delay, rate 1 kHz.
constexpr DlpfSpec kAccel[8] = {{218.1, 1.88e-3, 1000.0}, {218.1, 1.88e-3, 1000.0},
                                {99.0, 2.88e-3, 1000.0},  {44.8, 4.88e-3, 1000.0},
                                {21.2, 8.87e-3, 1000.0},  {10.2, 16.83e-3, 1000.0},
                                {5.05, 32.48e-3, 1000.0}, {420.0, 1.38e-3, 1000.0}};

// |H|^2 of a/(1 - b z^-1) * ((1-mu) + mu z^-1) at normalised angular frequency w.
double gain2(double beta, double mu, double w) {
  const std::complex<double> z1 = std::polar(1.0, -w);
  const std::complex<double> h = (1.0 - beta) / (1.0 - beta * z1) * ((1.0 - mu) + mu * z1);
  return std::norm(h);
}

}  // namespace

std::optional<DlpfSpec> gyro_dlpf_spec(int c) {
  if (c < 0 || c > 7) return std::nullopt;
  return kGyro[c];
}
std::optional<DlpfSpec> accel_dlpf_spec(int c) {
  if (c < 0 || c > 7) return std::nullopt;
  return kAccel[c];
}
std::optional<DlpfSpec> temp_dlpf_spec(int c) {
  if (c < 0 || c > 7) return std::nullopt;
  return kTemp[c];
}

Dlpf::Dlpf(const DlpfSpec& spec) {
  const double fs = internal_rate_hz;
  const double target_delay = spec.delay_s * fs;  // samples
  const bool lowpass = spec.bandwidth_hz < 0.5 * fs;
  const double w = kTwoPi * std::min(spec.bandwidth_hz, 0.49 * fs) / fs;
  double beta = 0.0;
  double mu = 0.0;
  std::size_t d = 0;
  // Fixed point: the fractional-delay FIR droops a little, so the pole is re-solved with it, and
  // the delay split (integer d + fraction mu + IIR group delay b/(1-b)) re-balanced.
  for (int iter = 0; iter < 30; ++iter) {
    if (lowpass) {
      double lo = 0.0;
      double hi = 0.999999;
      for (int k = 0; k < 80; ++k) {  // gain at w decreases monotonically with beta
        const double mid = 0.5 * (lo + hi);
        if (gain2(mid, mu, w) > 0.5) lo = mid; else hi = mid;
      }
      beta = 0.5 * (lo + hi);
    }
    const double rem = std::max(0.0, target_delay - beta / (1.0 - beta));
    d = static_cast<std::size_t>(std::floor(rem));
    mu = rem - static_cast<double>(d);
  }
  alpha_ = 1.0 - beta;
  mu_ = mu;
  delay_.assign(d + 2, 0.0);  // d + 1 past inputs for the two FIR taps
}

void Dlpf::reset(double x) {
  std::fill(delay_.begin(), delay_.end(), x);
  y_ = x;
}

double Dlpf::step(double x) {
  head_ = (head_ + 1) % delay_.size();
  delay_[head_] = x;
  const std::size_t n = delay_.size();
  const std::size_t d = n - 2;
  const double xd = delay_[(head_ + n - d) % n];
  const double xd1 = delay_[(head_ + n - d - 1) % n];
  const double u = (1.0 - mu_) * xd + mu_ * xd1;
  y_ = alpha_ * u + (1.0 - alpha_) * y_;
  return y_;
}

double Dlpf::design_delay_s() const {
  const double beta = 1.0 - alpha_;
  return (static_cast<double>(delay_samples()) + mu_ + beta / alpha_) / internal_rate_hz;
}

double Dlpf::design_bandwidth_hz() const {
  const double beta = 1.0 - alpha_;
  double lo = 0.0;
  double hi = 0.5 * internal_rate_hz;
  if (gain2(beta, mu_, kTwoPi * hi / internal_rate_hz) > 0.5) return hi;
  for (int k = 0; k < 80; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (gain2(beta, mu_, kTwoPi * mid / internal_rate_hz) > 0.5) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace bbx::sim
