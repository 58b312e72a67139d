#include <bbx/parse/dump.hpp>
#include <bbx/parse/records.hpp>

#include <algorithm>

namespace bbx::parse {

const FieldValue* NamedRecord::find(std::string_view name) const {
  const auto idx = field_index(spec, name);
  if (!idx || *idx >= values.size() || !values[*idx]) return nullptr;
  return &*values[*idx];
}

std::optional<std::int64_t> NamedRecord::integer(std::string_view name) const {
  const auto idx = field_index(spec, name);
  if (!idx || !int_range(spec[*idx].type)) return std::nullopt;
  const FieldValue* v = find(name);
  if (v == nullptr) return std::nullopt;
  return v->number;
}

std::optional<std::string> NamedRecord::text(std::string_view name) const {
  const auto idx = field_index(spec, name);
  if (!idx || int_range(spec[*idx].type)) return std::nullopt;
  const FieldValue* v = find(name);
  if (v == nullptr) return std::nullopt;
  return v->text == "-" ? std::string() : v->text;
}

std::optional<bool> NamedRecord::yes_no(std::string_view name) const {
  const auto idx = field_index(spec, name);
  if (!idx || spec[*idx].type != FieldType::code) return std::nullopt;
  const FieldValue* v = find(name);
  if (v == nullptr) return std::nullopt;
  if (v->number == code_yes) return true;
  if (v->number == code_no) return false;
  return std::nullopt;
}

std::string_view to_string(FixTimeSource s) {
  switch (s) {
    case FixTimeSource::pps: return "PPS";
    case FixTimeSource::sentence_stamp: return "sentence stamps";
    case FixTimeSource::record_stamp: return "record stamps";
    case FixTimeSource::none: break;
  }
  return "none";
}

std::string_view id(FixTimeSource s) {
  switch (s) {
    case FixTimeSource::pps: return "pps";
    case FixTimeSource::sentence_stamp: return "sentence_stamp";
    case FixTimeSource::record_stamp: return "record_stamp";
    case FixTimeSource::none: break;
  }
  return "none";
}

std::string_view GpsRecord::raw(std::string_view name) const {
  const auto idx = field_index(gps_record_fields, name);
  if (!idx || *idx < gps_first_text_field) return {};
  return text[*idx - gps_first_text_field];
}

const SectionCount& Counts::of(SectionId s) const {
  switch (s) {
    case SectionId::f: return f;
    case SectionId::l: return l;
    case SectionId::m: return m;
    case SectionId::g: return g;
    case SectionId::h: return h;
    case SectionId::e: return e;
  }
  return f;
}
SectionCount& Counts::of(SectionId s) {
  return const_cast<SectionCount&>(static_cast<const Counts&>(*this).of(s));
}

namespace {
std::size_t listed(const std::vector<Diagnostic>& d, Severity sev) {
  return static_cast<std::size_t>(std::count_if(d.begin(), d.end(), [sev](const Diagnostic& x) {
    return x.severity == sev && x.kind != DiagKind::not_listed;
  }));
}
}  // namespace

std::size_t ParseResult::error_count() const {
  return listed(diagnostics, Severity::error) + unlisted_errors;
}
std::size_t ParseResult::warning_count() const {
  return listed(diagnostics, Severity::warning) + unlisted_warnings;
}

}  // namespace bbx::parse
