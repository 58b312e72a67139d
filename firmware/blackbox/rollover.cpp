#include "rollover.h"

#include <math.h>

namespace rollover {

namespace {

constexpr float kDt = 0.01f;                           // 100 Hz
constexpr float kRadPerCount = 3.14159265f / 180.0f / 16.4f;
constexpr float kQuietRadS = 10.0f * 3.14159265f / 180.0f;  // accel correction only when quiet
constexpr uint8_t kEvery = 10;                         // slow step every 100 ms (even)
constexpr uint8_t kStep = 2;                           // samples per integration step (50 Hz)
static_assert(kEvery % kStep == 0, "the slow step must fall on a sample without integration");
constexpr float kGain = kDt * kEvery / 5.0f;           // 5 s time constant (gyro bias drift)
constexpr float kG2Min = 0.92f * 0.92f, kG2Max = 1.08f * 1.08f;  // | |a| - 1 g | < 0.08 g
constexpr float kCosTiltMin = 0.98480775f;             // cos(kTiltMinDeg = 10 deg)
static_assert(kTiltMinDeg == 10.0f, "kCosTiltMin");

float g_v[3], g_v0[3], g_bias[3];
float g_tilt = 0, g_rate2 = 0, g_peak = 0;  // g_rate2: horizontal rate squared, rad^2/s^2
float g_rate2_all = 0;                      // whole rate squared over the last step, rad^2/s^2
int32_t g_gyro_sum[3];                      // raw gyro counts summed over the open step
uint8_t g_hold = 0;
uint8_t g_count = 0;
bool g_ok = false;

// 1/sqrt(x): for x within 0.8-1.25 (the usual case) two Newton steps from 1, relative error
// < 2e-4 at the ends, 1e-7 near 1, multiplications only (avr-libc's soft-float sqrtf and division
// each cost about as much as ten multiplications); exact outside that range.
float inv_sqrt_near_1(float x) {
  if (!(x > 0.8f && x < 1.25f)) return x > 0.0f ? 1.0f / sqrtf(x) : 1.0f;
  float y = 1.5f - 0.5f * x;
  y *= 1.5f - 0.5f * x * y * y;
  return y;
}

void scale(float v[3], float k) {
  for (uint8_t i = 0; i < 3; ++i) v[i] *= k;
}

bool normalize(float v[3]) {  // exact; at power-on only
  const float n = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(n > 1e-6f)) return false;
  scale(v, 1.0f / n);
  return true;
}

// Every kEvery samples, on an even one (never with an integration step): pull the up vector
// towards gravity when quiet, and renormalise it.
void slow_step(const int16_t acc[3]) {
  if (g_rate2_all < kQuietRadS * kQuietRadS) {
    // Quiet and near 1 g: pull slowly towards the measured up direction (bounds gyro drift over
    // a long drive; a 1-3 s rollover is never quiet).
    float a[3] = {float(acc[0]), float(acc[1]), float(acc[2])};
    const float an2 = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) * (1.0f / (2048.0f * 2048.0f));
    if (an2 > kG2Min && an2 < kG2Max) {
      scale(a, inv_sqrt_near_1(an2) * (1.0f / 2048.0f));
      for (uint8_t i = 0; i < 3; ++i) g_v[i] += kGain * (a[i] - g_v[i]);
    }
  }
  // |v|^2 grows by (w dt)^2 per step: below 1.1 here even at 400 dps.
  scale(g_v, inv_sqrt_near_1(g_v[0] * g_v[0] + g_v[1] * g_v[1] + g_v[2] * g_v[2]));
}

