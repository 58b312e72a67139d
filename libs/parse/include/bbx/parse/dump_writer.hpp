#pragma once
// Emits the exact dump format (docs/dump-format.md) with checksums and section counts. Used by the
// tests, the benchmark's generated dump and the simulator; the firmware implements the same rules.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <bbx/parse/grammar.hpp>

namespace bbx::parse {

struct DumpWriterOptions {
  bool crlf = false;        ///< end lines with CR LF instead of LF
  bool checksums = true;    ///< false: emulate older firmware (no ` *HHHH`)
};

/// Appends to a caller-owned string. Counts the record lines of the open section and prints the
/// count on the end line. Misuse (record outside a section) throws std::logic_error.
class DumpWriter {
 public:
  explicit DumpWriter(std::string& out, DumpWriterOptions options = {});

  void version_line(int version = dump_format_version);
  void console_line(std::string_view text);
  void begin(SectionId section);
  /// `name value` record for a numeric field.
  void field(std::string_view name, std::int64_t value);
  /// `name text` record for a text field (empty text is written `-`).
  void field(std::string_view name, std::string_view text);
  /// m sample record: index, address, ax ay az gx gy gz hx hy hz.
  void imu_record(std::uint32_t index, std::uint32_t address, const std::array<std::int16_t, 9>& raw);
  /// g message record; text in gps_record_fields order from gps_first_text_field ("" -> `-`);
  /// mpu_address -1 = unknown.
  void gps_record(std::uint32_t index, std::uint32_t address, std::int64_t mpu_address,
                  const std::array<std::string_view, gps_text_field_count>& text);
  /// Any record payload (checksum and terminator added).
  void record(std::string_view payload);
  /// End line of the open section with its record count.
  void end();
  void end_marker();

  [[nodiscard]] std::size_t records_in_section() const { return records_; }

 private:
  void terminate();
  std::string& out_;
  DumpWriterOptions options_;
  char open_ = 0;
  std::size_t records_ = 0;
  std::string scratch_;
};

}  // namespace bbx::parse
