// Rollover sensing (bbx v2, README "Rollover trigger"): tilt of the box from its power-on
// attitude, integrated from the gyro, and the horizontal (roll/pitch) rate. Fires when the point
// (tilt, rate) crosses the threshold line of the rate-angle map used by rollover sensors
// (EP1486382 [0002]): rate >= kRate0 * (1 - tilt / kTiltCritical) for tilt >= kTiltMin, held
// for kHoldSteps integration steps, or tilt >= kTiltCritical alone. The attitude is integrated
// at 50 Hz (steps of two samples, the gyro summed over both) so that the soft-float maths is
// spread over the samples (duty goal, README). Frame-free: it needs no mounting,
// only the power-on gravity direction, so a pitch-over counts like a roll.
#pragma once
#include <stdint.h>

namespace rollover {

constexpr float kTiltCriticalDeg = 50.0f;  // atan(SSF) for SSF 1.2 (passenger cars 1.2-1.5)
constexpr float kTiltMinDeg = 10.0f;       // normal driving stays below ~8 deg of body roll
constexpr float kRate0Dps = 150.0f;        // rate needed at zero tilt on the threshold line
constexpr uint8_t kHoldSteps = 2;          // 40 ms: one gyro spike (pothole) does not fire

// acc: raw counts at 2048 LSB/g (+-16 g); gyro: raw counts at 16.4 LSB/dps (+-2000 dps).
// acc0/gyro0: power-on means (gravity direction, gyro bias).
void begin(const int16_t acc0[3], const int16_t gyro0[3]);
// One 10 ms sample; true on the sample at which the trigger condition is met (an odd one).
bool update(const int16_t acc[3], const int16_t gyro[3]);
float tilt_deg();   // current tilt from the power-on attitude
float rate_dps();   // current horizontal rate
float peak_tilt_deg();
// True when the last update() did no soft-float work (an even sample other than the slow step):
// the acquisition gives such samples the LCD refresh (duty goal, README "Resource use").
bool last_was_light();
bool last_was_integration();  // the last update() integrated (an odd sample): the costly one

}  // namespace rollover
