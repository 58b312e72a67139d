#pragma once
// Shared front-end plumbing of every bbx tool (docs/exit-codes.md): --version, the exit-code
// table in --help, CLI11 errors mapped to ExitCode::usage with the offending option named, and
// one place that turns a library Failure into its exit code and checks standard output.
//
// Adopting it in a new tool (apps/bbx-NAME/main.cpp):
//   CLI::App app{"bbx-NAME: ..."};
//   bbx::app::setup(app, "bbx-NAME", "tool-specific codes, if any");
//   ... add options ...
//   return bbx::app::run(app, argc, argv, [&] { ...; return bbx::io::ExitCode::ok; });
// and read inputs with bbx::io::read_input, write outputs through bbx::io::Outputs.
#include <functional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

#include <bbx/io/exit_code.hpp>

namespace bbx::app {

/// --version ("NAME VERSION (git HASH)") and the exit-code table (+ `extra`) as the footer.
void setup(CLI::App& app, std::string_view tool, std::string_view extra = {});

/// Parses, runs `body`, maps every failure to the table; checks that stdout was written.
int run(CLI::App& app, int argc, char** argv, const std::function<io::ExitCode()>& body);

/// "NAME: message" on stderr.
void error(std::string_view tool, std::string_view message);
void warning(std::string_view tool, std::string_view message);

}  // namespace bbx::app
