#pragma once
// Typed records of a parsed dump: named-field sections (f, l, and the m/g headers), the unrolled IMU
// log and the GPS log. Raw values are kept next to every decoded one.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <bbx/parse/grammar.hpp>
#include <bbx/imu/sample.hpp>

namespace bbx::parse {

/// One `name value` record as printed.
struct FieldValue {
  std::string text;             ///< value exactly as printed ("-" kept for empty text)
  std::int64_t number = 0;      ///< numeric value (numeric types only)
  bool checksummed = true;      ///< false if the line carried no checksum
  std::size_t line = 0;         ///< 1-based input line
  friend bool operator==(const FieldValue&, const FieldValue&) = default;
};

/// A named-field section or header: one optional value per row of its grammar table.
struct NamedRecord {
  bool present = false;          ///< the section (or header) appeared in the dump
  std::size_t begin_line = 0;
  std::size_t end_line = 0;      ///< 0 if the section was not closed
  std::span<const FieldSpec> spec;
  std::vector<std::optional<FieldValue>> values;  ///< same order as spec

  [[nodiscard]] const FieldValue* find(std::string_view name) const;
  /// Numeric value of a numeric field, if present.
  [[nodiscard]] std::optional<std::int64_t> integer(std::string_view name) const;
  /// Text of a text/token field ("" for `-`), if present.
  [[nodiscard]] std::optional<std::string> text(std::string_view name) const;
  /// Decoded `code` field: true for COD_SIM, false for COD_NAO, nullopt if absent or other value.
  [[nodiscard]] std::optional<bool> yes_no(std::string_view name) const;
};

/// Ring-buffer geometry declared by an m or g header (docs/dump-format.md 6.1).
struct RingGeometry {
  std::uint32_t record_bytes = 0;
  std::uint32_t start_address = 0;
  std::uint32_t end_address = 0;      ///< exclusive
  std::optional<std::uint32_t> first_address;  ///< oldest; nullopt = no records
  std::optional<std::uint32_t> last_address;   ///< newest
  [[nodiscard]] std::uint32_t slot_count() const {
    return record_bytes == 0 ? 0 : (end_address - start_address) / record_bytes;
  }
};

/// Unrolled MPU samples plus what the m header declared.
struct ImuLog {
  NamedRecord header;                          ///< m header fields (imu_header_fields)
  std::optional<RingGeometry> ring;            ///< nullopt if the header did not give a usable ring
  std::optional<double> sample_period_s;       ///< declared period
  std::optional<std::uint32_t> trigger_address;
  std::vector<imu::ImuSample> samples;         ///< accepted samples, chronological
  std::optional<std::size_t> trigger_sample;   ///< index into samples of the trigger sample
  std::size_t expected_samples = 0;            ///< positions in the recorded range
  std::size_t missing_samples = 0;             ///< expected - accepted
  bool chronological = false;                  ///< false: ring unusable, samples in address order
};

/// Format-2 timing stamps of a GPS record (docs/dump-format.md 13.4); sample numbers count from
/// 0 at the acquisition start (the m header's first_sample_number maps them to positions).
struct GpsStamps {
  unsigned sentences = 0;                      ///< gps_sentence_* bits
  std::optional<std::int64_t> rmc_sample, vtg_sample, gga_sample, gsa_sample;
  std::optional<std::int64_t> pps_sample;      ///< sample whose data-ready edge preceded the PPS
  std::optional<std::int64_t> pps_offset_us;   ///< that edge to the PPS edge
};

/// Where a GPS record's fix time on the IMU time base comes from (docs/dump-format.md
/// "GPS fix time"), best first.
enum class FixTimeSource {
  none,            ///< no time: the record has no usable stamp
  pps,             ///< format 2: the receiver's PPS edge (start of the fix's second)
  sentence_stamp,  ///< format 2 without PPS: first sentence's arrival less the dump's latency
  record_stamp,    ///< format 1: the record's stamp (RMC's end) less 0.125 s
};

/// Format 1: a record's stamp (the sample at which its RMC ended) lags its fix by this, 1-sigma
/// format1_record_fix_delay_sigma_s (measured on the rig: 0.11-0.14 s).
inline constexpr double format1_record_fix_delay_s = 0.125;
inline constexpr double format1_record_fix_delay_sigma_s = 0.015;

/// "PPS", "sentence stamps", "record stamps" or "none".
[[nodiscard]] std::string_view to_string(FixTimeSource s);
/// Machine identifier (gps.csv): pps, sentence_stamp, record_stamp, none.
[[nodiscard]] std::string_view id(FixTimeSource s);

/// One GPS message (gps_dados, B.1 lines 321-340) with its decoded values.
/// The RMC date and UTC time of a g record, decoded once (the only place bbx reads them).
/// NMEA gives a two-digit year: 20yy (the seed's receivers and firmware date from 2000 on).
struct UtcStamp {
  int year = 2000, month = 1, day = 1;
  double second_of_day = 0.0;       ///< hh*3600 + mm*60 + ss.sss (ss < 61: a leap second)
  std::int64_t days_since_1970 = 0;  ///< civil days from 1970-01-01
  /// Seconds since 1970-01-01T00:00:00Z (leap seconds not counted, as POSIX time).
  [[nodiscard]] double epoch_s() const { return static_cast<double>(days_since_1970) * 86400.0 + second_of_day; }
};

struct GpsRecord {
  std::uint32_t index = 0;
  std::uint32_t sram_address = 0;
  std::optional<std::uint32_t> mpu_address;    ///< GPS_ADR_SRAM; nullopt if -1
  /// Raw text fields in gps_record_fields order from gps_first_text_field ("" = printed `-`).
  std::array<std::string, gps_text_field_count> text;
  bool valid_fix = false;                      ///< status == "A"
  std::optional<double> lat_deg;               ///< WGS84, south negative
  std::optional<double> lon_deg;               ///< WGS84, west negative
  std::optional<double> speed_knots;
  std::optional<double> speed_kmh;
  std::optional<double> course_deg;
  std::optional<double> altitude_m;
  std::optional<double> pdop;
  std::optional<double> hdop;
  std::optional<double> vdop;
  std::optional<int> satellites;
  std::optional<UtcStamp> utc;                 ///< date + utc_time; nullopt if absent or malformed
  std::optional<double> t_s;                   ///< time of mpu_address on the IMU time base
  /// Time of the fix (the instant its position and speed hold) on the IMU time base, its 1-sigma
  /// error and where it comes from (docs/dump-format.md "GPS fix time"); nullopt if untimed.
  std::optional<double> fix_t_s;
  double fix_t_sigma_s = 0.0;
  FixTimeSource fix_time_source = FixTimeSource::none;
  std::uint32_t flags = 0;                     ///< SampleFlag bits (gap, duplicate, no checksum)
  std::size_t line = 0;
  std::optional<GpsStamps> stamps;             ///< format 2 only
  /// Raw text of a g_record field by name ("" if not a text field).
  [[nodiscard]] std::string_view raw(std::string_view name) const;
};

/// One row of the format-2 event table (section e, event_record_fields).
struct EventRecord {
  std::uint32_t slot = 0;
  std::uint32_t number = 0;
  unsigned trigger_source = 0;   ///< 1 threshold, 2 rollover
  unsigned lock_reason = 0;      ///< 0 not locked, 1 delta-V, 2 rollover
  double delta_v_kmh = 0.0;      ///< lower bound if clipped_samples > 0
  int peak_tilt_deg = 0;
  std::uint32_t clipped_samples = 0;
  std::uint32_t samples_written = 0;
  std::uint32_t trigger_sample = 0;
  std::string date;              ///< "" for `-`
  std::string utc_time;          ///< "" for `-`
  std::size_t line = 0;
  [[nodiscard]] bool locked() const { return lock_reason != 0; }
};

struct EventLog {
  NamedRecord header;                          ///< e header fields (event_header_fields)
  std::vector<EventRecord> records;            ///< in slot order
};

struct GpsLog {
  NamedRecord header;                          ///< g header fields (gps_header_fields)
  std::optional<RingGeometry> ring;
  std::vector<GpsRecord> records;              ///< accepted messages, chronological
  std::size_t expected_records = 0;
  std::size_t missing_records = 0;
  bool chronological = false;
};

}  // namespace bbx::parse
