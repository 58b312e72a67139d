#include "cli.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>

#include <fmt/format.h>

#include <bbx/version.hpp>

namespace bbx::app {

namespace {
std::string tool_name(const CLI::App& app) {
  const CLI::App* root = &app;
  while (root->get_parent() != nullptr) root = root->get_parent();
  return root->get_name();
}

// CLI11 reports the first rule it checks ("--output is required") even when the real problem is
// an unknown option or subcommand; name that one instead.
std::string unknown_argument(const CLI::App& app, int argc, char** argv) {
  const CLI::App* scope = &app;
  const auto subcommands = app.get_subcommands({});
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") break;
    if (a.size() > 1 && a[0] == '-' && !(a[1] >= '0' && a[1] <= '9') && a[1] != '.') {
      std::string name = a.substr(0, a.find('='));
      if (!name.starts_with("--") && name.size() > 2) name = name.substr(0, 2);  // -ofile
      if (scope->get_option_no_throw(name) == nullptr && app.get_option_no_throw(name) == nullptr)
        return "unknown option '" + name + "'";
    } else if (scope == &app && !subcommands.empty()) {
      const auto it = std::find_if(subcommands.begin(), subcommands.end(),
                                   [&a](const CLI::App* sc) { return sc->get_name() == a; });
      if (it == subcommands.end()) return "unknown subcommand '" + a + "'";
      scope = *it;
    }
  }
  return {};
}

// Anything buffered for stdout must reach it: `> /dev/full` or a closed pipe is an output error.
bool stdout_ok() { return std::fflush(stdout) == 0 && std::ferror(stdout) == 0; }
}  // namespace

void setup(CLI::App& app, std::string_view tool, std::string_view extra) {
  app.name(std::string(tool));
  app.set_version_flag("--version",
                       fmt::format("{} {} (git {})", tool, bbx::version_string, bbx::git_hash));
  std::string footer = io::exit_code_help();
  if (!extra.empty()) footer += "\n" + std::string(extra);
  app.footer(footer);
}

void error(std::string_view tool, std::string_view message) {
  fmt::print(stderr, "{}: error: {}\n", tool, message);
}

void warning(std::string_view tool, std::string_view message) {
  fmt::print(stderr, "{}: WARNING: {}\n", tool, message);
}

int run(CLI::App& app, int argc, char** argv, const std::function<io::ExitCode()>& body) {
  const std::string tool = tool_name(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    app.exit(e);
    return stdout_ok() ? 0 : io::to_int(io::ExitCode::output);
  } catch (const CLI::CallForAllHelp& e) {
    app.exit(e);
    return stdout_ok() ? 0 : io::to_int(io::ExitCode::output);
  } catch (const CLI::CallForVersion& e) {
    app.exit(e);
    return stdout_ok() ? 0 : io::to_int(io::ExitCode::output);
  } catch (const CLI::ParseError& e) {
    // CLI11's own codes (106, 109, ...) never leak: every parse error is a usage error.
    const std::string unknown = unknown_argument(app, argc, argv);
    error(tool, unknown.empty() ? std::string(e.what()) : unknown);
    fmt::print(stderr, "Run '{} --help' for the options.\n", tool);
    return io::to_int(io::ExitCode::usage);
  }
  io::ExitCode code = io::ExitCode::internal;
  try {
    code = body();
  } catch (const io::Failure& e) {
    error(tool, e.what());
    code = e.code();
  } catch (const std::bad_alloc&) {
    error(tool, "out of memory");
    code = io::ExitCode::internal;
  } catch (const std::exception& e) {
    error(tool, std::string("internal error: ") + e.what());
    code = io::ExitCode::internal;
  }
  if (!stdout_ok()) {
    error(tool, std::string("error writing standard output: ") + std::strerror(errno));
    if (code == io::ExitCode::ok) code = io::ExitCode::output;
  }
  return io::to_int(code);
}

}  // namespace bbx::app
