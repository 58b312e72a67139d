// libFuzzer harness for the MATLAB calib_*.txt readers (thesis Appendix A) and the input
// classification of bbx::io.
#include <bbx/calib/matlab_files.hpp>
#include <bbx/io/file_kind.hpp>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)bbx::io::classify(text);
  try {
    std::istringstream in(text);
    (void)bbx::calib::import_calib_acel(in);
  } catch (const bbx::calib::MatlabFileError&) {
  }
  try {
    std::istringstream in(text);
    (void)bbx::calib::import_calib_giro(in);
  } catch (const bbx::calib::MatlabFileError&) {
  }
  try {
    std::istringstream in(text);
    (void)bbx::calib::import_calib_mag(in);
  } catch (const bbx::calib::MatlabFileError&) {
  }
  return 0;
}
