#pragma once
// bbx-calib's command line: the Options of every subcommand and their CLI11 declarations.
#include <string>

#include <CLI/CLI.hpp>

#include <bbx/calib/check.hpp>
#include <bbx/calib/command.hpp>

namespace bbx::calib_app {

struct Options {
  std::string command, input, output, meta, base, calib_file, method, date, acel, giro, mag, dir;
  bool json = false, force = false;
  calib::CsvInputParams csv;
  calib::FitCommandParams fit;
  calib::CheckParams check;
};

/// Declares every subcommand and option of bbx-calib into `o`.
void declare_options(CLI::App& app, Options& o);

}  // namespace bbx::calib_app
