#include <bbx/calib/sample_csv.hpp>

#include <iterator>
#include <sstream>
#include <string>


#include <bbx/imu/decode.hpp>
#include <bbx/parse/imu_csv.hpp>

namespace bbx::calib {

namespace {

// Name of 1-based column `col` in the header line of `bytes` ("" for 0 or beyond the header).
std::string header_name(const std::string& bytes, std::size_t col) {
  const std::string header = bytes.substr(0, bytes.find('\n'));
  std::size_t start = 0;
  for (std::size_t k = 1; col != 0; ++k) {
    const std::size_t comma = header.find(',', start);
    if (k == col) return header.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return {};
}

}  // namespace

// The file is read by the one imu.csv reader (bbx/parse/imu_csv.hpp); here only the raw columns
// are decoded with the scale codes given, through the one decoder. SI columns win.
SampleTable read_sample_csv(std::istream& in, const CsvInputParams& params) {
  if (!imu::accel_lsb_per_g(params.accel_fs_code) || !imu::gyro_lsb_per_dps(params.gyro_fs_code) ||
      !imu::mag_uT_per_lsb(params.mag_output_bits)) {
    throw std::invalid_argument("CSV input: bad scale codes");
  }
  imu::ScaleCodes codes{params.accel_fs_code, params.gyro_fs_code, params.mag_output_bits, {}};
  for (std::size_t k = 0; k < 3; ++k) codes.mag_asa[k] = params.mag_asa[k];
  const imu::Scales scales = imu::scales_from_codes(codes);

  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  parse::ImuCsvTable csv;
  try {
    csv = parse::read_imu_csv(bytes, "csv");
  } catch (const parse::CsvError& e) {
    throw CsvError(e.line(), header_name(bytes, e.column()), e.message());
  }
  const parse::ImuCsvColumns& has = csv.has;
  SampleTable t;
  t.accel_from_raw = !has.accel_si && has.accel_raw;
  t.gyro_from_raw = !has.gyro_si && has.gyro_raw;
  t.mag_from_raw = !has.mag_si && has.mag_raw;
  t.has_accel = has.accel_si || has.accel_raw;
  t.has_gyro = has.gyro_si || has.gyro_raw;
  t.has_mag = has.mag_si || has.mag_raw;
  t.samples = std::move(csv.samples);
  for (std::size_t i = 0; i < t.samples.size(); ++i) {
    imu::ImuSample& s = t.samples[i];
    s.line = parse::ImuCsvTable::csv_line(i);  // calib reports CSV lines
    imu::ImuSample d = s;
    d.flags = 0;
    imu::decode(d, scales);
    if (t.accel_from_raw) s.accel_mps2 = d.accel_mps2;
    if (t.gyro_from_raw) s.gyro_rads = d.gyro_rads;
    if (t.mag_from_raw) s.mag_uT = d.mag_uT;
    if (has.accel_raw) s.flags |= d.flags & imu::flag_accel_saturated;
    if (has.gyro_raw) s.flags |= d.flags & imu::flag_gyro_saturated;
    if (has.mag_raw) s.flags |= d.flags & imu::flag_mag_overflow;
  }
  return t;
}

std::string write_sample_csv(const std::vector<imu::ImuSample>& samples) {
  parse::ImuCsvColumns c;
  c.index = c.t_s = c.accel_si = c.gyro_si = c.mag_si = c.flags = true;
  std::ostringstream out;
  parse::write_imu_csv(out, samples, c);
  return out.str();
}

}  // namespace bbx::calib
