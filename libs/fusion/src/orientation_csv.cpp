#include <bbx/fusion/orientation_csv.hpp>

#include <bbx/fusion/fixed_format.hpp>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace bbx::fusion {
namespace {
constexpr std::size_t flush_bytes = std::size_t{1} << 20;
}  // namespace

// Fixed-point output is exact for a given double (append_fixed, identical to fmt's) and locale
// independent, so the same result always gives the same bytes.
OrientationCsvWriter::OrientationCsvWriter(std::ostream& out) : out_(out) {
  buf_.reserve(flush_bytes + 256);
  fmt::format_to(fmt::appender(buf_), FMT_COMPILE("{}\n"), orientation_csv_header);
}

OrientationCsvWriter::~OrientationCsvWriter() {
  try {
    finish();
  } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw
  }
}

void OrientationCsvWriter::write(const OrientationSample& s) {
  const auto& q = s.nwu_from_f;
  fmt::format_to(fmt::appender(buf_), FMT_COMPILE("{},"), s.index);
  const auto field = [this](double v, int decimals, char end) {
    append_fixed(buf_, v, decimals);
    buf_.push_back(end);
  };
  field(s.t_s, 6, ',');
  field(q.w(), 15, ',');
  field(q.x(), 15, ',');
  field(q.y(), 15, ',');
  field(q.z(), 15, ',');
  field(s.euler.roll_deg, 9, ',');
  field(s.euler.pitch_deg, 9, ',');
  field(s.euler.yaw_deg, 9, '\n');
  if (buf_.size() >= flush_bytes) finish();
}

void OrientationCsvWriter::finish() {
  if (buf_.size() == 0) return;
  out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
  buf_.clear();
}

void write_orientation_csv(std::ostream& out, const FusionResult& result) {
  OrientationCsvWriter writer(out);
  for (const auto& s : result.samples) writer.write(s);
  writer.finish();
}

}  // namespace bbx::fusion
