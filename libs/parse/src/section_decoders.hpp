#pragma once
// Internal: decoders of one record line's payload (checksum suffix already verified and removed)
// for each section kind (docs/dump-format.md sections 5-7 and 13). Each returns true if the line was
// accepted; a rejected line has been reported. A new record layout (a new format version) is a new
// decoder here, dispatched by section_machine.cpp. Not installed.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <bbx/parse/grammar.hpp>
#include <bbx/parse/records.hpp>

#include "parse_state.hpp"

namespace bbx::parse::detail {

/// `name value` line of f, l or an m/g header into `rec` (checks type, range, duplicates, order).
bool decode_named_field(NamedRecord& rec, SectionId s, std::string_view payload, std::size_t line,
                        bool checked, SectionProgress& progress, Diags& diags);

/// m sample record (imu_record_fields) appended to `out` as raw counts; SI values are filled in
/// later (imu_log.cpp). `limit` is the end of the whole input (the fast path may read up to it).
bool decode_imu_record(std::string_view payload, const char* limit, std::size_t line, bool checked,
                       SectionProgress& progress, std::vector<imu::ImuSample>& out, Diags& diags);

inline constexpr std::size_t imu_fields = imu_record_fields.size();

/// Fast path of decode_imu_record: one scan of a well-formed sample line (11 strict decimals,
/// single spaces, the ranges of imu_record_fields). false = not taken (the checked path decides).
bool imu_fields_fast(std::string_view payload, const char* limit,
                     std::array<std::int64_t, imu_fields>& values) noexcept;

/// g message record (gps_record_fields; format 2: + gps_record_fields_v2, the sample stamps)
/// appended to `out` with its raw text fields.
bool decode_gps_record(std::string_view payload, std::size_t line, bool checked,
                       SectionProgress& progress, std::vector<GpsRecord>& out, Diags& diags);

/// e event-table record (event_record_fields, format 2, docs/dump-format.md 13) appended to `out`.
bool decode_event_record(std::string_view payload, std::size_t line,
                         SectionProgress& progress, std::vector<EventRecord>& out, Diags& diags);

// Pieces shared by the decoders (record_fields.cpp).

struct RecordPayload {
  std::string_view text;  ///< the line without its checksum suffix
  bool checked = false;   ///< the line carried a valid checksum
};

/// Checks every record line gets before its decoder: length, printable bytes, checksum suffix.
/// nullopt (reported as an error) if the line is rejected.
[[nodiscard]] std::optional<RecordPayload> check_record_line(std::string_view line,
                                                             std::size_t line_no, SectionId s,
                                                             Diags& diags);

/// Splits on single spaces into exactly tok.size() tokens; reports field_count otherwise.
bool split_tokens(std::string_view payload, std::span<std::string_view> tok, SectionId s,
                  std::size_t line, Diags& diags);

/// Parses the numeric tokens of a positional record against their grammar rows; reports the
/// first bad one (not_a_number / out_of_range) and returns false.
bool parse_numeric_tokens(std::span<const std::string_view> tok, std::span<const FieldSpec> spec,
                          std::span<std::int64_t> values, SectionId s, std::size_t line,
                          Diags& diags);

/// Checks tok[first..] against the text/token rows spec[first..]; reports the first bad one
/// (bad_text) and returns false.
bool check_text_tokens(std::span<const std::string_view> tok, std::span<const FieldSpec> spec,
                       std::size_t first, SectionId s, std::size_t line, Diags& diags);

/// Why a text/token value is invalid, or "" if it is fine.
[[nodiscard]] std::string text_problem(const FieldSpec& spec, std::string_view value);

/// Counts a data record and warns once per section if it comes before all header fields.
void note_record_order(SectionProgress& progress, std::size_t header_size, SectionId s,
                       std::size_t line, Diags& diags);

}  // namespace bbx::parse::detail
