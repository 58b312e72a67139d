// The dump parser's state machine (docs/dump-format.md sections 3 and 8): one pass over the lines
// (framing.hpp), sections opened and closed, every line counted, record lines checked (length,
// bytes, checksum) and handed to their section's decoder (section_decoders.hpp); after the input,
// the section logs are finished (section_logs.hpp). Never throws on content.
#include <bbx/parse/dump.hpp>
#include <bbx/platform/huge_pages.hpp>
#include <bbx/platform/sha256.hpp>

#include <algorithm>
#include <array>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "decimal.hpp"
#include "framing.hpp"
#include "lex.hpp"
#include "parse_state.hpp"
#include "section_decoders.hpp"
#include "section_logs.hpp"

namespace bbx::parse {
namespace {

using detail::CrcStatus;
using detail::LineKind;
using detail::NumStatus;

std::size_t sidx(SectionId s) { return static_cast<std::size_t>(s); }
bool is_lower(char c) { return c >= 'a' && c <= 'z'; }

class Parser {
 public:
  Parser(std::string_view input, ParseResult& r) : in_(input), r_(r), diags_(r) {}
  /// The parser owns `input` and may release the memory of lines it has passed.
  Parser(std::string& input, ParseResult& r) : Parser(std::string_view(input), r) {
    owned_ = input.data();
    released_ = owned_;
  }

  void run() {
    r_.factory.spec = factory_fields;
    r_.poweron.spec = poweron_fields;
    r_.imu.header.spec = imu_header_fields;
    r_.gps.header.spec = gps_header_fields;
    r_.health.spec = health_fields;
    r_.events.header.spec = event_header_fields;
    const std::size_t no = detail::for_each_line(
        in_, [this](std::string_view t, std::size_t n, std::size_t offset) {
          line_offset_ = offset;
          // Nothing before the current line is read again (records keep copies, never views):
          // an owned input is released behind the scan, so it and the samples are never both
          // whole in memory.
          constexpr std::size_t release_step = std::size_t{8} << 20;
          if (owned_ != nullptr) {
            const auto behind = static_cast<std::size_t>(owned_ + offset - released_);
            if (behind >= release_step) released_ = platform::release_pages(released_, behind);
          }
          line(t, n);
        });
    end_of_input(no);
  }

 private:
  void diag(Severity sev, DiagKind kind, std::size_t line_no, std::string section,
            std::string field, std::string msg) {
    diags_.add(sev, kind, line_no, std::move(section), std::move(field), std::move(msg));
  }
  static std::string sname(SectionId s) { return std::string(1, section_letter(s)); }

  void end_of_input(std::size_t no) {
    if (!in_.empty() && in_.back() != '\n') {
      diag(Severity::warning, DiagKind::no_final_newline, no, open_ ? sname(*open_) : "", "",
           "the last line has no line terminator: the dump may be truncated mid-line");
    }
    if (unknown_ != 0) {  // an error: its lines are lost (docs/dump-format.md section 3)
      diag(Severity::error, DiagKind::unclosed_section, no, std::string(1, unknown_), "",
           fmt::format("unknown section '{}' opened at line {} not closed at end of input: its "
                       "lines were skipped (a damaged begin line?)",
                       unknown_, open_line_));
      unknown_ = 0;
    }
    if (open_) {
      diag(Severity::error, DiagKind::unclosed_section, no, sname(*open_), "",
           fmt::format("section {} opened at line {} not closed at end of input (truncated?)",
                       section_letter(*open_), open_line_));
      close_section(no, std::nullopt, false);
    }
    std::optional<std::int64_t> trigger_pos;
    if (seen_[sidx(SectionId::m)]) {
      trigger_pos = detail::finish_imu(r_, std::move(imu_), end_line_of_[sidx(SectionId::m)], diags_);
    }
    if (seen_[sidx(SectionId::g)]) {
      detail::finish_gps(r_, std::move(gps_), end_line_of_[sidx(SectionId::g)], trigger_pos, diags_);
    }
    if (seen_[sidx(SectionId::e)]) detail::finish_events(r_, std::move(events_), diags_);
    detail::finish_parse(r_, diags_, {version_seen_, std::any_of(seen_.begin(), seen_.end(), [](bool b) { return b; }),
                                      end_seen_, no, in_.size()});
  }

