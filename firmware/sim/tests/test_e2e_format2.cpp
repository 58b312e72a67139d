// SPDX-License-Identifier: GPL-3.0-or-later
// Firmware 2 / dump format 2 on the rig (issue 14 acceptance 1, 3, 4, 5). Truth is the simulator:
// the NMEA stream libs/sim generated for the scenario, the tick times the virtual MPU latched
// (mpu_log.csv) and the scenario's crash truth; never the firmware's own output.
#include <bbx/parse/dump.hpp>
#include <bbx/rig/rig_run.hpp>
#include <bbx/sim/scenario_json.hpp>
#include <bbx/sim/offline_run.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace bbx::rig {
namespace {

const std::string rig_dir = BBX_SOURCE_DIR "/testdata/rig/";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Scenario path of a committed dump (its command.txt: "bbx-rig ... --scenario PATH ...").
std::string scenario_of(const std::string& name) {
  std::istringstream in(read_text(rig_dir + name + "/command.txt"));
  std::string w;
  while (in >> w)
    if (w == "--scenario" && in >> w) return BBX_SOURCE_DIR "/" + w;
  return {};
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  return out;
}

// One NMEA epoch of the simulator's stream: fields of each sentence type by name.
struct Epoch {
  std::map<std::string, std::vector<std::string>> by_type;  // "RMC" -> fields
};

std::vector<Epoch> nmea_epochs(const bbx::sim::SimResult& sim) {
  std::vector<Epoch> out;
  double t = -1.0;
  for (const auto& s : sim.nmea) {
    if (out.empty() || s.t_epoch_s != t) {
      out.emplace_back();
      t = s.t_epoch_s;
    }
    const auto star = s.text.find('*');
    const auto f = split(s.text.substr(1, star - 1), ',');
    out.back().by_type[f[0].substr(2)] = f;
  }
  return out;
}

double seconds_of_day(const std::string& hhmmss) {
  return std::stod(hhmmss.substr(0, 2)) * 3600.0 + std::stod(hhmmss.substr(2, 2)) * 60.0 +
         std::stod(hhmmss.substr(4));
}

// Acceptance 1: every bundled rig dump with GPS records.
class GpsEpochs : public ::testing::TestWithParam<const char*> {};

TEST_P(GpsEpochs, EveryRecordHoldsOneEpochOfTheSimulatorsStream) {
  const std::string name = GetParam();
  const auto parsed = bbx::parse::parse_dump_file(rig_dir + name + "/dump.txt");
  ASSERT_EQ(parsed.error_count(), 0u);
  ASSERT_EQ(parsed.format_version, 2);
  ASSERT_FALSE(parsed.gps.records.empty());
  const auto scenario = bbx::sim::load_scenario_file(scenario_of(name));
  const auto sim = bbx::sim::simulate(scenario, scenario.seed);
  std::map<std::string, const Epoch*> by_time;
  const auto epochs = nmea_epochs(sim);
  for (const Epoch& e : epochs)
    if (e.by_type.count("RMC")) by_time[e.by_type.at("RMC")[1]] = &e;
  std::size_t compared = 0;
  for (const auto& r : parsed.gps.records) {
    SCOPED_TRACE(name + " g record line " + std::to_string(r.line));
    if (r.speed_kmh && r.speed_knots) {
      EXPECT_NEAR(*r.speed_kmh, *r.speed_knots * 1.852, 0.2);
    }
    ASSERT_TRUE(r.stamps.has_value());
    const std::string t(r.raw("utc_time"));
    ASSERT_FALSE(t.empty());
    const auto it = by_time.find(t);
    ASSERT_NE(it, by_time.end()) << "no simulator epoch at " << t;
    const auto& e = it->second->by_type;
    // Altitude/satellites (GGA), DOPs (GSA) and km/h (VTG) are those of the same fix time.
    if (r.stamps->sentences & bbx::parse::gps_sentence_gga) {
      EXPECT_EQ(std::string(r.raw("altitude")), e.at("GGA")[9]);
      EXPECT_EQ(std::string(r.raw("satellites")), e.at("GGA")[7]);
      EXPECT_EQ(e.at("GGA")[1], t);
    }
    if (r.stamps->sentences & bbx::parse::gps_sentence_gsa) {
      EXPECT_EQ(std::string(r.raw("pdop")), e.at("GSA")[15]);
      EXPECT_EQ(std::string(r.raw("vdop")), e.at("GSA")[17]);
    }
    if (r.stamps->sentences & bbx::parse::gps_sentence_vtg) {
      EXPECT_EQ(std::string(r.raw("speed_kmh")), e.at("VTG")[7].empty() ? "" : e.at("VTG")[7]);
    }
    ++compared;
  }
  EXPECT_GT(compared, 5u);
}

INSTANTIATE_TEST_SUITE_P(Rig, GpsEpochs,
                         ::testing::Values("e2e_short_crash", "city_drive_frontal_crash", "side_impact",
                                           "rollover"));

// Tick times of the virtual MPU (scenario seconds), in the order latched.
std::vector<std::pair<double, std::array<int, 6>>> read_ticks(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::pair<double, std::array<int, 6>>> out;
  while (std::getline(in, line)) {
    double t;
    int v[7];
    if (std::sscanf(line.c_str(), "%lf,%d,%d,%d,%d,%d,%d,%d", &t, &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
                    &v[6]) != 8)
      continue;
    out.push_back({t, {v[0], v[1], v[2], v[4], v[5], v[6]}});
  }
  return out;
}

// Acceptance 3: UTC of the trigger sample (the crash's time zero) from the PPS stamps.
class CrashUtc : public ::testing::TestWithParam<const char*> {};

TEST_P(CrashUtc, TriggerSampleUtcFromPpsWithin20msOfTheSimulator) {
  const std::string name = GetParam();
  const auto parsed = bbx::parse::parse_dump_file(rig_dir + name + "/dump.txt");
  ASSERT_EQ(parsed.error_count(), 0u);
  ASSERT_TRUE(parsed.imu.trigger_sample.has_value());
  ASSERT_EQ(parsed.imu.missing_samples, 0u);
  const auto first = parsed.imu.header.integer("first_sample_number");
  ASSERT_TRUE(first.has_value());
  const double period_s = *parsed.imu.sample_period_s;
  const double k_trig = static_cast<double>(*first + static_cast<std::int64_t>(*parsed.imu.trigger_sample));
  // (sample number, UTC of its data-ready edge) from every PPS-stamped record.
  std::vector<std::pair<double, double>> pps;
  for (const auto& r : parsed.gps.records)
    if (r.stamps && r.stamps->pps_sample)
      pps.push_back({static_cast<double>(*r.stamps->pps_sample),
                     seconds_of_day(std::string(r.raw("utc_time"))) - 1e-6 * static_cast<double>(*r.stamps->pps_offset_us)});
  ASSERT_GE(pps.size(), 2u);
  // The two PPS records nearest the trigger: the sample period comes from them, not the datasheet.
  std::sort(pps.begin(), pps.end(), [&](const auto& a, const auto& b) {
    return std::fabs(a.first - k_trig) < std::fabs(b.first - k_trig);
  });
  const auto [k1, u1] = pps[0];
  const auto [k2, u2] = pps[1];
  const double utc_trig = u1 + (k_trig - k1) * (u2 - u1) / (k2 - k1);
  EXPECT_NEAR((u2 - u1) / (k2 - k1), period_s, 1e-3 * period_s);
  // Truth: the scenario time the virtual MPU latched that sample, on the scenario's UTC.
  const auto ticks = read_ticks(rig_dir + name + "/mpu_log.csv");
  const auto& s0 = parsed.imu.samples.front();
  std::size_t j = 0;
  while (j < ticks.size() && !(ticks[j].second[0] == s0.accel_raw.xyz[0] && ticks[j].second[1] == s0.accel_raw.xyz[1] &&
                               ticks[j].second[2] == s0.accel_raw.xyz[2] && ticks[j].second[3] == s0.gyro_raw.xyz[0] &&
                               ticks[j].second[4] == s0.gyro_raw.xyz[1] && ticks[j].second[5] == s0.gyro_raw.xyz[2]))
    ++j;
  ASSERT_LT(j + *parsed.imu.trigger_sample, ticks.size());
  const double t_trig = ticks[j + *parsed.imu.trigger_sample].first;
  const auto scenario = bbx::sim::load_scenario_file(scenario_of(name));
  const double utc0 = seconds_of_day(scenario.gps.utc_start.substr(11, 2) + scenario.gps.utc_start.substr(14, 2) +
                                     scenario.gps.utc_start.substr(17, 2));
  EXPECT_NEAR(utc_trig, utc0 + t_trig, 0.020) << name << ": UTC from the dump minus truth = "
                                              << (utc_trig - utc0 - t_trig) * 1e3 << " ms";
  RecordProperty("utc_error_ms", std::to_string((utc_trig - utc0 - t_trig) * 1e3));
}

INSTANTIATE_TEST_SUITE_P(Rig, CrashUtc,
                         ::testing::Values("e2e_short_crash", "city_drive_frontal_crash", "side_impact",
                                           "rollover"));

// Acceptance 4a: the bundled rollover triggers on the rollover sensor and the dump holds the roll.
TEST(Rollover, TriggersDuringTheRollAndTheDumpHoldsIt) {
  const auto parsed = bbx::parse::parse_dump_file(rig_dir + "rollover/dump.txt");
  ASSERT_EQ(parsed.error_count(), 0u);
  EXPECT_EQ(parsed.poweron.integer("trigger_source"), 2);
  EXPECT_EQ(parsed.poweron.yes_no("event_locked"), true);
  EXPECT_EQ(parsed.poweron.integer("lock_reason"), 2);
  ASSERT_TRUE(parsed.imu.trigger_sample.has_value());
  const auto scenario = bbx::sim::load_scenario_file(scenario_of("rollover"));
  const auto sim = bbx::sim::simulate(scenario, scenario.seed);
  ASSERT_EQ(sim.crashes.size(), 1u);
  const auto ticks = read_ticks(rig_dir + "rollover/mpu_log.csv");
  const auto& s0 = parsed.imu.samples.front();
  std::size_t j = 0;
  while (j < ticks.size() && !(ticks[j].second[0] == s0.accel_raw.xyz[0] && ticks[j].second[3] == s0.gyro_raw.xyz[0] &&
                               ticks[j].second[4] == s0.gyro_raw.xyz[1] && ticks[j].second[5] == s0.gyro_raw.xyz[2]))
    ++j;
  const double t_trig = ticks[j + *parsed.imu.trigger_sample].first;
  EXPECT_GE(t_trig, sim.crashes[0].t0_s);
  EXPECT_LE(t_trig, sim.crashes[0].t0_s + 2.0);  // the roll takes 2 s (scenario rotation_s)
  // The whole roll is in the dump: the integrated rate vector from 1 s before the trigger to the
  // end turns through one revolution (360 deg about body x).
  Eigen::Vector3d angle = Eigen::Vector3d::Zero();
  const double dt = *parsed.imu.sample_period_s;
  for (std::size_t i = *parsed.imu.trigger_sample - 100; i < parsed.imu.samples.size(); ++i)
    angle += parsed.imu.samples[i].gyro_rads * dt;
  EXPECT_NEAR(angle.norm() * 180.0 / M_PI, 360.0, 30.0);
}

RigRun live(const std::string& scenario, const std::string& marker, std::optional<double> limit) {
  RigParams p;
  p.elf_path = BBX_FIRMWARE_ELF;
  p.scenario_path = BBX_RIG_TEST_DIR "/scenarios/" + scenario;
  p.marker_line = marker;
  p.time_limit_s = limit;
  return run_rig(p);
}

// Acceptance 4b: a bump above 4 g but below Part 563's 8 km/h in 150 ms is an event, not locked.
TEST(Events, BumpBelowPart563ThresholdDoesNotLock) {
  const RigRun run = live("e2e_bump.json", "#[end]#", std::nullopt);
  const auto parsed = bbx::parse::parse_dump(run.uart0);
  ASSERT_EQ(parsed.error_count(), 0u);
  ASSERT_TRUE(parsed.imu.trigger_sample.has_value());
  const auto dv = parsed.poweron.integer("delta_v_kmh_x10");
  ASSERT_TRUE(dv.has_value());
  EXPECT_LT(*dv, 80);
  EXPECT_NEAR(static_cast<double>(*dv) / 10.0, 5.0, 1.5);  // scenario: 5 km/h
  EXPECT_EQ(parsed.poweron.yes_no("event_locked"), false);
  ASSERT_EQ(parsed.events.records.size(), 1u);
  EXPECT_FALSE(parsed.events.records[0].locked());
  EXPECT_EQ(parsed.events.header.integer("copy_locked"), 0);
}

// Acceptance 4c: a second crash after a locked one keeps the first.
TEST(Events, SecondCrashAfterALockedOneKeepsTheFirst) {
  const RigRun run = live("e2e_two_crashes.json", "", 23.0);
  std::vector<std::string> dumps;
  for (std::size_t b = run.uart0.find("#[bbx 2]#"); b != std::string::npos;) {
    const std::size_t e = run.uart0.find("#[end]#", b);
    ASSERT_NE(e, std::string::npos) << "second dump incomplete at the time limit";
    dumps.push_back(run.uart0.substr(b, e + 8 - b));
    b = run.uart0.find("#[bbx 2]#", e);
  }
  ASSERT_EQ(dumps.size(), 2u);
  const auto d1 = bbx::parse::parse_dump(dumps[0]);
  const auto d2 = bbx::parse::parse_dump(dumps[1]);
  ASSERT_EQ(d1.error_count(), 0u);
  ASSERT_EQ(d2.error_count(), 0u);
  EXPECT_EQ(d1.poweron.yes_no("event_locked"), true);   // 30 km/h >= 25 km/h
  EXPECT_EQ(d1.poweron.integer("lock_reason"), 1);
  EXPECT_EQ(d2.poweron.yes_no("event_locked"), false);  // 15 km/h
  EXPECT_EQ(d2.poweron.integer("event_number"), 2);
  ASSERT_EQ(d2.events.records.size(), 2u);
  const auto& first = d2.events.records[0];
  EXPECT_EQ(first.number, 1u);
  EXPECT_TRUE(first.locked());
  EXPECT_NEAR(first.delta_v_kmh, 30.0, 3.0);
  EXPECT_EQ(first.samples_written, static_cast<std::uint32_t>(*d1.imu.header.integer("last_address") / 18 + 1));
  EXPECT_EQ(d2.events.records[1].number, 2u);
  EXPECT_FALSE(d2.events.records[1].locked());
  EXPECT_NEAR(d2.events.records[1].delta_v_kmh, 15.0, 2.0);
}

// Format 2 marks a magnetometer reading that is not new; the parser flags exactly those.
TEST(MagNotNew, FlaggedSamplesMatchTheHealthCounter) {
  const auto parsed = bbx::parse::parse_dump_file(rig_dir + "e2e_short_crash/dump.txt");
  ASSERT_EQ(parsed.error_count(), 0u);
  std::size_t flagged = 0;
  for (const auto& s : parsed.imu.samples) {
    if ((s.flags & bbx::imu::flag_mag_not_ready) == 0) continue;
    ++flagged;
    EXPECT_EQ(s.flags & bbx::imu::flag_mag_overflow, 0u);
  }
  EXPECT_GT(flagged, 0u);
  EXPECT_EQ(parsed.health.integer("mag_not_ready"), static_cast<std::int64_t>(flagged));
}

}  // namespace
}  // namespace bbx::rig
