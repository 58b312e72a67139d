// Acceptance of the one decoder: the same raw records, decoded by the simulator's offline run, by
// the parser reading the simulator's dump, and by the calibration CSV reader reading raw columns,
// give bit-identical SI values and identical decoder flags. A dump of format 1 carries no ST1/ST2,
// so the records compared here are ones whose status says "fresh, no HOFL" (asserted, not
// assumed); the status-only cases are covered by decode_test.
#include <gtest/gtest.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <bbx/calib/sample_csv.hpp>
#include <bbx/imu/decode.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/sim/dump.hpp>
#include <bbx/sim/offline_run.hpp>

namespace bbx::imu {
namespace {

std::string raw_csv(const std::vector<ImuSample>& samples) {
  std::string out = "index,ax_raw,ay_raw,az_raw,gx_raw,gy_raw,gz_raw,mx_raw,my_raw,mz_raw\n";
  for (const ImuSample& s : samples) {
    out += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", s.index, s.accel_raw.xyz[0],
                       s.accel_raw.xyz[1], s.accel_raw.xyz[2], s.gyro_raw.xyz[0], s.gyro_raw.xyz[1],
                       s.gyro_raw.xyz[2], s.mag_raw.xyz[0], s.mag_raw.xyz[1], s.mag_raw.xyz[2]);
  }
  return out;
}

void expect_same(const ImuSample& a, const ImuSample& b, const char* what, std::size_t i) {
  ASSERT_EQ(a.accel_raw, b.accel_raw) << what << " " << i;
  ASSERT_EQ(a.gyro_raw, b.gyro_raw) << what << " " << i;
  ASSERT_EQ(a.mag_raw, b.mag_raw) << what << " " << i;
  for (Eigen::Index k = 0; k < 3; ++k) {  // bitwise: the same function on the same counts
    ASSERT_EQ(a.accel_mps2[k], b.accel_mps2[k]) << what << " " << i;
    ASSERT_EQ(a.gyro_rads[k], b.gyro_rads[k]) << what << " " << i;
    ASSERT_EQ(a.mag_uT[k], b.mag_uT[k]) << what << " " << i;
  }
  ASSERT_EQ(a.flags & decoder_flags, b.flags & decoder_flags) << what << " " << i;
}

/// Decodes `sim`'s samples through the dump (parser) and the raw CSV (calib) and compares.
void check_three_paths(const sim::SimResult& sim, const sim::Scenario& scenario) {
  const parse::ParseResult parsed = parse::parse_dump(sim::write_dump(sim));
  ASSERT_EQ(parsed.error_count(), 0u);
  ASSERT_EQ(parsed.imu.samples.size(), sim.samples.size());

  calib::CsvInputParams csv_params;
  csv_params.accel_fs_code = scenario.sensor.accel_fs_code;
  csv_params.gyro_fs_code = scenario.sensor.gyro_fs_code;
  csv_params.mag_output_bits = scenario.sensor.mag_output_bits;
  csv_params.mag_asa = scenario.errors.mag.asa;
  std::istringstream csv(raw_csv(sim.samples));
  const calib::SampleTable table = calib::read_sample_csv(csv, csv_params);
  ASSERT_EQ(table.samples.size(), sim.samples.size());

  for (std::size_t i = 0; i < sim.samples.size(); ++i) {
    expect_same(sim.samples[i], parsed.imu.samples[i], "parser", i);
    expect_same(sim.samples[i], table.samples[i], "csv", i);
  }
}

sim::Scenario crash_scenario() {
  sim::Scenario s;
  s.gps.enabled = false;
  s.sensor.accel_fs_code = 2;  // +-8 g: a 20 g pulse saturates the accelerometer
  s.errors.mag.asa = {179, 180, 167};
  sim::DriveSegment d;
  d.duration_s = 4.0;
  d.speed_end_kmh = 60.0;
  s.segments.emplace_back(d);
  sim::CrashSegment c;
  c.duration_s = 0.1;
  c.peak_g = 20.0;
  c.stop_s = 1.0;
  s.segments.emplace_back(c);
  return s;
}

TEST(ThreePaths, SimulatedCrashDecodesIdentically) {
  const sim::Scenario scenario = crash_scenario();
  const sim::SimResult r = sim::simulate(scenario, 5);
  std::size_t saturated = 0;
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    // The comparison is only meaningful for what a format 1 record can carry.
    ASSERT_TRUE(r.registers[i].mag.drdy) << i;
    ASSERT_FALSE(r.registers[i].mag.hofl) << i;
    if ((r.samples[i].flags & flag_accel_saturated) != 0) ++saturated;
  }
  EXPECT_GT(saturated, 0u);  // the flag path is exercised, not only the values
  check_three_paths(r, scenario);
}

TEST(ThreePaths, EdgeRecordsDecodeIdentically) {
  // Hand-made records at every limit of the rules, written by the simulator's dump writer.
  const sim::Scenario scenario = crash_scenario();
  sim::SimResult r = sim::simulate(scenario, 5);
  r.crashes.clear();
  const std::vector<std::array<std::int16_t, 9>> edges{
      {0, 0, 0, 0, 0, 0, 0, 0, 0},
      {32767, -32768, 1, 32767, -32768, -1, 32760, -32760, 0},
      {-32767, 32766, 0, -32767, 32766, 0, 32761, 0, 0},
      {0, 0, 0, 0, 0, 0, -32768, -32768, -32768},
      {100, -100, 4096, 16, -16, 0, -32761, 12, -1628},
  };
  r.samples.resize(edges.size());
  r.registers.resize(edges.size());
  const ScaleCodes codes{scenario.sensor.accel_fs_code, scenario.sensor.gyro_fs_code,
                         scenario.sensor.mag_output_bits,
                         {scenario.errors.mag.asa[0], scenario.errors.mag.asa[1],
                          scenario.errors.mag.asa[2]}};
  for (std::size_t i = 0; i < edges.size(); ++i) {
    ImuSample s;
    s.index = static_cast<std::uint32_t>(i);
    for (std::size_t k = 0; k < 3; ++k) {
      s.accel_raw.xyz[k] = edges[i][k];
      s.gyro_raw.xyz[k] = edges[i][3 + k];
      s.mag_raw.xyz[k] = edges[i][6 + k];
    }
    decode(s, scales_from_codes(codes), MagStatus{});  // as the simulator does: fresh, no HOFL
    r.samples[i] = s;
  }
  check_three_paths(r, scenario);
  EXPECT_EQ(r.samples[1].flags,
            static_cast<std::uint32_t>(flag_accel_saturated | flag_gyro_saturated));
  EXPECT_EQ(r.samples[2].flags, static_cast<std::uint32_t>(flag_mag_overflow));
  EXPECT_EQ(r.samples[3].flags, static_cast<std::uint32_t>(flag_mag_overflow));
  EXPECT_EQ(r.samples[4].flags, static_cast<std::uint32_t>(flag_mag_overflow));
}

}  // namespace
}  // namespace bbx::imu
