#include "imu_csv_reader.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <optional>

#include <fmt/format.h>

namespace bbx::fuse_app {
namespace {

std::string_view next_line(std::string_view text, std::size_t& pos) {
  const std::size_t end = text.find('\n', pos);
  std::string_view line = text.substr(pos, end == std::string_view::npos ? text.size() - pos : end - pos);
  pos = end == std::string_view::npos ? text.size() : end + 1;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

void split(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? line.size() - start : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

}  // namespace

std::vector<imu::ImuSample> read_imu_csv(std::string_view text, bool need_mag) {
  std::size_t pos = 0;
  std::size_t line_no = 0;
  std::string_view header;
  while (pos < text.size()) {  // skip leading comment lines
    header = next_line(text, pos);
    ++line_no;
    if (!header.empty() && header.front() != '#') break;
  }
  std::vector<std::string_view> names;
  split(header, names);
  const auto find = [&names](std::string_view name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return i;
    return std::nullopt;
  };
  constexpr std::array<const char*, 10> required{"t_s",     "ax_mps2", "ay_mps2", "az_mps2",
                                                 "gx_rads", "gy_rads", "gz_rads", "mx_uT",
                                                 "my_uT",   "mz_uT"};
  std::array<std::size_t, 10> col{};
  for (std::size_t i = 0; i < required.size(); ++i) {
    const auto c = find(required[i]);
    if (!c) {
      if (i >= 7 && !need_mag) {
        col[i] = SIZE_MAX;
        continue;
      }
      throw CsvInputError(fmt::format("line {}: CSV header has no column '{}'", line_no, required[i]));
    }
    col[i] = *c;
  }
  const auto index_col = find("index");

  // Which input column feeds which value: -1 ignored, 0..9 = required[i], 10 = index.
  std::vector<int> role(names.size(), -1);
  for (std::size_t i = 0; i < required.size(); ++i)
    if (col[i] != SIZE_MAX) role[col[i]] = static_cast<int>(i);
  if (index_col) role[*index_col] = 10;

  std::vector<imu::ImuSample> samples;
  samples.reserve(text.size() / 64);
  std::array<double, 10> v{};
  // One pass per line, no splitting: numbers are parsed in place and must end at the field's
  // comma (or the line end); ignored fields are skipped.
  while (pos < text.size()) {
    const std::string_view line = next_line(text, pos);
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    const char* p = line.data();
    const char* const end = line.data() + line.size();
    imu::ImuSample s;
    s.line = line_no;
    s.index = static_cast<std::uint32_t>(samples.size());
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (c > 0) {
        if (p == end || *p != ',')
          throw CsvInputError(fmt::format("line {}: {} fields, header has {}", line_no, c, names.size()));
        ++p;
      }
      const int r = role[c];
      if (r < 0) {
        while (p != end && *p != ',') ++p;
        continue;
      }
      const char* const field = p;
      const auto res = r == 10 ? std::from_chars(p, end, s.index) : std::from_chars(p, end, v[static_cast<std::size_t>(r)]);
      if (res.ec != std::errc{} || (res.ptr != end && *res.ptr != ',')) {
        const char* field_end = field;
        while (field_end != end && *field_end != ',') ++field_end;
        throw CsvInputError(fmt::format("line {}: column '{}': '{}' is not {}", line_no,
                                        names[c], std::string_view(field, static_cast<std::size_t>(field_end - field)),
                                        r == 10 ? "an unsigned integer" : "a number"));
      }
      p = res.ptr;
    }
    if (p != end)
      throw CsvInputError(fmt::format("line {}: more fields than the header's {}", line_no, names.size()));
    s.t_s = v[0];
    s.accel_mps2 = {v[1], v[2], v[3]};
    s.gyro_rads = {v[4], v[5], v[6]};
    if (col[7] != SIZE_MAX) s.mag_uT = {v[7], v[8], v[9]};
    samples.push_back(s);
  }
  return samples;
}

}  // namespace bbx::fuse_app
