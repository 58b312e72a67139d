// The dump parser: one pass over the lines (docs/dump-format.md), a state machine over sections,
// then ring unrolling and SI conversion per section. Never throws on content.
#include <bbx/parse/dump.hpp>
#include <bbx/imu/decode.hpp>
#include <bbx/parse/sha256.hpp>

#include <algorithm>
#include <cstdint>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

#include <fmt/format.h>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "format2.hpp"
#include "gps_decode.hpp"
#include "lex.hpp"
#include "ring.hpp"

namespace bbx::parse {
namespace {

using detail::CrcStatus;
using detail::NumStatus;

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

std::size_t sidx(SectionId s) { return static_cast<std::size_t>(s); }
std::string sname(SectionId s) { return std::string(1, section_letter(s)); }

bool is_lower(char c) { return c >= 'a' && c <= 'z'; }

enum class LineKind { blank, version, begin, end_marker, end_line, other };

LineKind classify(std::string_view t) {
  if (t.empty()) return LineKind::blank;
  if (t[0] != '#' && (t.size() < 3 || t[1] != ']')) return LineKind::other;  // fast: data lines
  if (t.size() >= 5 && t.substr(0, 5) == "#[bbx") return LineKind::version;
  if (t == "#[end]#") return LineKind::end_marker;
  if (t.size() == 3 && t[0] == '#' && t[1] == '[' && is_lower(t[2])) return LineKind::begin;
  if (t.size() >= 3 && is_lower(t[0]) && t[1] == ']' && t[2] == '#') return LineKind::end_line;
  return LineKind::other;
}

std::string describe_byte(std::string_view t) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto u = static_cast<unsigned char>(t[i]);
    if (u < 0x20u || u > 0x7Eu) return fmt::format("byte 0x{:02X} at column {}", u, i + 1);
  }
  return "no bad byte";
}

