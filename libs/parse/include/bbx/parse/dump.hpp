#pragma once
// Public entry point of libs/parse: verify and decode a whole black-box serial dump
// (docs/dump-format.md). The checksum and count checks always run; every input line is either used
// or reported. Stable API: calib, fusion, sim and bbx-parse depend on it.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <bbx/parse/diagnostic.hpp>
#include <bbx/parse/grammar.hpp>
#include <bbx/parse/records.hpp>

namespace bbx::parse {

struct SectionCount {
  bool present = false;
  std::size_t lines = 0;       ///< non-empty lines between begin and end (= accepted + rejected)
  std::size_t accepted = 0;
  std::size_t rejected = 0;
  std::size_t blank = 0;       ///< empty lines inside the section (ignored)
  std::optional<std::uint64_t> declared;  ///< count printed on the end line
};

/// Line accounting, docs/dump-format.md section 8: total_lines is the sum of all other buckets.
struct Counts {
  std::size_t total_lines = 0;
  std::size_t structural = 0;
  std::size_t console = 0;
  std::size_t unknown = 0;
  SectionCount f, l, m, g, h, e;
  [[nodiscard]] const SectionCount& of(SectionId s) const;
  [[nodiscard]] SectionCount& of(SectionId s);
};

struct ParseResult {
  std::string source_name;             ///< file name used in diagnostics ("-" for stdin)
  std::string input_sha256;            ///< SHA-256 of the exact input bytes, lower-case hex
  std::uint64_t input_bytes = 0;
  bool is_dump = false;                ///< a version line or a section was found
  bool version_line_seen = false;
  int format_version = dump_format_version;  ///< declared (or assumed) version
  bool end_marker_seen = false;
  NamedRecord factory;                 ///< section f (factory_fields)
  NamedRecord poweron;                 ///< section l (poweron_fields)
  ImuLog imu;                          ///< section m
  GpsLog gps;                          ///< section g
  NamedRecord health;                  ///< section h (format 2, health_fields)
  EventLog events;                     ///< section e (format 2)
  Counts counts;
  std::vector<Diagnostic> diagnostics; ///< in input order (whole-input ones last); at most
                                       ///< max_listed_diagnostics, then one not_listed per kind
  std::size_t unlisted_errors = 0;     ///< errors beyond the listing cap (counted, not listed)
  std::size_t unlisted_warnings = 0;

  /// All errors / warnings found, listed or not (not_listed summaries excluded).

  [[nodiscard]] std::size_t error_count() const;
  [[nodiscard]] std::size_t warning_count() const;
};

struct ParseOptions {
  std::string source_name = "-";       ///< name to report in diagnostics
  /// SHA-256 (lower-case hex) of exactly the bytes passed to parse_dump, when the caller already
  /// has it (bbx::io::Input::sha256 is computed on read); empty: parse_dump computes it. Saves
  /// hashing the input twice (~4 % of a bbx-parse run).
  std::string input_sha256;
};

/// Parse a dump held in memory. Never throws on bad content: bad content becomes diagnostics.
[[nodiscard]] ParseResult parse_dump(std::string_view bytes, const ParseOptions& options = {});
/// The same result, taking the input over: the memory of lines already parsed is returned to the
/// system during the parse (peak memory about the samples plus a few MiB instead of the input
/// plus the samples). `bytes` is left empty.
[[nodiscard]] ParseResult parse_dump_owned(std::string&& bytes, const ParseOptions& options = {});

/// Raised when an input cannot be read (the content itself never raises).
class ReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Read a whole file's bytes. Throws ReadError with the path and the OS reason.
[[nodiscard]] std::string read_file_bytes(const std::filesystem::path& path);

/// read_file_bytes + parse_dump with source_name = path.
[[nodiscard]] ParseResult parse_dump_file(const std::filesystem::path& path);

}  // namespace bbx::parse
