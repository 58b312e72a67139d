// Decoder of m sample records (imu_record_fields, docs/dump-format.md section 6.2): a one-scan
// fast path for well-formed lines (scan_decimal_fast, decimal.hpp) and the checked path that
// explains everything the fast path does not take.
#include <array>
#include <cstdint>

#include "decimal.hpp"
#include "section_decoders.hpp"

namespace bbx::parse::detail {

bool imu_fields_fast(std::string_view p, const char* limit,
                     std::array<std::int64_t, imu_fields>& v) noexcept {
  const char* c = p.data();
  const char* const e = c + p.size();
  for (std::size_t k = 0; k < imu_fields; ++k) {
    std::int64_t x = 0;
    if (!scan_decimal_fast(c, e, limit, x)) return false;
    if (k < 2 ? (x < 0 || x > 4294967295LL) : (x < -32768 || x > 32767)) return false;
    v[k] = x;
    if (k + 1 < imu_fields) {
      if (c >= e || *c != ' ') return false;
      ++c;
    }
  }
  return c == e;
}

namespace {

void push_imu(const std::array<std::int64_t, imu_fields>& v, std::size_t no, bool checked,
              std::vector<imu::ImuSample>& out) {
  imu::ImuSample& r = out.emplace_back();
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

}  // namespace

bool decode_imu_record(std::string_view p, const char* limit, std::size_t no, bool checked,
                       SectionProgress& progress, std::vector<imu::ImuSample>& out, Diags& diags) {
  std::array<std::int64_t, imu_fields> v{};
  if (!imu_fields_fast(p, limit, v)) {
    std::array<std::string_view, imu_fields> tok;
    if (!split_tokens(p, tok, SectionId::m, no, diags)) return false;
    if (!parse_numeric_tokens(tok, imu_record_fields, v, SectionId::m, no, diags)) return false;
  }
  note_record_order(progress, progress.header_size, SectionId::m, no, diags);
  push_imu(v, no, checked, out);
  return true;
}

}  // namespace bbx::parse::detail
