#include "rollover.h"

#include <math.h>

namespace rollover {

namespace {

constexpr float kDt = 0.01f;                           // 100 Hz
constexpr float kRadPerCount = 3.14159265f / 180.0f / 16.4f;
constexpr float kQuietRadS = 10.0f * 3.14159265f / 180.0f;  // accel correction only when quiet
constexpr uint8_t kEvery = 10;                         // slow path every 100 ms
constexpr float kGain = kDt * kEvery / 5.0f;           // 5 s time constant (gyro bias drift)
constexpr float kG2Min = 0.92f * 0.92f, kG2Max = 1.08f * 1.08f;  // | |a| - 1 g | < 0.08 g
constexpr float kCosTiltMin = 0.98480775f;             // cos(kTiltMinDeg = 10 deg)
static_assert(kTiltMinDeg == 10.0f, "kCosTiltMin");

float g_v[3], g_v0[3], g_bias[3];
float g_tilt = 0, g_rate = 0, g_peak = 0;
uint8_t g_hold = 0;
uint8_t g_count = 0;
bool g_ok = false;

bool normalize(float v[3]) {
  const float n = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(n > 1e-6f)) return false;
  const float k = 1.0f / n;
  for (uint8_t i = 0; i < 3; ++i) v[i] *= k;
  return true;
}

}  // namespace

void begin(const int16_t acc0[3], const int16_t gyro0[3]) {
  for (uint8_t i = 0; i < 3; ++i) {
    g_v0[i] = float(acc0[i]);
    g_bias[i] = float(gyro0[i]);
  }
  g_ok = normalize(g_v0);
  for (uint8_t i = 0; i < 3; ++i) g_v[i] = g_v0[i];
  g_tilt = g_rate = g_peak = 0;
  g_hold = 0;
  g_count = 0;
}

bool update(const int16_t acc[3], const int16_t gyro[3]) {
  if (!g_ok) return false;
  float w[3];
  for (uint8_t i = 0; i < 3; ++i) w[i] = (float(gyro[i]) - g_bias[i]) * kRadPerCount;
  // The up vector is fixed in the world; seen from the rotating box it moves as dv/dt = v x w.
  const float d0 = g_v[1] * w[2] - g_v[2] * w[1];
  const float d1 = g_v[2] * w[0] - g_v[0] * w[2];
  const float d2 = g_v[0] * w[1] - g_v[1] * w[0];
  g_v[0] += d0 * kDt;
  g_v[1] += d1 * kDt;
  g_v[2] += d2 * kDt;
  const float wn2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  // Soft-float on the AVR: the slow parts (square roots, divisions) run every kEvery samples
  // (renormalisation; |v| drifts by (w dt)^2 per step) or only when the box is tilted.
  if (++g_count >= kEvery) {
    g_count = 0;
    if (wn2 < kQuietRadS * kQuietRadS) {
      // Quiet and near 1 g: pull slowly towards the measured up direction (bounds gyro drift
      // over a long drive; a 1-3 s rollover is never quiet).
      float a[3] = {float(acc[0]), float(acc[1]), float(acc[2])};
      const float an2 = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) * (1.0f / (2048.0f * 2048.0f));
      if (an2 > kG2Min && an2 < kG2Max && normalize(a))
        for (uint8_t i = 0; i < 3; ++i) g_v[i] += kGain * (a[i] - g_v[i]);
    }
    normalize(g_v);
  }
  float c = g_v[0] * g_v0[0] + g_v[1] * g_v0[1] + g_v[2] * g_v0[2];
  if (c > 1.0f) c = 1.0f;
  if (c < -1.0f) c = -1.0f;
  bool over = false;
  // After the trigger only the peak tilt is kept: every 4th sample is enough.
  if (g_hold >= kHoldSamples && (g_count & 3) != 0) return false;
  if (c < kCosTiltMin) {  // tilted more than kTiltMinDeg: the threshold line applies
    g_tilt = acosf(c) * (180.0f / 3.14159265f);
    if (g_tilt > g_peak) g_peak = g_tilt;
    // Rate about horizontal axes: w minus its component along up.
    const float wu = w[0] * g_v[0] + w[1] * g_v[1] + w[2] * g_v[2];
    const float h2 = wn2 - wu * wu;
    g_rate = (h2 > 0 ? sqrtf(h2) : 0.0f) * (180.0f / 3.14159265f);
    over = g_tilt >= kTiltCriticalDeg || g_rate >= kRate0Dps * (1.0f - g_tilt / kTiltCriticalDeg);
  } else {
    g_tilt = g_rate = 0.0f;  // below kTiltMinDeg: reported as 0 (not computed)
  }
  if (g_hold >= kHoldSamples) return false;  // fired once: stays fired
  g_hold = over ? uint8_t(g_hold + 1) : 0;
  return g_hold == kHoldSamples;
}

float tilt_deg() { return g_tilt; }
float rate_dps() { return g_rate; }
float peak_tilt_deg() { return g_peak; }

}  // namespace rollover
