// Section e of dump format 2 (docs/dump-format.md 13): the decoder of one event-table record
// (event_record_fields) and the table after the section (slot order, one record per slot).
#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>

#include <fmt/format.h>

#include "section_decoders.hpp"
#include "section_logs.hpp"

namespace bbx::parse::detail {
namespace {
constexpr std::size_t event_text_fields = 2;  // date, utc_time (the last two rows)
constexpr std::size_t event_numbers = event_record_fields.size() - event_text_fields;
}  // namespace

bool decode_event_record(std::string_view p, std::size_t no, SectionProgress& progress,
                         std::vector<EventRecord>& out, Diags& diags) {
  std::array<std::string_view, event_record_fields.size()> tok;
  if (!split_tokens(p, tok, SectionId::e, no, diags)) return false;
  std::array<std::int64_t, event_numbers> v{};
  if (!parse_numeric_tokens(tok, event_record_fields, v, SectionId::e, no, diags)) return false;
  if (!check_text_tokens(tok, event_record_fields, event_numbers, SectionId::e, no, diags)) {
    return false;
  }
  note_record_order(progress, progress.header_size, SectionId::e, no, diags);
  EventRecord& r = out.emplace_back();
  r.slot = static_cast<std::uint32_t>(v[0]);
  r.number = static_cast<std::uint32_t>(v[1]);
  r.trigger_source = static_cast<unsigned>(v[2]);
  r.lock_reason = static_cast<unsigned>(v[3]);
  r.delta_v_kmh = static_cast<double>(v[4]) / 10.0;
  r.peak_tilt_deg = static_cast<int>(v[5]);
  r.clipped_samples = static_cast<std::uint32_t>(v[6]);
  r.samples_written = static_cast<std::uint32_t>(v[7]);
  r.trigger_sample = static_cast<std::uint32_t>(v[8]);
  r.date = tok[9] == "-" ? std::string() : std::string(tok[9]);
  r.utc_time = tok[10] == "-" ? std::string() : std::string(tok[10]);
  r.line = no;
  return true;
}

void finish_events(ParseResult& r, std::vector<EventRecord> records, Diags& diags) {
  std::stable_sort(records.begin(), records.end(),
                   [](const EventRecord& a, const EventRecord& b) { return a.slot < b.slot; });
  std::vector<EventRecord> kept;
  kept.reserve(records.size());
  for (EventRecord& e : records) {
    if (!kept.empty() && kept.back().slot == e.slot) {
      diags.add(Severity::error, DiagKind::duplicate_sample, e.line, SectionId::e, "slot",
                fmt::format("event slot {} already given at line {}: rejected", e.slot,
                            kept.back().line));
      --r.counts.e.accepted;
      ++r.counts.e.rejected;
      continue;
    }
    kept.push_back(std::move(e));
  }
  r.events.records = std::move(kept);
}

}  // namespace bbx::parse::detail