  void line(std::string_view t, std::size_t no) {
    ++r_.counts.total_lines;
    if (end_seen_ && !open_ && unknown_ == 0) {  // after #[end]#: console text (section 3)
      ++r_.counts.console;
      return;
    }
    const LineKind kind = detail::classify(t);
    const bool interrupts =
        kind == LineKind::version || kind == LineKind::begin || kind == LineKind::end_marker;
    if (unknown_ != 0) {
      if (kind == LineKind::end_line && t[0] == unknown_) {
        ++r_.counts.structural;
        unknown_ = 0;
        return;
      }
      if (!interrupts) {
        ++r_.counts.unknown;
        return;
      }
      diag(Severity::error, DiagKind::unclosed_section, no, std::string(1, unknown_), "",
           fmt::format("unknown section '{}' opened at line {} not closed before this line: its "
                       "lines were skipped (a damaged begin line?)",
                       unknown_, open_line_));
      unknown_ = 0;
    }
    if (open_ && interrupts) {
      diag(Severity::error, DiagKind::unclosed_section, no, sname(*open_), "",
           fmt::format("section {} opened at line {} not closed before this line (missing {}]#)",
                       section_letter(*open_), open_line_, section_letter(*open_)));
      close_section(no, std::nullopt, false);
    }
    switch (kind) {
      case LineKind::blank:
        if (open_) {
          ++r_.counts.of(*open_).blank;
        } else {
          ++r_.counts.console;
        }
        return;
      case LineKind::version:
        ++r_.counts.structural;
        if (version_seen_) {
          diag(Severity::warning, DiagKind::duplicate_version, no, "", "",
               fmt::format("second version line (first at line {})", version_line_));
          return;
        }
        version_seen_ = true;
        version_line_ = no;
        detail::read_version_line(t, no, r_.format_version, diags_);
        return;
      case LineKind::end_marker:
        ++r_.counts.structural;
        if (end_seen_) {
          diag(Severity::warning, DiagKind::stray_end, no, "", "",
               fmt::format("second end-of-dump marker (first at line {})", end_line_));
        } else {
          end_seen_ = true;
          end_line_ = no;
        }
        return;
      case LineKind::begin: {
        ++r_.counts.structural;
        const auto s = section_from_letter(t[2]);
        if (s) {
          open_section(*s, no);
        } else {
          diag(Severity::warning, DiagKind::unknown_section, no, std::string(1, t[2]), "",
               fmt::format("unknown section '{}': its lines are skipped (counted as unknown)",
                           t[2]));
          unknown_ = t[2];
          open_line_ = no;
        }
        return;
      }
      case LineKind::end_line:
        if (open_ && t[0] == section_letter(*open_)) {
          ++r_.counts.structural;
          end_section_line(t, no);
          return;
        }
        if (!open_) {
          ++r_.counts.structural;
          diag(Severity::warning, DiagKind::stray_end, no, std::string(1, t[0]), "",
               fmt::format("end line '{}]#' outside section {}", t[0], t[0]));
          return;
        }
        break;  // another letter's end inside a section: a bad record line
      case LineKind::other:
        break;
    }
    if (open_) {
      record_line(t, no);
      return;
    }
    ++r_.counts.console;
    detail::check_console_line(t, no, diags_);
  }

  bool damaged_structure(std::string_view t, std::size_t no) {
    return detail::report_damaged_structure(t, no, open_ ? sname(*open_) : "", diags_);
  }

