// bbx::imu::decode against values worked by hand from the datasheets (MPU-9250 Product
// Specification Tables 1-2, AK8963 datasheet 8.3.4/8.3.5/8.3.11): every literal below is typed
// from the arithmetic written next to it, never from the code's output.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include <bbx/imu/decode.hpp>

namespace bbx::imu {
namespace {

ImuSample with_raw(RawTriple a, RawTriple g, RawTriple h) {
  ImuSample s;
  s.accel_raw = a;
  s.gyro_raw = g;
  s.mag_raw = h;
  return s;
}

Scales codes(int afs, int gfs, int bits, std::uint8_t asa = 128) {
  return scales_from_codes({afs, gfs, bits, {asa, asa, asa}});
}

TEST(Decode, AccelScalesPerFullScale) {
  // +-2 g: 16384 LSB/g, so 16384 counts = 1 g = 9.80665 m/s^2 and -8192 = -0.5 g.
  ImuSample s = with_raw({{16384, -8192, 0}}, {}, {});
  decode(s, codes(0, 0, 16));
  EXPECT_DOUBLE_EQ(s.accel_mps2.x(), 9.80665);
  EXPECT_DOUBLE_EQ(s.accel_mps2.y(), -4.903325);
  EXPECT_EQ(s.accel_mps2.z(), 0.0);
  // +-8 g: 4096 LSB/g; 20000 / 4096 = 4.8828125 g = 47.884033203125 m/s^2.
  s = with_raw({{20000, 0, 0}}, {}, {});
  decode(s, codes(2, 0, 16));
  EXPECT_NEAR(s.accel_mps2.x(), 47.884033203125, 1e-12);
  // +-16 g: 2048 LSB/g; 2048 counts = 1 g.
  s = with_raw({{2048, 0, 0}}, {}, {});
  decode(s, codes(3, 0, 16));
  EXPECT_DOUBLE_EQ(s.accel_mps2.x(), 9.80665);
}

TEST(Decode, GyroScalesAsPrintedInTheDatasheet) {
  // 131, 65.5, 32.8, 16.4 LSB/(deg/s): 10 deg/s = 0.17453292519943295 rad/s on every range.
  const std::int16_t ten_dps[4] = {1310, 655, 328, 164};
  for (int fs = 0; fs < 4; ++fs) {
    ImuSample s = with_raw({}, {{ten_dps[fs], 0, 0}}, {});
    decode(s, codes(0, fs, 16));
    EXPECT_NEAR(s.gyro_rads.x(), 0.17453292519943295, 1e-15) << fs;
  }
}

TEST(Decode, MagnetometerResolutionAndAsa) {
  // 16-bit: 0.15 uT/LSB; ASA 128 -> factor 1: 1000 counts = 150 uT.
  ImuSample s = with_raw({}, {}, {{1000, -1000, 0}});
  decode(s, codes(0, 0, 16));
  EXPECT_NEAR(s.mag_uT.x(), 150.0, 1e-12);
  EXPECT_NEAR(s.mag_uT.y(), -150.0, 1e-12);
  // ASA 176: (176 - 128) * 0.5 / 128 + 1 = 1.1875 -> 1000 counts = 178.125 uT (thesis 2.9).
  s = with_raw({}, {}, {{1000, 0, 0}});
  decode(s, codes(0, 0, 16, 176));
  EXPECT_NEAR(s.mag_uT.x(), 178.125, 1e-12);
  // 14-bit: 0.6 uT/LSB -> 100 counts = 60 uT.
  s = with_raw({}, {}, {{100, 0, 0}});
  decode(s, codes(0, 0, 14));
  EXPECT_NEAR(s.mag_uT.x(), 60.0, 1e-12);
  // Per-axis ASA (179, 180, 167): factors 1.19921875, 1.203125, 1.15234375.
  s = with_raw({}, {}, {{202, -45, -1628}});
  decode(s, scales_from_codes({0, 0, 16, {179, 180, 167}}));
  EXPECT_NEAR(s.mag_uT.x(), 202 * 0.15 * 1.19921875, 1e-12);
  EXPECT_NEAR(s.mag_uT.y(), -45 * 0.15 * 1.203125, 1e-12);
  EXPECT_NEAR(s.mag_uT.z(), -1628 * 0.15 * 1.15234375, 1e-12);
}

TEST(Decode, SaturationAtTheInt16Limits) {
  ImuSample s = with_raw({{32767, 0, 0}}, {{0, -32768, 0}}, {});
  decode(s, codes(2, 3, 16));
  EXPECT_EQ(s.flags, static_cast<std::uint32_t>(flag_accel_saturated | flag_gyro_saturated));
  s = with_raw({{32766, -32767, 0}}, {{-32767, 32766, 0}}, {});
  decode(s, codes(2, 3, 16));
  EXPECT_EQ(s.flags, 0u);
}

TEST(Decode, MagOverflowIsOutsideTheDataRangeOrHofl) {
  // 16-bit data range -32760..32760 (datasheet 8.3.4).
  for (const int h : {32760, -32760}) {
    ImuSample s = with_raw({}, {}, {{0, static_cast<std::int16_t>(h), 0}});
    decode(s, codes(0, 0, 16));
    EXPECT_EQ(s.flags, 0u) << h;
  }
  for (const int h : {32761, -32761, 32767, -32768}) {  // -32768: the firmware's "no value"
    ImuSample s = with_raw({}, {}, {{0, 0, static_cast<std::int16_t>(h)}});
    decode(s, codes(0, 0, 16));
    EXPECT_EQ(s.flags, static_cast<std::uint32_t>(flag_mag_overflow)) << h;
  }
  // 14-bit data range -8190..8190.
  ImuSample s = with_raw({}, {}, {{8190, -8190, 0}});
  decode(s, codes(0, 0, 14));
  EXPECT_EQ(s.flags, 0u);
  s = with_raw({}, {}, {{8191, 0, 0}});
  decode(s, codes(0, 0, 14));
  EXPECT_EQ(s.flags, static_cast<std::uint32_t>(flag_mag_overflow));
  // The chip's own flag (ST2 bit 3) wins when the record carries it, even with data in range.
  s = with_raw({}, {}, {{100, 0, 0}});
  decode(s, codes(0, 0, 16), MagStatus{0x01, 0x18});
  EXPECT_EQ(s.flags, static_cast<std::uint32_t>(flag_mag_overflow));
  // ST1 DRDY clear: data not fresh.
  s = with_raw({}, {}, {{100, 0, 0}});
  decode(s, codes(0, 0, 16), MagStatus{0x00, 0x10});
  EXPECT_EQ(s.flags, static_cast<std::uint32_t>(flag_mag_not_ready));
  s = with_raw({}, {}, {{100, 0, 0}});
  decode(s, codes(0, 0, 16), MagStatus{0x01, 0x10});
  EXPECT_EQ(s.flags, 0u);
}

TEST(Decode, UnknownCodesGiveNanAndKeepRawAndOtherFlags) {
  ImuSample s = with_raw({{1, 2, 3}}, {{4, 5, 6}}, {{-32768, 7, 8}});
  s.flags = flag_trigger;
  decode(s, scales_from_codes({4, std::nullopt, 15, {128, std::nullopt, 128}}));
  EXPECT_TRUE(std::isnan(s.accel_mps2.x()));
  EXPECT_TRUE(std::isnan(s.gyro_rads.y()));
  EXPECT_TRUE(std::isnan(s.mag_uT.z()));
  EXPECT_EQ(s.accel_raw.xyz[2], 3);
  // Output bits unknown: no range to test against, so no overflow claim.
  EXPECT_EQ(s.flags, static_cast<std::uint32_t>(flag_trigger));
  // Known bits but ASA y unknown: only y is NaN.
  s = with_raw({}, {}, {{10, 10, 10}});
  decode(s, scales_from_codes({0, 0, 16, {128, std::nullopt, 128}}));
  EXPECT_NEAR(s.mag_uT.x(), 1.5, 1e-12);
  EXPECT_TRUE(std::isnan(s.mag_uT.y()));
}

}  // namespace
}  // namespace bbx::imu
