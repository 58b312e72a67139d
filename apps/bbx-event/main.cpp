// bbx-event: Part 563 crash events of a dump in the vehicle frame (docs/bbx-event.md).
// Exit codes (docs/bbx-event.md): 0 analysed, 1 unreadable input, 2 usage, 3 not a dump,
// 5 cannot write outputs, 6 mounting not estimable (give --mounting).
#include <bbx/calib/calibration_file.hpp>
#include <bbx/calib/imu_model.hpp>
#include <bbx/event/capture.hpp>
#include <bbx/event/report.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/vehicle/mounting.hpp>
#include <bbx/version.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

namespace {

enum ExitCode : int { exit_ok = 0, exit_unreadable = 1, exit_usage = 2, exit_not_a_dump = 3, exit_write = 5, exit_mounting = 6 };

/// All outputs complete or none: each is written to a temporary name, then renamed.
void write_all(const std::filesystem::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> tmp;
  for (const auto& [name, text] : files) {
    const auto t = dir / fmt::format(".{}.tmp-bbx-event", name);
    std::ofstream out(t, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write", t.string()));
    tmp.push_back(t);
  }
  for (std::size_t i = 0; i < files.size(); ++i) std::filesystem::rename(tmp[i], dir / files[i].first);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bbx-event: Part 563 crash events of a black-box dump in the vehicle frame (docs/bbx-event.md)"};
  app.set_version_flag("--version", fmt::format("bbx-event {} (git {})", bbx::version_string, bbx::git_hash));
  std::string input, calib_path, mounting_opt, out_dir;
  bool quiet = false;
  app.add_option("DUMP", input, "dump file")->required();
  app.add_option("--calib", calib_path, "calibration file (bbx-calib); without it the raw datasheet scale is used");
  app.add_option("--mounting", mounting_opt, "FILE | identity | seed (default: estimated from the dump)");
  app.add_option("-o,--output", out_dir, "output directory (created if missing)")->required();
  app.add_flag("-q,--quiet", quiet, "no summary on stdout");
  app.footer("Exit codes: 0 analysed, 1 unreadable input, 2 usage, 3 not a dump, 5 cannot write outputs, "
             "6 mounting not estimable (give --mounting).");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exit_usage;
  }
  bbx::parse::ParseResult dump;
  bbx::calib::Calibration calib;
  std::string mounting_text;
  try {
    dump = bbx::parse::parse_dump_file(input);
    if (!calib_path.empty()) calib = bbx::calib::read_calibration_text(bbx::parse::read_file_bytes(calib_path));
    if (!mounting_opt.empty() && mounting_opt != "identity" && mounting_opt != "seed")
      mounting_text = bbx::parse::read_file_bytes(mounting_opt);
  } catch (const std::exception& e) {
    fmt::print(stderr, "bbx-event: {}\n", e.what());
    return exit_unreadable;
  }
  if (!dump.is_dump) {
    fmt::print(stderr, "bbx-event: {}: not a dump\n", input);
    return exit_not_a_dump;
  }
  const auto samples = bbx::calib::apply_calibration(calib, dump.imu.samples);
  std::vector<std::string> assumed;
  const auto info = bbx::event::capture_info(dump, bbx::version_string, &assumed);
  const bbx::vehicle::Mounting mounting =
      mounting_opt.empty()            ? bbx::vehicle::estimate_mounting(samples, dump.gps.records)
      : mounting_opt == "identity"    ? bbx::vehicle::identity_mounting()
      : mounting_opt == "seed"        ? bbx::vehicle::seed_mounting()
                                      : bbx::vehicle::mounting_from_json(mounting_text);
  if (!mounting.valid) {
    for (const auto& p : mounting.problems) fmt::print(stderr, "bbx-event: mounting: {}\n", p);
    fmt::print(stderr, "bbx-event: the mounting cannot be used; give --mounting FILE|identity|seed\n");
    return exit_mounting;
  }
  bbx::event::Analysis a = bbx::event::analyze(samples, dump.gps.records, info, mounting);
  for (auto& s : assumed) a.limitations.push_back(s);
  if (calib_path.empty()) a.limitations.emplace_back("no calibration file: datasheet scale, sensor offsets uncorrected");
  else a.limitations.push_back(fmt::format("calibration: {}", calib_path));
  try {
    write_all(out_dir, {{"event.json", bbx::event::event_json(a)},
                        {"delta_v.csv", bbx::event::delta_v_csv(a)},
                        {"precrash.csv", bbx::event::precrash_csv(a)},
                        {"acceleration_563.csv", bbx::event::acceleration_csv(a)},
                        {"rollover.csv", bbx::event::rollover_csv(a)}});
  } catch (const std::exception& e) {
    fmt::print(stderr, "bbx-event: {}\n", e.what());
    return exit_write;
  }
  if (!quiet) fmt::print("{}", bbx::event::summary(a));
  return exit_ok;
}