  void open_section(SectionId s, std::size_t no) {
    if (!version_seen_ && !no_version_reported_) {
      no_version_reported_ = true;
      diag(Severity::warning, DiagKind::no_version, no, sname(s), "",
           fmt::format("section {} before any version line; parsed as format version {}",
                       section_letter(s), dump_format_version));
    }
    open_ = s;
    open_line_ = no;
    progress_ = {};
    if (seen_[sidx(s)]) {
      open_dup_ = true;
      diag(Severity::error, DiagKind::duplicate_section, no, sname(s), "",
           fmt::format("section {} appears again (first at line {}): all its lines are rejected",
                       section_letter(s), seen_line_[sidx(s)]));
      return;
    }
    open_dup_ = false;
    if (s == SectionId::m) {
      // A sample line is at least ~24 bytes; most are ~60: reserve once for the common case.
      imu_.reserve((in_.size() - std::min(in_.size(), line_offset_)) / 48);
      platform::advise_huge_pages(imu_.data(), imu_.capacity() * sizeof(imu::ImuSample));
    }
    seen_[sidx(s)] = true;
    seen_line_[sidx(s)] = no;
    r_.counts.of(s).present = true;
    NamedRecord& rec = detail::named_record(r_, s);
    // A format-2 dump appends fields to some tables (docs/dump-format.md 13); an unsupported
    // version is parsed as version 1.
    const int v = r_.format_version >= 1 && r_.format_version <= dump_format_latest
                      ? r_.format_version
                      : dump_format_version;
    rec.spec = named_fields(s, v);
    progress_.format_version = v;
    progress_.header_size = rec.spec.size();
    rec.present = true;
    rec.begin_line = no;
    rec.values.assign(rec.spec.size(), std::nullopt);
  }

  void end_section_line(std::string_view t, std::size_t no) {
    const SectionId s = *open_;
    if (t.size() == 3) {
      diag(Severity::warning, DiagKind::no_count, no, sname(s), "count",
           "end line without record count (older firmware): count not verified");
      close_section(no, std::nullopt, true);
      return;
    }
    const detail::CrcSplit crc = detail::split_checksum(t);
    if (crc.status == CrcStatus::mismatch || crc.status == CrcStatus::malformed) {
      diag(Severity::error, DiagKind::bad_checksum, no, sname(s), "count",
           crc.status == CrcStatus::mismatch
               ? fmt::format("end line checksum mismatch (line says {:04X}, computed {:04X}): "
                             "count not trusted",
                             crc.declared, crc.computed)
               : std::string("end line has a malformed checksum suffix: count not trusted"));
      close_section(no, std::nullopt, true);
      return;
    }
    if (crc.status == CrcStatus::absent) {
      diag(Severity::warning, DiagKind::no_checksum, no, sname(s), "count",
           "end line without checksum");
    }
    std::optional<std::uint64_t> declared;
    std::int64_t v = 0;
    const std::string_view p = crc.payload;
    if (p.size() < 5 || p[3] != ' ' ||
        detail::parse_typed(p.substr(4), FieldType::u32, v) != NumStatus::ok) {
      diag(Severity::error, DiagKind::not_a_number, no, sname(s), "count",
           fmt::format("end line count is not a decimal number: '{}'", p.substr(3)));
    } else {
      declared = static_cast<std::uint64_t>(v);
    }
    close_section(no, declared, true);
  }

  void close_section(std::size_t no, std::optional<std::uint64_t> declared, bool by_end_line) {
    const SectionId s = *open_;
    SectionCount& c = r_.counts.of(s);
    open_.reset();
    if (open_dup_) {
      open_dup_ = false;
      return;
    }
    if (declared && *declared != c.lines) {
      diag(Severity::error, DiagKind::count_mismatch, no, sname(s), "count",
           fmt::format("end line declares {} record line(s), the section has {}: lines were "
                       "lost, added or merged",
                       *declared, c.lines));
    }
    c.declared = declared;
    NamedRecord& rec = detail::named_record(r_, s);
    rec.end_line = by_end_line ? no : 0;
    for (std::size_t i = 0; i < rec.spec.size(); ++i) {
      if (!rec.values[i]) {
        diag(Severity::error, DiagKind::missing_field, no, sname(s), std::string(rec.spec[i].name),
             fmt::format("field {} ({}) missing from section {}", rec.spec[i].name,
                         rec.spec[i].defs_h, section_letter(s)));
      }
    }
    end_line_of_[sidx(s)] = no;
  }

