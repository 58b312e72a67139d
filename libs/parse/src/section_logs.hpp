#pragma once
// Internal: what happens to a section after its last line: the m header read into scales, time
// base and trigger (imu_header.cpp), the records placed on the ring and converted (imu_log.cpp,
// gps_log.cpp), the checks across sections (cross_checks.cpp) and the parse's verdict
// (parse_verdict.cpp). Not installed.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <bbx/imu/decode.hpp>
#include <bbx/parse/dump.hpp>

#include "parse_state.hpp"
#include "ring.hpp"

namespace bbx::parse::detail {

/// What the m header says about the samples. Unknown codes stay nullopt (SI values become NaN).
struct ImuHeaderInfo {
  imu::ScaleCodes codes;                           ///< full-scale codes, mag bits, ASA bytes
  std::optional<std::int64_t> sample_period_us;    ///< positive, else nullopt
  std::optional<std::int64_t> trigger_position;    ///< chronological ring position of the trigger
};

/// Reads the m header: scales, time base (fills log.sample_period_s), ring (log.ring) and
/// trigger (log.trigger_address); reports inconsistent fields at the header's begin line.
[[nodiscard]] ImuHeaderInfo read_imu_header(ImuLog& log, Diags& diags);

/// Places the parsed m records on the ring, converts them to SI and stores them in r.imu.
/// `end_line` is the section's end line (0 if unclosed). Returns the trigger's ring position.
std::optional<std::int64_t> finish_imu(ParseResult& r, std::vector<imu::ImuSample> records,
                                       std::size_t end_line, Diags& diags);

/// Places the g records, decodes their NMEA text and puts them on the IMU time base.
void finish_gps(ParseResult& r, std::vector<GpsRecord> records, std::size_t end_line,
                std::optional<std::int64_t> imu_trigger_position, Diags& diags);

/// Fills fix_t_s / fix_t_sigma_s / fix_time_source of every record (gps_fix_time.cpp).
void assign_fix_times(std::vector<GpsRecord>& gps, int format_version,
                      std::optional<std::int64_t> first_sample_number,
                      std::optional<std::int64_t> trigger_position, std::optional<std::int64_t> period_us);

/// Orders the e records by slot and rejects a slot given twice (duplicate_sample).
void finish_events(ParseResult& r, std::vector<EventRecord> records, Diags& diags);

/// Checks between sections (l against the m header); warnings only.
void cross_checks(ParseResult& r, Diags& diags);

/// What the line pass saw of the dump's frame.
struct InputFrame {
  bool version_seen = false;   ///< a #[bbx N]# line
  bool any_section = false;    ///< at least one section opened
  bool end_seen = false;       ///< the #[end]# marker
  std::size_t lines = 0;
  std::size_t bytes = 0;
};

/// The end of a parse, after the section logs (parse_verdict.cpp): the cross-checks, whether the
/// input is a dump at all (a version line or a section; docs/dump-format.md section 3), the end
/// marker, and every diagnostic in line order (those without a line last).
void finish_parse(ParseResult& r, Diags& diags, const InputFrame& frame);

/// DiagFn (ring.hpp) reporting into `diags` for section s.
[[nodiscard]] DiagFn section_diag_fn(Diags& diags, SectionId s);

/// place_records for a section's records: records rejected there move from accepted to rejected
/// in the section's count; a section whose ring is unusable gets one inconsistent_header error
/// (`what` names its records) at the header line. end_line 0 = unclosed (the header line is used).
template <class T>
Placement place_section(std::vector<T>& recs, const NamedRecord& header,
                        const std::optional<RingGeometry>& ring, std::size_t end_line,
                        SectionCount& count, SectionId s, const char* what, Diags& diags) {
  Placement pl = place_records(recs, ring, end_line != 0 ? end_line : header.begin_line,
                               section_diag_fn(diags, s));
  count.accepted -= pl.rejected;
  count.rejected += pl.rejected;
  if (!pl.chronological && !recs.empty()) {
    diags.add(Severity::error, DiagKind::inconsistent_header, header.begin_line, s,
              "first_address", std::string("ring geometry incomplete or invalid: ") + what);
  }
  return pl;
}

}  // namespace bbx::parse::detail