// Large sample buffers are written once per parse; on Linux ask for transparent huge pages so the
// kernel does not fault them in 4 KiB at a time (a hint only: no effect if THP is off).
void advise_huge_pages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  if (bytes < 4 * huge) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t a = (begin + huge - 1) & ~(huge - 1);
  const std::uintptr_t e = (begin + bytes) & ~(huge - 1);
  if (e > a) (void)madvise(reinterpret_cast<void*>(a), e - a, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

class Parser {
 public:
  Parser(std::string_view input, ParseResult& r) : in_(input), r_(r) {}

  void run() {
    r_.factory.spec = factory_fields;
    r_.poweron.spec = poweron_fields;
    r_.imu.header.spec = imu_header_fields;
    r_.gps.header.spec = gps_header_fields;
    r_.health.spec = health_fields;
    r_.events.header.spec = event_header_fields;
    std::size_t pos = 0;
    std::size_t no = 0;
    while (pos < in_.size()) {
      const void* nl = std::memchr(in_.data() + pos, '\n', in_.size() - pos);
      const std::size_t end =
          nl == nullptr ? in_.size()
                        : static_cast<std::size_t>(static_cast<const char*>(nl) - in_.data());
      std::string_view t = in_.substr(pos, end - pos);
      if (!t.empty() && t.back() == '\r') t.remove_suffix(1);
      ++no;
      line_offset_ = pos;
      line(t, no);
      pos = end + 1;
    }
    if (!in_.empty() && in_.back() != '\n') {
      diag(Severity::warning, DiagKind::no_final_newline, no, open_ ? sname(*open_) : "", "",
           "the last line has no line terminator: the dump may be truncated mid-line");
    }
    if (unknown_ != 0) {
      diag(Severity::warning, DiagKind::unclosed_section, no, std::string(1, unknown_), "",
           fmt::format("unknown section '{}' opened at line {} not closed at end of input",
                       unknown_, open_line_));
      unknown_ = 0;
    }
    if (open_) {
      diag(Severity::error, DiagKind::unclosed_section, no, sname(*open_), "",
           fmt::format("section {} opened at line {} not closed at end of input (truncated?)",
                       section_letter(*open_), open_line_));
      close_section(no, std::nullopt, false);
    }
    if (seen_[sidx(SectionId::m)]) finish_imu();
    if (seen_[sidx(SectionId::g)]) finish_gps();
    if (seen_[sidx(SectionId::e)]) detail::finish_events(r_.events, diag_fn(SectionId::e));
    cross_checks();
    r_.is_dump = version_seen_ || std::any_of(seen_.begin(), seen_.end(), [](bool b) { return b; });
    if (!r_.is_dump) {
      diag(Severity::error, DiagKind::not_a_dump, 0, "", "",
           in_.empty() ? std::string("empty input: not a dump")
                       : fmt::format("no version line and no section in {} line(s), {} byte(s): "
                                     "not a dump",
                                     no, in_.size()));
    } else if (!end_seen_) {
      diag(Severity::warning, DiagKind::no_end_marker, 0, "", "",
           "no end-of-dump marker #[end]#: the dump may be truncated");
    }
    r_.version_line_seen = version_seen_;
    r_.end_marker_seen = end_seen_;
    std::stable_sort(r_.diagnostics.begin(), r_.diagnostics.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                       const std::size_t la = a.line == 0 ? std::numeric_limits<std::size_t>::max()
                                                          : a.line;
                       const std::size_t lb = b.line == 0 ? std::numeric_limits<std::size_t>::max()
                                                          : b.line;
                       return la < lb;
                     });
  }

 private:
  void diag(Severity sev, DiagKind kind, std::size_t line_no, std::string section,
            std::string field, std::string msg) {
    r_.diagnostics.push_back(
        Diagnostic{sev, kind, line_no, std::move(section), std::move(field), std::move(msg)});
  }

  NamedRecord& named(SectionId s) {
    switch (s) {
      case SectionId::f: return r_.factory;
      case SectionId::l: return r_.poweron;
      case SectionId::m: return r_.imu.header;
      case SectionId::g: return r_.gps.header;
      case SectionId::h: return r_.health;
      case SectionId::e: return r_.events.header;
    }
    return r_.factory;
  }

  void line(std::string_view t, std::size_t no) {
    ++r_.counts.total_lines;
    const LineKind kind = classify(t);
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
      diag(Severity::warning, DiagKind::unclosed_section, no, std::string(1, unknown_), "",
           fmt::format("unknown section '{}' opened at line {} not closed before this line",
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
        version_line(t, no);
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
    if (!detail::all_printable(t)) {
      diag(Severity::warning, DiagKind::binary_bytes, no, "", "",
           fmt::format("console text with non-printable bytes ({})", describe_byte(t)));
    }
  }

  void version_line(std::string_view t, std::size_t no) {
    if (version_seen_) {
      diag(Severity::warning, DiagKind::duplicate_version, no, "", "",
           fmt::format("second version line (first at line {})", version_line_));
      return;
    }
    version_seen_ = true;
    version_line_ = no;
    std::int64_t v = 0;
    const bool shaped = t.size() > 8 && t.substr(0, 6) == "#[bbx " && t.substr(t.size() - 2) == "]#";
    if (!shaped || detail::parse_decimal(t.substr(6, t.size() - 8), v) != NumStatus::ok) {
      diag(Severity::error, DiagKind::bad_version, no, "", "",
           fmt::format("malformed version line (expected '#[bbx {}]#'); parsed as version {}",
                       dump_format_version, dump_format_version));
      return;
    }
    if (v < dump_format_version || v > dump_format_latest) {
      diag(Severity::error, DiagKind::bad_version, no, "", "",
           fmt::format("unsupported format version {}; parsed as version {}", v,
                       dump_format_version));
      r_.format_version = v > 0 && v < 1000000 ? static_cast<int>(v) : -1;
      return;
    }
    r_.format_version = static_cast<int>(v);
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
    last_field_ = -1;
    header_fields_seen_ = 0;
    records_seen_ = 0;
    order_warned_ = false;
    before_header_warned_ = false;
    SectionCount& c = r_.counts.of(s);
    if (seen_[sidx(s)]) {
      open_dup_ = true;
      dup_lines_ = 0;
      diag(Severity::error, DiagKind::duplicate_section, no, sname(s), "",
           fmt::format("section {} appears again (first at line {}): all its lines are rejected",
                       section_letter(s), seen_line_[sidx(s)]));
      return;
    }
    open_dup_ = false;
    // A sample line is at least ~24 bytes; most are ~60: reserve once for the common case.
    if (s == SectionId::m) {
      imu_.reserve((in_.size() - std::min(in_.size(), line_offset_)) / 48);
      advise_huge_pages(imu_.data(), imu_.capacity() * sizeof(imu::ImuSample));
    }
    seen_[sidx(s)] = true;
    seen_line_[sidx(s)] = no;
    c.present = true;
    NamedRecord& rec = named(s);
    rec.spec = named_fields(s, version2() ? 2 : 1);  // format 2 appends fields (dump-format 13)
    rec.present = true;
    rec.begin_line = no;
    rec.values.assign(rec.spec.size(), std::nullopt);
  }

  void end_section_line(std::string_view t, std::size_t no) {
    const SectionId s = *open_;
    std::optional<std::uint64_t> declared;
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
    if (open_dup_) {
      if (dup_lines_ > 0) {
        diag(Severity::error, DiagKind::duplicate_section, no, sname(s), "",
             fmt::format("{} line(s) of the duplicate section {} (lines {} .. {}) rejected",
                         dup_lines_, section_letter(s), open_line_ + 1, no - 1));
      }
      open_.reset();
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
    NamedRecord& rec = named(s);
    rec.end_line = by_end_line ? no : 0;
    for (std::size_t i = 0; i < rec.spec.size(); ++i) {
      if (!rec.values[i]) {
        diag(Severity::error, DiagKind::missing_field, no, sname(s), std::string(rec.spec[i].name),
             fmt::format("field {} ({}) missing from section {}", rec.spec[i].name,
                         rec.spec[i].defs_h, section_letter(s)));
      }
    }
    if (s == SectionId::m) imu_end_line_ = no;
    if (s == SectionId::g) gps_end_line_ = no;
    open_.reset();
  }

  void record_line(std::string_view t, std::size_t no) {
    const SectionId s = *open_;
    SectionCount& c = r_.counts.of(s);
    ++c.lines;
    if (open_dup_) {
      ++c.rejected;
      ++dup_lines_;
      return;
    }
    const auto reject = [&](DiagKind k, std::string field, std::string msg) {
      diag(Severity::error, k, no, sname(s), std::move(field), std::move(msg));
      ++c.rejected;
    };
    if (t.size() > max_record_line_bytes) {
      reject(DiagKind::line_too_long, "",
             fmt::format("record line of {} bytes (limit {}): rejected", t.size(),
                         max_record_line_bytes));
      return;
    }
    if (!detail::all_printable(t)) {
      reject(DiagKind::binary_bytes, "",
             fmt::format("non-printable {} in a record line: rejected", describe_byte(t)));
      return;
    }
    const detail::CrcSplit crc = detail::split_checksum(t);
    if (crc.status == CrcStatus::mismatch) {
      reject(DiagKind::bad_checksum, "",
             fmt::format("checksum mismatch (line says {:04X}, computed {:04X}): rejected",
                         crc.declared, crc.computed));
      return;
    }
    if (crc.status == CrcStatus::malformed) {
      reject(DiagKind::bad_checksum, "", "malformed checksum suffix (expected ' *HHHH'): rejected");
      return;
    }
    const bool checked = crc.status == CrcStatus::ok;
    const std::string_view p = crc.payload;
    bool ok = false;
    if (s == SectionId::f || s == SectionId::l || s == SectionId::h ||
        (!p.empty() && is_lower(p[0]))) {
      ok = named_field(s, p, no, checked);
    } else if (s == SectionId::e) {
      ok = detail::decode_event_record(p, no, diag_fn(SectionId::e), r_.events.records.emplace_back());
      if (ok) {
        note_record_order(SectionId::e, no);
      } else {
        r_.events.records.pop_back();
      }
    } else if (s == SectionId::m) {
      ok = imu_record(p, no, checked);
    } else {
      ok = gps_record(p, no, checked);
    }
    if (ok) {
      ++c.accepted;
      if (!checked) {
        diag(Severity::warning, DiagKind::no_checksum, no, sname(s), "",
             "record line without checksum (older firmware): accepted, flagged");
      }
    } else {
      ++c.rejected;
    }
  }

  // Validates a text/token value; returns an empty string if fine, else the reason.
  static std::string text_problem(const FieldSpec& spec, std::string_view v) {
    if (v.empty()) return "empty value (write '-' for empty)";
    if (v.size() > spec.max_len) {
      return fmt::format("{} characters, at most {} allowed", v.size(), spec.max_len);
    }
    if (spec.type == FieldType::token &&
        v.find_first_of(" ,") != std::string_view::npos) {
      return "space or ',' inside a token";
    }
    if (v.front() == ' ' || v.back() == ' ') return "leading or trailing space";
    if (v.find('*') != std::string_view::npos) return "'*' inside a value";
    return {};
  }

  bool named_field(SectionId s, std::string_view p, std::size_t no, bool checked) {
    NamedRecord& rec = named(s);
    const std::size_t sp = p.find(' ');
    if (sp == std::string_view::npos || sp == 0) {
      diag(Severity::error, DiagKind::field_count, no, sname(s), "",
           fmt::format("expected 'name value', got '{}': rejected", p.substr(0, 40)));
      return false;
    }
    const std::string_view name = p.substr(0, sp);
    const std::string_view value = p.substr(sp + 1);
    const auto idx = field_index(rec.spec, name);
    if (!idx) {
      diag(Severity::warning, DiagKind::unknown_field, no, sname(s), std::string(name.substr(0, 40)),
           fmt::format("unknown field '{}' in section {}: rejected", name.substr(0, 40),
                       section_letter(s)));
      return false;
    }
    const FieldSpec& spec = rec.spec[*idx];
    if (rec.values[*idx]) {
      diag(Severity::error, DiagKind::duplicate_field, no, sname(s), std::string(name),
           fmt::format("field {} repeated (first at line {}): rejected", name,
                       rec.values[*idx]->line));
      return false;
    }
    FieldValue fv;
    fv.text = std::string(value);
    fv.checksummed = checked;
    fv.line = no;
    if (int_range(spec.type)) {
      const NumStatus st = detail::parse_typed(value, spec.type, fv.number);
      if (st != NumStatus::ok) {
        diag(Severity::error,
             st == NumStatus::not_a_number ? DiagKind::not_a_number : DiagKind::out_of_range, no,
             sname(s), std::string(name),
             st == NumStatus::not_a_number
                 ? fmt::format("field {}: '{}' is not a decimal integer: rejected", name, value)
                 : fmt::format("field {}: {} outside type {}: rejected", name, value,
                               type_name(spec)));
        return false;
      }
    } else {
      const std::string why = text_problem(spec, value);
      if (!why.empty()) {
        diag(Severity::error, DiagKind::bad_text, no, sname(s), std::string(name),
             fmt::format("field {}: {}: rejected", name, why));
        return false;
      }
    }
    if (spec.type == FieldType::code && fv.number != code_yes && fv.number != code_no) {
      diag(Severity::warning, DiagKind::invalid_code, no, sname(s), std::string(name),
           fmt::format("field {}: {} is neither COD_SIM 21331 nor COD_NAO 20046 (kept raw)", name,
                       fv.number));
    }
    const auto i = static_cast<long long>(*idx);
    if (i < last_field_ && !order_warned_) {
      order_warned_ = true;
      diag(Severity::warning, DiagKind::field_order, no, sname(s), std::string(name),
           fmt::format("field {} out of table order (accepted)", name));
    }
    last_field_ = std::max(last_field_, i);
    if (records_seen_ > 0 && !before_header_warned_) {
      before_header_warned_ = true;
      diag(Severity::warning, DiagKind::record_before_header, no, sname(s), std::string(name),
           fmt::format("header field {} after data records (accepted)", name));
    }
    rec.values[*idx] = std::move(fv);
    ++header_fields_seen_;
    return true;
  }

  // Splits on single spaces into exactly n tokens; reports field_count otherwise.
  template <std::size_t N>
  bool split_tokens(std::string_view p, std::array<std::string_view, N>& tok, SectionId s,
                    std::size_t no) {
    std::size_t k = 0;
    std::size_t start = 0;
    while (true) {
      std::size_t sp = p.find(' ', start);
      if (sp == std::string_view::npos) sp = p.size();
      if (k < N) tok[k] = p.substr(start, sp - start);
      ++k;
      if (sp == p.size()) break;
      start = sp + 1;
    }
    bool empty_token = false;
    for (std::size_t i = 0; i < std::min(k, N); ++i) empty_token = empty_token || tok[i].empty();
    if (k != N || empty_token) {
      diag(Severity::error, DiagKind::field_count, no, sname(s), "",
           empty_token ? std::string("empty field (double or trailing space): rejected")
                       : fmt::format("{} fields, expected {}: rejected", k, N));
      return false;
    }
    return true;
  }

  void note_record_order(SectionId s, std::size_t no) {
    ++records_seen_;
    if (header_fields_seen_ < named(s).spec.size() && !before_header_warned_) {
      before_header_warned_ = true;
      diag(Severity::warning, DiagKind::record_before_header, no, sname(s), "",
           "data record before all header fields (accepted; records are ordered by address)");
    }
  }

  // Leading decimal digits of the 8 bytes at c (c + 8 <= buffer end), SWAR: bytes minus '0',
  // high bit set where a byte is not 0..9; returns the count and the value of those digits.
  static unsigned swar_digits(const char* c, std::uint64_t& value) noexcept {
    std::uint64_t x = 0;
    std::memcpy(&x, c, 8);
    const std::uint64_t t = x - 0x3030303030303030ULL;
    const std::uint64_t bad = (t | (t + 0x7676767676767676ULL)) & 0x8080808080808080ULL;
    const unsigned n = bad == 0 ? 8u : static_cast<unsigned>(__builtin_ctzll(bad)) / 8u;
    if (n == 0) return 0;
    std::uint64_t v = t << (8u * (8u - n));  // right-align: missing leading digits become 0
    v = (v * 10u + (v >> 8u)) & 0x00FF00FF00FF00FFULL;
    v = (v * 100u + (v >> 16u)) & 0x0000FFFF0000FFFFULL;
    v = (v * 10000u + (v >> 32u)) & 0xFFFFFFFFULL;
    value = v;
    return n;
  }

  // Hot path: one scan of a well-formed sample line (11 strict decimals, single spaces, ranges of
  // imu_record_fields). Anything unusual returns false and the checked path below explains it.
  // `limit` is the end of the whole input (SWAR loads may look past the payload, never past it).
  static bool imu_fast(std::string_view p, const char* limit,
                       std::array<std::int64_t, 11>& v) noexcept {
    const char* c = p.data();
    const char* const e = c + p.size();
    for (std::size_t k = 0; k < 11; ++k) {
      bool neg = false;
      if (c < e && *c == '-') {
        neg = true;
        ++c;
      }
      const char* const start = c;
      std::int64_t x = 0;
      std::uint64_t sw = 0;
      unsigned n = 0;
      if (limit - c >= 8 && (n = swar_digits(c, sw)) < 8) {
        c += n;
        x = static_cast<std::int64_t>(sw);
        if (c > e) return false;
      } else {
        while (c < e && static_cast<unsigned>(*c - '0') <= 9u) {
          if (c - start < 11) x = x * 10 + (*c - '0');  // longer is rejected below: no overflow
          ++c;
        }
      }
      const auto digits = c - start;
      if (digits == 0 || digits > 10 || (*start == '0' && (digits > 1 || neg))) return false;
      x = neg ? -x : x;
      if (k < 2 ? (x < 0 || x > 4294967295LL) : (x < -32768 || x > 32767)) return false;
      v[k] = x;
      if (k < 10) {
        if (c >= e || *c != ' ') return false;
        ++c;
      }
    }
    return c == e;
  }

  bool imu_record(std::string_view p, std::size_t no, bool checked) {
    std::array<std::int64_t, 11> fast{};
    if (imu_fast(p, in_.data() + in_.size(), fast)) {
      if (header_fields_seen_ < r_.imu.header.spec.size() || records_seen_ == 0) {
        note_record_order(SectionId::m, no);
      } else {
        ++records_seen_;
      }
      push_imu(fast, no, checked);
      return true;
    }
    std::array<std::string_view, imu_record_fields.size()> tok;
    if (!split_tokens(p, tok, SectionId::m, no)) return false;
    std::array<std::int64_t, imu_record_fields.size()> v{};
    for (std::size_t k = 0; k < tok.size(); ++k) {
      const NumStatus st = detail::parse_typed(tok[k], imu_record_fields[k].type, v[k]);
      if (st != NumStatus::ok) {
        const FieldSpec& f = imu_record_fields[k];
        diag(Severity::error,
             st == NumStatus::not_a_number ? DiagKind::not_a_number : DiagKind::out_of_range, no,
             "m", std::string(f.name),
             st == NumStatus::not_a_number
                 ? fmt::format("{}: '{}' is not a decimal integer: rejected", f.name, tok[k])
                 : fmt::format("{}: {} outside type {}: rejected", f.name, tok[k], type_name(f)));
        return false;
      }
    }
    note_record_order(SectionId::m, no);
    push_imu(v, no, checked);
    return true;
  }

  void push_imu(const std::array<std::int64_t, 11>& v, std::size_t no, bool checked) {
    imu::ImuSample& r = imu_.emplace_back();
    r.index = static_cast<std::uint32_t>(v[0]);
    r.sram_address = static_cast<std::uint32_t>(v[1]);
    for (std::size_t a = 0; a < 3; ++a) {
      r.accel_raw.xyz[a] = static_cast<std::int16_t>(v[2 + a]);
      r.gyro_raw.xyz[a] = static_cast<std::int16_t>(v[5 + a]);
      r.mag_raw.xyz[a] = static_cast<std::int16_t>(v[8 + a]);
    }
    r.line = no;
    r.flags = checked ? 0u : static_cast<std::uint32_t>(imu::flag_no_checksum);
  }

  bool gps_record(std::string_view p, std::size_t no, bool checked) {
    std::array<std::string_view, gps_record_fields_format2.size()> tok2;
    std::span<std::string_view> tok(tok2.data(), gps_record_fields.size());
    GpsStamps stamps;
    if (version2()) {
      if (!split_tokens(p, tok2, SectionId::g, no)) return false;
      if (!detail::decode_gps_stamps(std::span<const std::string_view>(tok2).subspan(gps_record_fields.size()),
                                     no, diag_fn(SectionId::g), stamps))
        return false;
    } else {
      std::array<std::string_view, gps_record_fields.size()> tok1;
      if (!split_tokens(p, tok1, SectionId::g, no)) return false;
      std::copy(tok1.begin(), tok1.end(), tok2.begin());
    }
    std::array<std::int64_t, gps_first_text_field> v{};
    for (std::size_t k = 0; k < gps_first_text_field; ++k) {
      const FieldSpec& f = gps_record_fields[k];
      const NumStatus st = detail::parse_typed(tok[k], f.type, v[k]);
      if (st != NumStatus::ok) {
        diag(Severity::error,
             st == NumStatus::not_a_number ? DiagKind::not_a_number : DiagKind::out_of_range, no,
             "g", std::string(f.name),
             st == NumStatus::not_a_number
                 ? fmt::format("{}: '{}' is not a decimal integer: rejected", f.name, tok[k])
                 : fmt::format("{}: {} outside type {}: rejected", f.name, tok[k], type_name(f)));
        return false;
      }
    }
    for (std::size_t k = gps_first_text_field; k < tok.size(); ++k) {
      const std::string why = text_problem(gps_record_fields[k], tok[k]);
      if (!why.empty()) {
        diag(Severity::error, DiagKind::bad_text, no, "g", std::string(gps_record_fields[k].name),
             fmt::format("{}: {}: rejected", gps_record_fields[k].name, why));
        return false;
      }
    }
    note_record_order(SectionId::g, no);
    GpsRecord& r = gps_.emplace_back();
    r.index = static_cast<std::uint32_t>(v[0]);
    r.sram_address = static_cast<std::uint32_t>(v[1]);
    if (v[2] >= 0) r.mpu_address = static_cast<std::uint32_t>(v[2]);
    for (std::size_t k = 0; k < gps_text_field_count; ++k) {
      const std::string_view t = tok[k + gps_first_text_field];
      r.text[k] = t == "-" ? std::string() : std::string(t);
    }
    r.line = no;
    r.flags = checked ? 0u : static_cast<std::uint32_t>(imu::flag_no_checksum);
    if (version2()) r.stamps = stamps;
    return true;
  }

  bool version2() const { return r_.format_version >= 2; }

  // Ring geometry from a header (m or g); reports inconsistencies. nullopt if unusable.
  std::optional<RingGeometry> ring_from_header(const NamedRecord& h, SectionId s,
                                               std::size_t line_no) {
    const auto rb = h.integer("record_bytes");
    const auto rs = h.integer("ring_start_address");
    const auto re = h.integer("ring_end_address");
    const auto first = h.integer("first_address");
    const auto last = h.integer("last_address");
    if (!rb || !rs || !re || !first || !last) return std::nullopt;  // missing_field reported
    const auto bad = [&](std::string field, std::string msg) {
      diag(Severity::error, DiagKind::inconsistent_header, line_no, sname(s), std::move(field),
           std::move(msg));
      return std::nullopt;
    };
    if (*rb <= 0 || *re <= *rs || (*re - *rs) % *rb != 0) {
      return bad("ring_end_address",
                 fmt::format("ring [{}, {}) is not a positive whole number of {}-byte records",
                             *rs, *re, *rb));
    }
    RingGeometry g;
    g.record_bytes = static_cast<std::uint32_t>(*rb);
    g.start_address = static_cast<std::uint32_t>(*rs);
    g.end_address = static_cast<std::uint32_t>(*re);
    if ((*first < 0) != (*last < 0)) {
      return bad("first_address", "first_address and last_address must both be -1 or both set");
    }
    if (*first >= 0) {
      const auto on_ring = [&](std::int64_t a) {
        return a >= *rs && a < *re && (a - *rs) % *rb == 0;
      };
      if (!on_ring(*first) || !on_ring(*last)) {
        return bad("first_address",
                   fmt::format("first {} / last {} not record boundaries inside the ring", *first,
                               *last));
      }
      g.first_address = static_cast<std::uint32_t>(*first);
      g.last_address = static_cast<std::uint32_t>(*last);
    }
    return g;
  }

  detail::DiagFn diag_fn(SectionId s) {
    return [this, s](Severity sev, DiagKind k, std::size_t line_no, std::string field,
                     std::string msg) {
      diag(sev, k, line_no, sname(s), std::move(field), std::move(msg));
    };
  }

  void finish_imu() {
    ImuLog& L = r_.imu;
    const NamedRecord& h = L.header;
    const std::size_t hl = h.begin_line;
    const auto bad = [&](const char* field, std::string msg) {
      diag(Severity::error, DiagKind::inconsistent_header, hl, "m", field, std::move(msg));
    };
    imu::ScaleCodes codes;
    if (const auto a = h.integer("accel_fs_code")) {
      if (!imu::accel_lsb_per_g(static_cast<int>(*a))) {
        bad("accel_fs_code", fmt::format("accel_fs_code {} not in 0..3", *a));
      }
      codes.accel_fs_code = static_cast<int>(*a);
    }
    if (const auto gfs = h.integer("gyro_fs_code")) {
      if (!imu::gyro_lsb_per_dps(static_cast<int>(*gfs))) {
        bad("gyro_fs_code", fmt::format("gyro_fs_code {} not in 0..3", *gfs));
      }
      codes.gyro_fs_code = static_cast<int>(*gfs);
    }
    if (const auto bits = h.integer("mag_bits")) {
      if (!imu::mag_uT_per_lsb(static_cast<int>(*bits))) {
        bad("mag_bits", fmt::format("mag_bits {} is neither 14 nor 16", *bits));
      }
      codes.mag_output_bits = static_cast<int>(*bits);
    }
    const std::array<const char*, 3> asa_names{"asa_x", "asa_y", "asa_z"};
    for (std::size_t k = 0; k < 3; ++k) {
      if (const auto a = h.integer(asa_names[k])) codes.mag_asa[k] = static_cast<std::uint8_t>(*a);
    }
    if (const auto period = h.integer("sample_period_us")) {
      if (*period <= 0) {
        bad("sample_period_us", "sample_period_us must be positive");
      } else {
        L.sample_period_s = static_cast<double>(*period) * 1e-6;
        const auto div = h.integer("smplrt_div");
        const auto dlpf = h.integer("gyro_dlpf_cfg");
        if (div && dlpf && *dlpf > 0 && *dlpf < 7 && *period != 1000 * (1 + *div)) {
          bad("sample_period_us",
              fmt::format("sample_period_us {} contradicts SMPLRT_DIV {} at 1 kHz internal rate "
                          "(expected {})",
                          *period, *div, 1000 * (1 + *div)));
        }
      }
    }
    L.ring = ring_from_header(h, SectionId::m, hl);
    std::optional<std::int64_t> trigger_pos;
    if (const auto trig = h.integer("trigger_address"); trig && *trig >= 0) {
      L.trigger_address = static_cast<std::uint32_t>(*trig);
      if (L.ring && L.ring->first_address) {
        const auto p = detail::ring_position(*L.ring, static_cast<std::uint32_t>(*trig));
        const auto last = detail::ring_position(*L.ring, *L.ring->last_address);
        if (!p || *p > *last) {
          bad("trigger_address",
              fmt::format("trigger_address {} is not a sample slot inside the recorded range",
                          *trig));
        } else {
          trigger_pos = *p;
        }
      }
    }
    const detail::Placement pl = detail::place_records(
        imu_, L.ring, imu_end_line_ != 0 ? imu_end_line_ : hl, diag_fn(SectionId::m));
    r_.counts.m.accepted -= pl.rejected;
    r_.counts.m.rejected += pl.rejected;
    L.chronological = pl.chronological;
    L.expected_samples = pl.expected;
    L.missing_samples = pl.missing;
    if (!pl.chronological && !imu_.empty()) {
      bad("first_address",
          "ring geometry incomplete or invalid: samples kept in address order with t_s = nan");
    }
    const std::int64_t tpos = trigger_pos.value_or(0);
    const auto period_us = h.integer("sample_period_us");
    const bool timed = pl.chronological && L.sample_period_s.has_value() && period_us;
    const imu::Scales scales = imu::scales_from_codes(codes);  // NaN where a code is unknown
    for (std::size_t k = 0; k < imu_.size(); ++k) {
      imu::ImuSample& s = imu_[k];
      imu::decode(s, scales);  // format 1 records carry no ST1/ST2
      std::uint32_t flags = s.flags;
      if (timed) {
        // In double: exact for any realistic product, no int64 overflow for hostile headers.
        s.t_s = static_cast<double>(pl.pos[k] - tpos) * static_cast<double>(*period_us) / 1e6;
        if (trigger_pos && pl.pos[k] == *trigger_pos) {
          flags |= imu::flag_trigger;
          L.trigger_sample = k;
        }
      } else {
        s.t_s = nan_value;
      }
      s.flags = flags;
    }
    if (version2()) detail::apply_mag_not_new(imu_);
    L.samples = std::move(imu_);
    imu_trigger_pos_ = trigger_pos;
  }

  void finish_gps() {
    GpsLog& L = r_.gps;
    const NamedRecord& h = L.header;
    L.ring = ring_from_header(h, SectionId::g, h.begin_line);
    const detail::Placement pl = detail::place_records(
        gps_, L.ring, gps_end_line_ != 0 ? gps_end_line_ : h.begin_line, diag_fn(SectionId::g));
    r_.counts.g.accepted -= pl.rejected;
    r_.counts.g.rejected += pl.rejected;
    L.chronological = pl.chronological;
    L.expected_records = pl.expected;
    L.missing_records = pl.missing;
    if (!pl.chronological && !gps_.empty()) {
      diag(Severity::error, DiagKind::inconsistent_header, h.begin_line, "g", "first_address",
           "ring geometry incomplete or invalid: messages kept in address order");
    }
    const auto field_pos = [](std::string_view name) {
      return *field_index(gps_record_fields, name) - gps_first_text_field;
    };
    const ImuLog& imu = r_.imu;
    const auto period_us = imu.header.integer("sample_period_us");
    for (GpsRecord& rec : gps_) {
      const auto txt = [&](std::string_view name) -> const std::string& {
        return rec.text[field_pos(name)];
      };
      const auto warn = [&](std::string_view name) {
        diag(Severity::warning, DiagKind::bad_text, rec.line, "g", std::string(name),
             fmt::format("{}: '{}' does not decode (raw text kept)", name, txt(name)));
      };
      rec.valid_fix = txt("status") == "A";
      if (!txt("latitude").empty() || !txt("lat_hemisphere").empty()) {
        rec.lat_deg = detail::decode_nmea_angle(txt("latitude"), txt("lat_hemisphere"), 2, 'N', 'S');
        if (!rec.lat_deg) warn("latitude");
      }
      if (!txt("longitude").empty() || !txt("lon_hemisphere").empty()) {
        rec.lon_deg = detail::decode_nmea_angle(txt("longitude"), txt("lon_hemisphere"), 3, 'E', 'W');
        if (!rec.lon_deg) warn("longitude");
      }
      const auto number = [&](std::string_view name, std::optional<double>& out) {
        if (txt(name).empty()) return;
        out = detail::decode_nmea_number(txt(name));
        if (!out) warn(name);
      };
      number("speed_knots", rec.speed_knots);
      number("course_deg", rec.course_deg);
      number("pdop", rec.pdop);
      number("hdop", rec.hdop);
      number("vdop", rec.vdop);
      number("speed_kmh", rec.speed_kmh);
      number("altitude", rec.altitude_m);
      if (!txt("satellites").empty()) {
        // NMEA zero-pads the satellite count ("09"): digits only, at most 2.
        const std::string& sat = txt("satellites");
        if (sat.size() <= 2 && std::all_of(sat.begin(), sat.end(),
                                           [](char ch) { return ch >= '0' && ch <= '9'; })) {
          rec.satellites = std::stoi(sat);
        } else {
          warn("satellites");
        }
      }
      if (rec.mpu_address && imu.chronological && imu.ring && period_us) {
        const auto p = detail::ring_position(*imu.ring, *rec.mpu_address);
        const auto last = detail::ring_position(*imu.ring, *imu.ring->last_address);
        if (p && *p <= *last) {
          rec.t_s = static_cast<double>(*p - imu_trigger_pos_.value_or(0)) *
                    static_cast<double>(*period_us) / 1e6;
        }
      }
    }
    L.records = std::move(gps_);
  }

  void cross_checks() {
    const NamedRecord& l = r_.poweron;
    const NamedRecord& m = r_.imu.header;
    if (!l.present || !m.present) return;
    const auto check = [&](std::string_view lname, std::string_view mname) {
      const auto a = l.integer(lname);
      const auto b = m.integer(mname);
      if (a && b && *a != *b) {
        diag(Severity::warning, DiagKind::cross_check, l.find(lname)->line, "l", std::string(lname),
             fmt::format("l {} = {} but m header {} = {}", lname, *a, mname, *b));
      }
    };
    check("last_mpu_address", "last_address");
    if (l.yes_no("crashed") == true) check("trigger_mpu_address", "trigger_address");
    check("op_accel_fs_code", "accel_fs_code");
    check("op_gyro_fs_code", "gyro_fs_code");
    check("op_smplrt_div", "smplrt_div");
  }

  std::string_view in_;
  ParseResult& r_;
  std::optional<SectionId> open_;
  bool open_dup_ = false;
  std::size_t dup_lines_ = 0;
  char unknown_ = 0;
  std::size_t open_line_ = 0;
  std::array<bool, all_sections.size()> seen_{};
  std::array<std::size_t, all_sections.size()> seen_line_{};
  long long last_field_ = -1;
  std::size_t header_fields_seen_ = 0;
  std::size_t records_seen_ = 0;
  bool order_warned_ = false;
  bool before_header_warned_ = false;
  bool version_seen_ = false;
  std::size_t version_line_ = 0;
  bool no_version_reported_ = false;
  bool end_seen_ = false;
  std::size_t end_line_ = 0;
  std::size_t imu_end_line_ = 0;
  std::size_t gps_end_line_ = 0;
  std::optional<std::int64_t> imu_trigger_pos_;
  std::size_t line_offset_ = 0;
  std::vector<imu::ImuSample> imu_;
  std::vector<GpsRecord> gps_;
};

}  // namespace

ParseResult parse_dump(std::string_view bytes, const ParseOptions& options) {
  ParseResult r;
  r.source_name = options.source_name;
  r.input_bytes = bytes.size();
  r.input_sha256 = sha256_hex(bytes);
  Parser(bytes, r).run();
  return r;
}

}  // namespace bbx::parse