  // Checks common to every record line, then the section's decoder.
  void record_line(std::string_view t, std::size_t no) {
    const SectionId s = *open_;
    SectionCount& c = r_.counts.of(s);
    ++c.lines;
    if (open_dup_) {
      ++c.rejected;
      diag(Severity::error, DiagKind::duplicate_section, no, sname(s), "",
           fmt::format("line of the duplicate section {} opened at line {} (first at line {}): "
                       "rejected",
                       section_letter(s), open_line_, seen_line_[sidx(s)]));
      return;
    }
    if (damaged_structure(t, no)) {
      ++c.rejected;
      return;
    }
    const auto payload = detail::check_record_line(t, no, s, diags_);
    if (!payload) {
      ++c.rejected;
      return;
    }
    const bool checked = payload->checked;
    const std::string_view p = payload->text;
    bool ok = false;
    if (s == SectionId::f || s == SectionId::l || s == SectionId::h ||
        (!p.empty() && is_lower(p[0]))) {
      ok = detail::decode_named_field(detail::named_record(r_, s), s, p, no, checked, progress_,
                                      diags_);
    } else if (s == SectionId::m) {
      ok = detail::decode_imu_record(p, in_.data() + in_.size(), no, checked, progress_, imu_,
                                     diags_);
    } else if (s == SectionId::g) {
      ok = detail::decode_gps_record(p, no, checked, progress_, gps_, diags_);
    } else {
      ok = detail::decode_event_record(p, no, progress_, events_, diags_);
    }
    if (!ok) {
      ++c.rejected;
      return;
    }
    ++c.accepted;
    if (!checked) {
      diag(Severity::warning, DiagKind::no_checksum, no, sname(s), "",
           "record line without checksum (older firmware): accepted, flagged");
    }
  }

  std::string_view in_;
  ParseResult& r_;
  detail::Diags diags_;
  std::optional<SectionId> open_;
  bool open_dup_ = false;
  char unknown_ = 0;  ///< letter of an open unknown section, 0 if none
  std::size_t open_line_ = 0;
  detail::SectionProgress progress_;
  std::array<bool, all_sections.size()> seen_{};
  std::array<std::size_t, all_sections.size()> seen_line_{};
  std::array<std::size_t, all_sections.size()> end_line_of_{};
  bool version_seen_ = false;
  std::size_t version_line_ = 0;
  bool no_version_reported_ = false;
  bool end_seen_ = false;
  std::size_t end_line_ = 0;
  std::size_t line_offset_ = 0;
  char* owned_ = nullptr;     ///< the input, if the parser owns it
  char* released_ = nullptr;  ///< owned input before this is released
  std::vector<imu::ImuSample> imu_;
  std::vector<GpsRecord> gps_;
  std::vector<EventRecord> events_;
};

}  // namespace

ParseResult parse_dump(std::string_view bytes, const ParseOptions& options) {
  ParseResult r;
  r.source_name = options.source_name;
  r.input_bytes = bytes.size();
  r.input_sha256 = options.input_sha256.empty() ? platform::sha256_hex(bytes) : options.input_sha256;
  Parser(bytes, r).run();
  return r;
}

ParseResult parse_dump_owned(std::string&& bytes, const ParseOptions& options) {
  ParseResult r;
  r.source_name = options.source_name;
  r.input_bytes = bytes.size();
  r.input_sha256 = options.input_sha256.empty() ? platform::sha256_hex(bytes) : options.input_sha256;
  std::string owned = std::move(bytes);
  Parser(owned, r).run();
  return r;
}

}  // namespace bbx::parse
