// The imu.csv writer (docs/bbx-parse.md "imu.csv"): streamed in blocks, numbers through the
// exact fast paths of number_text.hpp.
#include <bbx/parse/imu_csv.hpp>

#include <array>
#include <string>

#include "number_text.hpp"

namespace bbx::parse {

ImuCsvColumns ImuCsvColumns::all() {
  return ImuCsvColumns{true, true, true, true, true, true, true, true, true, true, true};
}

void write_imu_csv(std::ostream& out, std::span<const imu::ImuSample> samples,
                   const ImuCsvColumns& c) {
  std::string buf;
  constexpr std::size_t block = std::size_t{1} << 20;
  buf.reserve(block + 1024);
  // Header: the selected columns in imu_csv_columns order.
  const std::array<bool, imu_csv_columns.size()> on{
      c.index,     c.t_s,       c.accel_si,  c.accel_si,  c.accel_si,  c.gyro_si,
      c.gyro_si,   c.gyro_si,   c.mag_si,    c.mag_si,    c.mag_si,    c.accel_raw,
      c.accel_raw, c.accel_raw, c.gyro_raw,  c.gyro_raw,  c.gyro_raw,  c.mag_raw,
      c.mag_raw,   c.mag_raw,   c.flags,     c.sram_address, c.line};
  bool first = true;
  for (std::size_t i = 0; i < on.size(); ++i) {
    if (!on[i]) continue;
    if (!first) buf.push_back(',');
    first = false;
    buf.append(imu_csv_columns[i]);
  }
  buf.push_back('\n');
  std::array<detail::G9Cache, 9> cache;
  bool lead = true;
  const auto sep = [&] {
    if (!lead) buf.push_back(',');
    lead = false;
  };
  const auto put_int = [&](auto v) {
    sep();
    detail::put_int(buf, v);
  };
  for (const imu::ImuSample& s : samples) {
    lead = true;
    if (c.index) put_int(s.index);
    if (c.t_s) {
      sep();
      detail::put_fixed6(buf, s.t_s);
    }
    const std::array<std::pair<const Eigen::Vector3d*, const imu::RawTriple*>, 3> si{
        {{&s.accel_mps2, &s.accel_raw}, {&s.gyro_rads, &s.gyro_raw}, {&s.mag_uT, &s.mag_raw}}};
    const std::array<bool, 3> si_on{c.accel_si, c.gyro_si, c.mag_si};
    for (std::size_t g = 0; g < 3; ++g) {
      if (!si_on[g]) continue;
      for (std::size_t a = 0; a < 3; ++a) {
        sep();
        cache[3 * g + a].put(buf, si[g].second->xyz[a], (*si[g].first)[static_cast<Eigen::Index>(a)]);
      }
    }
    const std::array<bool, 3> raw_on{c.accel_raw, c.gyro_raw, c.mag_raw};
    for (std::size_t g = 0; g < 3; ++g) {
      if (!raw_on[g]) continue;
      for (const std::int16_t v : si[g].second->xyz) put_int(v);
    }
    if (c.flags) put_int(s.flags);
    if (c.sram_address) put_int(s.sram_address);
    if (c.line) put_int(s.line);
    buf.push_back('\n');
    if (buf.size() >= block) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  }
  out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
}

void write_imu_csv(std::ostream& out, const ParseResult& r) {
  write_imu_csv(out, r.imu.samples, ImuCsvColumns::all());
}

}  // namespace bbx::parse