// One kStep-sample integration step and the trigger test, on odd samples.
bool integrate_and_test() {
  float th[3];  // rotation over the step, rad: (sum of counts - kStep * bias) * rad/count * dt
  for (uint8_t i = 0; i < 3; ++i) {
    th[i] = (float(g_gyro_sum[i]) - float(kStep) * g_bias[i]) * (kRadPerCount * kDt);
    g_gyro_sum[i] = 0;
  }
  // The up vector is fixed in the world; seen from the rotating box it moves as dv/dt = v x w.
  const float d0 = g_v[1] * th[2] - g_v[2] * th[1];
  const float d1 = g_v[2] * th[0] - g_v[0] * th[2];
  const float d2 = g_v[0] * th[1] - g_v[1] * th[0];
  g_v[0] += d0;
  g_v[1] += d1;
  g_v[2] += d2;
  constexpr float kRateFromStep2 = 1.0f / (kStep * kDt * kStep * kDt);  // (rad/step)^2 -> (rad/s)^2
  const float th2 = th[0] * th[0] + th[1] * th[1] + th[2] * th[2];
  g_rate2_all = th2 * kRateFromStep2;
  float c = g_v[0] * g_v0[0] + g_v[1] * g_v0[1] + g_v[2] * g_v0[2];
  if (c > 1.0f) c = 1.0f;
  if (c < -1.0f) c = -1.0f;
  bool over = false;
  if (c < kCosTiltMin) {  // tilted more than kTiltMinDeg: the threshold line applies
    g_tilt = acosf(c) * (180.0f / 3.14159265f);
    if (g_tilt > g_peak) g_peak = g_tilt;
    // Rate about horizontal axes: w minus its component along up, compared squared (the root is
    // taken only when the rate is read, rate_dps()).
    const float tu = th[0] * g_v[0] + th[1] * g_v[1] + th[2] * g_v[2];
    g_rate2 = (th2 - tu * tu) * kRateFromStep2;
    const float line_rads =
        kRate0Dps * (3.14159265f / 180.0f) * (1.0f - g_tilt * (1.0f / kTiltCriticalDeg));
    over = g_tilt >= kTiltCriticalDeg || g_rate2 >= line_rads * line_rads;
  } else {
    g_tilt = g_rate2 = 0.0f;  // below kTiltMinDeg: reported as 0 (not computed)
  }
  if (g_hold >= kHoldSteps) return false;  // fired once: stays fired
  g_hold = over ? uint8_t(g_hold + 1) : 0;
  return g_hold == kHoldSteps;
}

}  // namespace

void begin(const int16_t acc0[3], const int16_t gyro0[3]) {
  for (uint8_t i = 0; i < 3; ++i) {
    g_v0[i] = float(acc0[i]);
    g_bias[i] = float(gyro0[i]);
  }
  g_ok = normalize(g_v0);
  for (uint8_t i = 0; i < 3; ++i) g_v[i] = g_v0[i];
  g_tilt = g_rate2 = g_peak = g_rate2_all = 0;
  for (uint8_t i = 0; i < 3; ++i) g_gyro_sum[i] = 0;
  g_hold = 0;
  g_count = 0;
}

// Soft-float on the AVR costs a few percent of each 10 ms sample: the work is spread so that no
// sample carries more than one part (integration on odd samples, the slow step on an even one).
bool update(const int16_t acc[3], const int16_t gyro[3]) {
  if (!g_ok) return false;
  for (uint8_t i = 0; i < 3; ++i) g_gyro_sum[i] += gyro[i];
  const uint8_t phase = g_count;
  if (++g_count >= kEvery) g_count = 0;
  if (phase & 1) return integrate_and_test();
  if (phase == 0) slow_step(acc);
  return false;
}

float tilt_deg() { return g_tilt; }
float rate_dps() { return (g_rate2 > 0 ? sqrtf(g_rate2) : 0.0f) * (180.0f / 3.14159265f); }
float peak_tilt_deg() { return g_peak; }
bool last_was_integration() {
  const uint8_t phase = g_count == 0 ? kEvery - 1 : uint8_t(g_count - 1);
  return g_ok && (phase & 1);
}
bool last_was_light() {
  const uint8_t phase = g_count == 0 ? kEvery - 1 : uint8_t(g_count - 1);  // of the last update
  return !g_ok || (!(phase & 1) && phase != 0);
}

}  // namespace rollover
