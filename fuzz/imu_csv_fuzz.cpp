// libFuzzer harness for the imu.csv readers: the calibration CSV reader and bbx-fuse's driver
// (classification, CSV reader, range checks, fusion). No input may crash, hang, trip a sanitizer,
// or produce a non-finite orientation without an error.
#include <bbx/calib/sample_csv.hpp>
#include <bbx/fusion/fuse_input.hpp>
#include <bbx/io/exit_code.hpp>
#include <bbx/io/file_kind.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    std::istringstream in(bytes);
    const auto table = bbx::calib::read_sample_csv(in);
    (void)table;
  } catch (const bbx::calib::CsvError&) {
  }
  bbx::io::Input input;
  input.name = "fuzz.csv";
  input.bytes = bytes;
  input.kind = bbx::io::FileKind::imu_csv;
  bbx::fusion::FuseInputParams p;
  p.alignment = "seed";
  p.input_format = "csv";
  p.fuse.mode = size % 2 == 0 ? bbx::fusion::FusionMode::marg : bbx::fusion::FusionMode::imu;
  std::ostringstream out;
  try {
    (void)bbx::fusion::fuse_input(input, nullptr, p, out);
    // Every output line must be finite: "nan" or "inf" only with an error.
    const std::string text = out.str();
    if (text.find("nan") != std::string::npos || text.find("inf") != std::string::npos) __builtin_trap();
  } catch (const bbx::io::Failure&) {
  }
  return 0;
}
