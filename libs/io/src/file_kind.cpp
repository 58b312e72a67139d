#include <bbx/io/file_kind.hpp>

#include <algorithm>
#include <cctype>
#include <cstddef>

namespace bbx::io {

namespace {

// Only the head is looked at: classification must not cost a pass over a 1 GB input.
constexpr std::size_t head_bytes = 64 * 1024;
constexpr int head_lines = 50;

bool numeric_line(std::string_view line) {
  bool digit = false;
  for (const char c : line) {
    if (std::isdigit(static_cast<unsigned char>(c))) {
      digit = true;
    } else if (c != '-' && c != '+' && c != '.' && c != 'e' && c != 'E' && c != ' ' &&
               c != '\t' && c != '\r') {
      return false;
    }
  }
  return digit;
}

}  // namespace

FileKind classify(std::string_view bytes) {
  const std::string_view head = bytes.substr(0, std::min(bytes.size(), head_bytes));
  const std::size_t first = head.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return FileKind::unknown;
  if (head[first] == '{') {
    // Written by bbx-calib with "format" as the first key; a hand-edited file may move it, so
    // the whole head is searched.
    const std::size_t key = head.find("\"format\"");
    if (key != std::string_view::npos &&
        head.substr(key, 64).find("\"bbx-calibration\"") != std::string_view::npos)
      return FileKind::calibration_json;
    return FileKind::scenario_json;
  }
  bool all_numeric = true;
  int numeric = 0;
  std::size_t pos = 0;
  for (int n = 0; n < head_lines && pos < head.size(); ++n) {
    const std::size_t end = std::min(head.find('\n', pos), head.size());
    const std::string_view line = head.substr(pos, end - pos);
    pos = end + 1;
    if (line.starts_with("#[")) return FileKind::dump;
    if (line.empty() || line == "\r") continue;
    if (line.starts_with('#')) continue;  // provenance comment of a bbx CSV
    if (numeric == 0 && !numeric_line(line) && line.find(',') != std::string_view::npos &&
        (line.find("t_s") != std::string_view::npos || line.find("ax_") != std::string_view::npos ||
         line.find("gx_") != std::string_view::npos))
      return FileKind::imu_csv;
    if (numeric_line(line)) {
      ++numeric;
    } else {
      all_numeric = false;
    }
  }
  if (all_numeric && numeric > 0) return FileKind::matlab_txt;
  return FileKind::unknown;
}

std::string_view to_string(FileKind k) {
  switch (k) {
    case FileKind::dump: return "dump";
    case FileKind::imu_csv: return "imu.csv";
    case FileKind::calibration_json: return "calibration JSON";
    case FileKind::scenario_json: return "scenario JSON";
    case FileKind::matlab_txt: return "MATLAB txt";
    case FileKind::unknown: break;
  }
  return "unknown";
}

}  // namespace bbx::io
