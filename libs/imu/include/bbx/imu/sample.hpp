#pragma once
// One decoded MPU-9250 + AK8963 sample: raw counts as recorded plus their datasheet SI conversion
// (uncalibrated). Frames: accel/gyro in the MPU sensor frame, mag in the AK8963 frame
// (docs/conventions.md, "Sensor frames"). The vocabulary every library shares (parse, sim, calib,
// fusion and above); the SI fields are filled by bbx::imu::decode (decode.hpp) only.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <Eigen/Core>

namespace bbx::imu {

/// Per-sample flag bits (the imu.csv `flags` column; docs/dump-format.md "Sample flags").
enum SampleFlag : std::uint32_t {
  flag_accel_saturated = 1u << 0,   ///< an accel axis at int16 limit (-32768 or 32767)
  flag_gyro_saturated = 1u << 1,    ///< a gyro axis at int16 limit
  flag_mag_overflow = 1u << 2,      ///< ST2.HOFL, or a mag axis outside the AK8963 data range
  flag_mag_not_ready = 1u << 3,     ///< ST1.DRDY clear (only records that carry ST1)
  flag_index_gap = 1u << 4,         ///< one or more sample indices missing before this one
  flag_index_duplicate = 1u << 5,   ///< another line for the same slot was rejected
  flag_no_checksum = 1u << 6,       ///< record line carried no checksum (older firmware)
  flag_trigger = 1u << 7,           ///< the sample at which the crash trigger fired
};

/// Every flag with its name as in docs/dump-format.md 6.3 (checked by grammar_doc_test).
struct SampleFlagInfo {
  SampleFlag flag;
  std::string_view name;
};
inline constexpr std::array<SampleFlagInfo, 8> sample_flags{{
    {flag_accel_saturated, "flag_accel_saturated"},
    {flag_gyro_saturated, "flag_gyro_saturated"},
    {flag_mag_overflow, "flag_mag_overflow"},
    {flag_mag_not_ready, "flag_mag_not_ready"},
    {flag_index_gap, "flag_index_gap"},
    {flag_index_duplicate, "flag_index_duplicate"},
    {flag_no_checksum, "flag_no_checksum"},
    {flag_trigger, "flag_trigger"},
}};

/// The flags decode() derives from one raw record (the others come from the record's framing).
inline constexpr std::uint32_t decoder_flags =
    flag_accel_saturated | flag_gyro_saturated | flag_mag_overflow | flag_mag_not_ready;

struct RawTriple {
  std::array<std::int16_t, 3> xyz{};
  friend bool operator==(const RawTriple&, const RawTriple&) = default;
};

struct ImuSample {
  std::uint32_t index = 0;         ///< ring slot number: (sram_address - ring start) / record bytes
  std::uint32_t sram_address = 0;  ///< SRAM byte address the record was stored at
  double t_s = 0.0;                ///< seconds from the trigger sample (or the oldest sample); nan if unknown
  Eigen::Vector3d accel_mps2 = Eigen::Vector3d::Zero();  ///< MPU frame, datasheet scale
  Eigen::Vector3d gyro_rads = Eigen::Vector3d::Zero();   ///< MPU frame, datasheet scale
  Eigen::Vector3d mag_uT = Eigen::Vector3d::Zero();      ///< AK8963 frame, ASA applied
  RawTriple accel_raw;
  RawTriple gyro_raw;
  RawTriple mag_raw;
  std::uint32_t flags = 0;         ///< SampleFlag bits
  std::size_t line = 0;            ///< 1-based line in the dump (0 if not from a dump)
};

}  // namespace bbx::imu
