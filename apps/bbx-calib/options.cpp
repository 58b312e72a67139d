#include "options.hpp"

#include <utility>

namespace bbx::calib_app {

namespace {

CLI::App* input_command(CLI::App& app, Options& o, const char* name, const char* help, bool writes) {
  auto* sc = app.add_subcommand(name, help);
  sc->add_option("input", o.input, "dump file, CSV with ax_raw.. or ax_mps2.. columns, or - (stdin)")->required();
  sc->add_option("--accel-fs", o.csv.accel_fs_code, "ACCEL_FS_SEL code of raw CSV columns (0..3 = +-2..16 g)")
      ->check(CLI::Range(0, 3))->capture_default_str();
  sc->add_option("--gyro-fs", o.csv.gyro_fs_code, "GYRO_FS_SEL code of raw CSV columns (0..3 = +-250..2000 dps)")
      ->check(CLI::Range(0, 3))->capture_default_str();
  sc->add_flag("--json", o.json, "print JSON instead of the readable summary");
  if (writes) {
    sc->add_option("-o,--output", o.output, "calibration file to write (calib.json)");
    sc->add_option("--base", o.base, "start from this calibration file (other sensors kept)");
    sc->add_flag("--force", o.force, "write even if a quality gate fails (recorded in the file)");
    sc->add_option("--date", o.date, "creation time to record (ISO 8601; default: now, UTC)");
  }
  return sc;
}

}  // namespace

void declare_options(CLI::App& app, Options& o) {
  input_command(app, o, "factory", "self-tests, six-point, min/max and drift check from a dump's #[f f]# / #[l l]#", true)
      ->add_option("--field-uT", o.fit.field_uT, "expected local field (plausibility within x1.5)");
  input_command(app, o, "selftest", "IMU and AK8963 self-test verdicts (and drift) from a dump", false);
  input_command(app, o, "gyro", "gyro bias from a static capture (thesis 2.10)", true)
      ->add_option("--method", o.method, "mean | static-intervals")->default_str("mean");
  auto* accel = input_command(app, o, "accel", "accelerometer calibration from static poses", true);
  accel->add_option("--method", o.method, "six-point | lsq (auto model) | axis | misalignment")->default_str("lsq");
  accel->add_option("--gravity-mps2", o.fit.gravity_mps2, "magnitude to fit |a| to")->capture_default_str();
  auto* mag = input_command(app, o, "mag", "magnetometer hard/soft-iron calibration", true);
  mag->add_option("--method", o.method, "minmax | lq | eye | diag | sym | auto | 2d")->default_str("auto");
  mag->add_option("--field-uT", o.fit.field_uT, "expected local field (plausibility within x1.5)");
  auto* apply = input_command(app, o, "apply", "write a calibrated CSV from an input and a calibration file", false);
  apply->add_option("-c,--calib", o.calib_file, "calibration file")->required();
  apply->add_option("-o,--output", o.output, "CSV to write (default - = stdout)");
  apply->add_option("--meta", o.meta, "sidecar JSON with the provenance (default: the output with .csv "
                                      "replaced by .json; with -o - only if given)");
  auto* check = input_command(app, o, "check", "evaluate a calibration on new data (exit 7 if a check gate fails)", false);
  check->add_option("-c,--calib", o.calib_file, "calibration file")->required();
  check->add_option("--gravity-mps2", o.check.gravity_mps2, "magnitude |a| should have")->capture_default_str();
  check->add_option("--accel-max-mg", o.check.accel_residual_max_mg, "gate: rms |a|-g after correction [mg]")->capture_default_str();
  check->add_option("--gyro-max-dps", o.check.gyro_static_rate_max_dps, "gate: static corrected rate [dps]")->capture_default_str();
  check->add_option("--mag-max-percent", o.check.mag_residual_max_percent, "gate: radial residual [%]")->capture_default_str();
  auto* imp = app.add_subcommand("import", "read the thesis's MATLAB calib_acel/giro/mag.txt into a calibration file");
  for (auto [name, dest] : {std::pair{"--acel", &o.acel}, {"--giro", &o.giro}, {"--mag", &o.mag}})
    imp->add_option(name, *dest, std::string("calib_") + (name + 2) + ".txt");
  imp->add_option("--accel-fs", o.csv.accel_fs_code, "ACCEL_FS_SEL of the MATLAB capture")->check(CLI::Range(0, 3))->capture_default_str();
  imp->add_option("--gyro-fs", o.csv.gyro_fs_code, "GYRO_FS_SEL of the MATLAB capture")->check(CLI::Range(0, 3))->capture_default_str();
  imp->add_option("--field-uT", o.fit.field_uT, "field strength to record (not in calib_mag.txt)");
  imp->add_option("-o,--output", o.output, "calibration file to write");
  imp->add_option("--date", o.date, "creation time to record");
  imp->add_flag("--json", o.json, "print the JSON");
  auto* exp = app.add_subcommand("export", "write calib_acel/giro/mag.txt (thesis MATLAB format)");
  exp->add_option("-c,--calib", o.calib_file, "calibration file")->required();
  exp->add_option("--dir", o.dir, "directory to write into")->default_val(".");
  exp->add_option("--accel-fs", o.csv.accel_fs_code, "ACCEL_FS_SEL to express counts in")->check(CLI::Range(0, 3))->capture_default_str();
  exp->add_option("--gyro-fs", o.csv.gyro_fs_code, "GYRO_FS_SEL to express counts in")->check(CLI::Range(0, 3))->capture_default_str();
}

}  // namespace bbx::calib_app
