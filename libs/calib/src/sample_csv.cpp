#include <bbx/calib/sample_csv.hpp>

#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include <bbx/imu/decode.hpp>

namespace bbx::calib {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (ch == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (ch != '\r' && ch != ' ' && ch != '\t') {
      cur.push_back(ch);
    }
  }
  out.push_back(cur);
  return out;
}

double to_double(const std::string& s, std::size_t line, const std::string& col) {
  double v = 0.0;
  const auto* end = s.data() + s.size();
  const auto [p, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || p != end || !std::isfinite(v)) {
    throw CsvError(line, col, "not a number: '" + s + "'");
  }
  return v;
}

}  // namespace

SampleTable read_sample_csv(std::istream& in, const CsvInputParams& params) {
  if (!imu::accel_lsb_per_g(params.accel_fs_code) || !imu::gyro_lsb_per_dps(params.gyro_fs_code) ||
      !imu::mag_uT_per_lsb(params.mag_output_bits)) {
    throw std::invalid_argument("CSV input: bad scale codes");
  }
  imu::ScaleCodes codes{params.accel_fs_code, params.gyro_fs_code, params.mag_output_bits, {}};
  for (std::size_t k = 0; k < 3; ++k) codes.mag_asa[k] = params.mag_asa[k];
  const imu::Scales scales = imu::scales_from_codes(codes);

  SampleTable t;
  std::string line;
  std::size_t line_no = 0;
  std::map<std::string, std::size_t> col;
  std::size_t ncols = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = split(line);
    if (col.empty()) {
      for (std::size_t i = 0; i < cells.size(); ++i) col[cells[i]] = i;
      ncols = cells.size();
      continue;
    }
    if (cells.size() != ncols) {
      throw CsvError(line_no, "", fmt::format("{} fields, header has {}", cells.size(), ncols));
    }
    auto get = [&](const std::string& name) -> std::optional<double> {
      const auto it = col.find(name);
      if (it == col.end()) return std::nullopt;
      return to_double(cells[it->second], line_no, name);
    };
    auto triple = [&](const char* a, const char* b, const char* c) -> std::optional<Eigen::Vector3d> {
      const auto x = get(a), y = get(b), z = get(c);
      if (!x || !y || !z) return std::nullopt;
      return Eigen::Vector3d(*x, *y, *z);
    };
    auto raw_triple = [&](const std::optional<Eigen::Vector3d>& v, const std::string& name,
                          imu::RawTriple& out) {
      if (!v) return;
      for (int k = 0; k < 3; ++k) {
        const double x = (*v)[k];
        if (x != std::floor(x) || x < -32768.0 || x > 32767.0) {
          throw CsvError(line_no, name, "raw counts must be int16");
        }
        out.xyz[static_cast<std::size_t>(k)] = static_cast<std::int16_t>(x);
      }
    };
    imu::ImuSample s;
    s.line = line_no;
    if (const auto v = get("index")) s.index = static_cast<std::uint32_t>(*v);
    if (const auto v = get("t_s")) s.t_s = *v;
    if (const auto v = get("flags")) s.flags = static_cast<std::uint32_t>(*v);
    const auto a_si = triple("ax_mps2", "ay_mps2", "az_mps2");
    const auto g_si = triple("gx_rads", "gy_rads", "gz_rads");
    const auto m_si = triple("mx_uT", "my_uT", "mz_uT");
    const auto a_raw = triple("ax_raw", "ay_raw", "az_raw");
    const auto g_raw = triple("gx_raw", "gy_raw", "gz_raw");
    const auto m_raw = triple("mx_raw", "my_raw", "mz_raw");
    raw_triple(a_raw, "ax_raw", s.accel_raw);
    raw_triple(g_raw, "gx_raw", s.gyro_raw);
    raw_triple(m_raw, "mx_raw", s.mag_raw);
    // Raw columns go through the one decoder (values and the flags they imply); SI columns win.
    imu::ImuSample d = s;
    d.flags = 0;
    imu::decode(d, scales);
    if (a_si) {
      s.accel_mps2 = *a_si;
    } else if (a_raw) {
      s.accel_mps2 = d.accel_mps2;
      t.accel_from_raw = true;
    }
    if (g_si) {
      s.gyro_rads = *g_si;
    } else if (g_raw) {
      s.gyro_rads = d.gyro_rads;
      t.gyro_from_raw = true;
    }
    if (m_si) {
      s.mag_uT = *m_si;
    } else if (m_raw) {
      s.mag_uT = d.mag_uT;
      t.mag_from_raw = true;
    }
    if (a_raw) s.flags |= d.flags & imu::flag_accel_saturated;
    if (g_raw) s.flags |= d.flags & imu::flag_gyro_saturated;
    if (m_raw) s.flags |= d.flags & imu::flag_mag_overflow;
    t.has_accel = a_si || a_raw;
    t.has_gyro = g_si || g_raw;
    t.has_mag = m_si || m_raw;
    t.samples.push_back(s);
  }
  if (col.empty()) throw CsvError(line_no, "", "no header line");
  return t;
}

std::string write_sample_csv(const std::vector<imu::ImuSample>& samples) {
  std::string out =
      "index,t_s,ax_mps2,ay_mps2,az_mps2,gx_rads,gy_rads,gz_rads,mx_uT,my_uT,mz_uT,flags\n";
  for (const auto& s : samples) {
    out += fmt::format("{},{:.6f},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{}\n",
                       s.index, s.t_s, s.accel_mps2.x(), s.accel_mps2.y(), s.accel_mps2.z(),
                       s.gyro_rads.x(), s.gyro_rads.y(), s.gyro_rads.z(), s.mag_uT.x(),
                       s.mag_uT.y(), s.mag_uT.z(), s.flags);
  }
  return out;
}

}  // namespace bbx::calib
