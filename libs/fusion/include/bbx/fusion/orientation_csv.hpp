#pragma once
// bbx-fuse's output table: index,t_s,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg (docs/fusion.md).
// Fixed-point formatting so the same result always gives the same bytes: t_s with 6 decimals,
// quaternion components with 15 (about full double precision in [-1, 1]), angles with 9.
#include <ostream>

#include <vector>

#include <bbx/platform/ordered_writer.hpp>

#include <bbx/fusion/fuse.hpp>

namespace bbx::fusion {

inline constexpr const char* orientation_csv_header =
    "index,t_s,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg";

/// Incremental writer (for fuse()'s streaming form): header on construction, one line per
/// write(); lines are formatted in chunks on a worker thread and written in order
/// (bbx/platform/ordered_writer.hpp). finish() writes the rest (also done by the destructor, errors
/// ignored there). Check the stream's state after finish().
class OrientationCsvWriter {
 public:
  explicit OrientationCsvWriter(std::ostream& out);
  OrientationCsvWriter(const OrientationCsvWriter&) = delete;
  OrientationCsvWriter& operator=(const OrientationCsvWriter&) = delete;
  ~OrientationCsvWriter();
  void write(const OrientationSample& s);
  void finish();
 private:
  void submit_pending();
  std::vector<OrientationSample> pending_;
  platform::OrderedWriter writer_;
};

/// Writes the header line and one line per sample ("\n" line ends).
void write_orientation_csv(std::ostream& out, const FusionResult& result);

}  // namespace bbx::fusion
