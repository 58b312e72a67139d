// The imu.csv writer (docs/bbx-parse.md "imu.csv"): streamed in chunks, numbers through the
// exact formatters of number_text.hpp (the same text as fmt's {:.9g} / {:.6f}).
#include <bbx/parse/imu_csv.hpp>

#include <algorithm>
#include <array>
#include <string>

#include <bbx/platform/ordered_writer.hpp>

#include "number_text.hpp"

namespace bbx::parse {

ImuCsvColumns ImuCsvColumns::all() {
  return ImuCsvColumns{true, true, true, true, true, true, true, true, true, true, true};
}

namespace {

// Longest row: every number at its longest, 22 commas and the newline, and the scratch bytes
// the last formatter may write past its text.
constexpr std::size_t max_row = detail::max_fixed6_chars + 9 * detail::max_g9_chars +
                                13 * detail::max_int_chars + 23 + detail::scratch_chars;

// Appends rows of `samples` with the selected columns (the header is separate) to `text`; each
// row is formatted in a local buffer (the formatters may write scratch bytes past the text).
void append_rows(std::string& text, std::span<const imu::ImuSample> samples, const ImuCsvColumns& c) {
  constexpr std::size_t typical_row = 200;  // a full-column row is about 185 bytes
  text.reserve(samples.size() * typical_row);
  std::array<char, max_row> buf{};
  const std::array<bool, 3> si_on{c.accel_si, c.gyro_si, c.mag_si};
  const std::array<bool, 3> raw_on{c.accel_raw, c.gyro_raw, c.mag_raw};
  for (const imu::ImuSample& s : samples) {
    char* const row = buf.data();
    char* p = row;
    const auto sep = [&] {
      if (p != row) *p++ = ',';
    };
    if (c.index) p = detail::put_int(p, s.index);
    if (c.t_s) {
      sep();
      p = detail::put_fixed6(p, s.t_s);
    }
    const std::array<const Eigen::Vector3d*, 3> si{&s.accel_mps2, &s.gyro_rads, &s.mag_uT};
    for (std::size_t g = 0; g < 3; ++g) {
      if (!si_on[g]) continue;
      for (Eigen::Index a = 0; a < 3; ++a) {
        sep();
        p = detail::put_g9(p, (*si[g])[a]);
      }
    }
    const std::array<const imu::RawTriple*, 3> raw{&s.accel_raw, &s.gyro_raw, &s.mag_raw};
    for (std::size_t g = 0; g < 3; ++g) {
      if (!raw_on[g]) continue;
      for (const std::int16_t v : raw[g]->xyz) {
        sep();
        p = detail::put_int(p, v);
      }
    }
    for (const auto& [wanted, v] : {std::pair{c.flags, std::uint64_t{s.flags}},
                                    std::pair{c.sram_address, std::uint64_t{s.sram_address}},
                                    std::pair{c.line, std::uint64_t{s.line}}}) {
      if (!wanted) continue;
      sep();
      p = detail::put_int(p, v);
    }
    *p++ = '\n';
    text.append(row, p);
  }
}

}  // namespace

void write_imu_csv(std::ostream& out, std::span<const imu::ImuSample> samples,
                   const ImuCsvColumns& c) {
  // Header: the selected columns in imu_csv_columns order.
  const std::array<bool, imu_csv_columns.size()> on{
      c.index,     c.t_s,       c.accel_si,  c.accel_si,  c.accel_si,  c.gyro_si,
      c.gyro_si,   c.gyro_si,   c.mag_si,    c.mag_si,    c.mag_si,    c.accel_raw,
      c.accel_raw, c.accel_raw, c.gyro_raw,  c.gyro_raw,  c.gyro_raw,  c.mag_raw,
      c.mag_raw,   c.mag_raw,   c.flags,     c.sram_address, c.line};
  std::string header;
  for (std::size_t i = 0; i < on.size(); ++i) {
    if (!on[i]) continue;
    if (!header.empty()) header += ',';
    header += imu_csv_columns[i];
  }
  header += '\n';
  out.write(header.data(), static_cast<std::streamsize>(header.size()));
  // Rows in chunks of about 1 MiB of text, formatted on worker threads, written in order
  // (bbx/platform/ordered_writer.hpp): the same bytes as one sequential pass.
  constexpr std::size_t rows_per_chunk = 8192;
  platform::OrderedWriter writer(out);
  for (std::size_t b = 0; b < samples.size(); b += rows_per_chunk) {
    const auto rows = samples.subspan(b, std::min(rows_per_chunk, samples.size() - b));
    writer.submit([rows, &c](std::string& text) { append_rows(text, rows, c); });
  }
  writer.finish();
}

void write_imu_csv(std::ostream& out, const ParseResult& r) {
  write_imu_csv(out, r.imu.samples, ImuCsvColumns::all());
}

}  // namespace bbx::parse
