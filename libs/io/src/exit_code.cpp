#include <bbx/io/exit_code.hpp>

#include <array>

namespace bbx::io {

namespace {
constexpr std::array<ExitCodeRow, 8> table{{
    {ExitCode::ok, "ok", "done; every output written completely"},
    {ExitCode::internal, "internal", "internal error (a bug; please report it)"},
    {ExitCode::usage, "usage", "bad command line (unknown option or subcommand, bad value)"},
    {ExitCode::unreadable, "unreadable input",
     "an input cannot be read (missing, permission, directory, device, closed stdin, over the "
     "size limit)"},
    {ExitCode::invalid, "invalid input",
     "an input is not what it must be (format, impossible values, invalid calibration, no "
     "trustworthy result)"},
    {ExitCode::refused, "refused by a quality gate",
     "a quality gate failed; nothing written unless --force"},
    {ExitCode::output, "output failure",
     "an output cannot be written (same file as an input or another output, disk full, stdout "
     "error); nothing left under a final name"},
    {ExitCode::check_failed, "check failed",
     "tool-specific verdict: bbx-parse --strict found errors; bbx-calib: a self-test, drift or "
     "check gate failed"},
}};
}  // namespace

std::span<const ExitCodeRow> exit_code_table() { return table; }

std::string exit_code_help() {
  std::string s = "Exit codes (docs/exit-codes.md):";
  for (const auto& row : table) {
    s += "\n  " + std::to_string(to_int(row.code)) + "  " + std::string(row.name) + ": " +
         std::string(row.meaning);
  }
  return s;
}

}  // namespace bbx::io
