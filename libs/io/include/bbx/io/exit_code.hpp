#pragma once
// The one exit-code table of every bbx tool (docs/exit-codes.md). Libraries classify a failure
// with an ExitCode (bbx::io::Failure); apps return it from main.
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace bbx::io {

enum class ExitCode : int {
  ok = 0,
  internal = 1,     ///< a bug: an unexpected exception (please report it)
  usage = 2,        ///< bad command line: unknown option or subcommand, bad value
  unreadable = 3,   ///< an input cannot be read: missing, permission, directory, device,
                    ///< closed stdin, larger than the input limit
  invalid = 4,      ///< an input was read but is not what it must be: wrong format, impossible
                    ///< values, invalid calibration, processing found no trustworthy result
  refused = 5,      ///< refused by a quality gate (nothing written unless --force)
  output = 6,       ///< an output cannot be written: collides with an input or another output,
                    ///< disk full, write error on standard output
  check_failed = 7, ///< tool-specific verdict: bbx-parse --strict found errors; bbx-calib
                    ///< selftest/factory: a self-test failed or the drift check asks for
                    ///< recalibration; bbx-calib check: a check gate failed
};

struct ExitCodeRow {
  ExitCode code;
  std::string_view name;
  std::string_view meaning;
};

/// Every row of the table, in code order (docs/exit-codes.md is checked against it).
[[nodiscard]] std::span<const ExitCodeRow> exit_code_table();

/// "Exit codes: 0 ok, 1 internal, ..." for a tool's --help footer.
[[nodiscard]] std::string exit_code_help();

[[nodiscard]] constexpr int to_int(ExitCode c) { return static_cast<int>(c); }

/// A failure with its exit class; what() names the file/line/field concerned.
class Failure : public std::runtime_error {
 public:
  Failure(ExitCode code, const std::string& what) : std::runtime_error(what), code_(code) {}
  [[nodiscard]] ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

}  // namespace bbx::io
