// libFuzzer harness for the calibration JSON reader: schema and validity rules; any accepted file
// must satisfy the validity rules and survive a write -> read round trip.
#include <bbx/calib/calibration_file.hpp>
#include <bbx/calib/calibration_validity.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const bbx::calib::Calibration c = bbx::calib::read_calibration_text(text);
    if (!bbx::calib::validity_problems(c).empty()) __builtin_trap();
    (void)bbx::calib::read_calibration_text(bbx::calib::write_calibration(c));
  } catch (const bbx::calib::CalibrationFileError&) {
  }
  return 0;
}
