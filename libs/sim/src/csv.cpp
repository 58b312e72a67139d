#include <bbx/sim/csv.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <bbx/sim/scenario_json.hpp>

namespace bbx::sim {

void write_truth_csv(std::ostream& out, const SimResult& r) { write_truth_csv(out, r.truth); }

void write_truth_csv(std::ostream& out, const std::vector<TruthState>& truth) {
  out << "# bbx-sim truth: ned_from_mpu quaternion (Hamilton, w x y z), gyro/accel in the MPU frame,"
         " mag in the AK8963 frame, position/velocity/acceleration in NED from the scenario origin,"
         " body Euler ZYX (heading clockwise from north), crash delta-V in the body frame at the"
         " pulse start (docs/scenarios.md)\n";
  out << "t_s,qw,qx,qy,qz,gx_rads,gy_rads,gz_rads,ax_mps2,ay_mps2,az_mps2,mx_uT,my_uT,mz_uT,"
         "pn_m,pe_m,pd_m,vn_mps,ve_mps,vd_mps,an_mps2,ae_mps2,ad_mps2,speed_mps,heading_deg,"
         "pitch_deg,roll_deg,crash_dvx_mps,crash_dvy_mps,crash_dvz_mps,segment\n";
  for (const TruthState& s : truth) {
    const auto& q = s.ned_from_mpu;
    out << fmt::format(
        "{:.4f},{:.9f},{:.9f},{:.9f},{:.9f},{:.9f},{:.9f},{:.9f},{:.6f},{:.6f},{:.6f},{:.4f},{:.4f},"
        "{:.4f},{:.4f},{:.4f},{:.4f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},{:.5f},"
        "{:.5f},{:.5f},{:.5f},{:.5f},{}\n",
        s.t_s, q.w(), q.x(), q.y(), q.z(), s.gyro_in_mpu_rads.x(), s.gyro_in_mpu_rads.y(),
        s.gyro_in_mpu_rads.z(), s.accel_in_mpu_mps2.x(), s.accel_in_mpu_mps2.y(),
        s.accel_in_mpu_mps2.z(), s.mag_in_mag_uT.x(), s.mag_in_mag_uT.y(), s.mag_in_mag_uT.z(),
        s.position_ned_m.x(), s.position_ned_m.y(), s.position_ned_m.z(), s.velocity_ned_mps.x(),
        s.velocity_ned_mps.y(), s.velocity_ned_mps.z(), s.accel_ned_mps2.x(), s.accel_ned_mps2.y(),
        s.accel_ned_mps2.z(), s.speed_mps, s.heading_deg, s.pitch_deg, s.roll_deg,
        s.crash_delta_v_body_mps.x(), s.crash_delta_v_body_mps.y(), s.crash_delta_v_body_mps.z(),
        s.segment);
  }
}

void write_samples_csv(std::ostream& out, const SimResult& r) {
  out << "# bbx-sim samples: register values at each data-ready tick (accel/temp/gyro big-endian"
         " int16 as read, MPU frame; AK8963 HX..HZ before ASA, AK8963 frame; st1/st2 status bytes)"
         " and their datasheet SI conversion (bbx::parse scales, mag with ASA)\n";
  out << "index,t_s,ax_raw,ay_raw,az_raw,temp_raw,gx_raw,gy_raw,gz_raw,mx_raw,my_raw,mz_raw,st1,st2,"
         "ax_mps2,ay_mps2,az_mps2,gx_rads,gy_rads,gz_rads,mx_uT,my_uT,mz_uT,flags\n";
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const auto& s = r.samples[i];
    const auto& reg = r.registers[i];
    out << fmt::format(
        "{},{:.3f},{},{},{},{},{},{},{},{},{},{},{},{},{:.6f},{:.6f},{:.6f},{:.7f},{:.7f},{:.7f},"
        "{:.4f},{:.4f},{:.4f},{}\n",
        s.index, s.t_s, s.accel_raw.xyz[0], s.accel_raw.xyz[1], s.accel_raw.xyz[2],
        reg.mpu.temp_raw, s.gyro_raw.xyz[0], s.gyro_raw.xyz[1], s.gyro_raw.xyz[2], s.mag_raw.xyz[0],
        s.mag_raw.xyz[1], s.mag_raw.xyz[2], reg.mag.st1(), reg.mag.st2(), s.accel_mps2.x(),
        s.accel_mps2.y(), s.accel_mps2.z(), s.gyro_rads.x(), s.gyro_rads.y(), s.gyro_rads.z(),
        s.mag_uT.x(), s.mag_uT.y(), s.mag_uT.z(), s.flags);
  }
}

void write_nmea(std::ostream& out, const SimResult& r) {
  for (const NmeaSentence& s : r.nmea) out << s.text;
}

void write_sim_json(std::ostream& out, const SimResult& r, const Scenario& scenario,
                    std::uint64_t seed) {
  using nlohmann::json;
  auto vec = [](const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); };
  json crashes = json::array();
  for (const CrashTruth& c : r.crashes) {
    crashes.push_back({{"segment", c.segment}, {"t0_s", c.t0_s}, {"duration_s", c.duration_s},
                       {"peak_mps2", c.peak_mps2}, {"delta_v_mps", c.delta_v_mps},
                       {"delta_v_kmh", c.delta_v_mps * 3.6},
                       {"direction_ned", vec(c.direction_ned)},
                       {"delta_v_body_mps", vec(c.delta_v_body_mps)}, {"pdof_deg", c.pdof_deg},
                       {"shape", c.shape}});
  }
  json j = {{"generator", "bbx-sim"},
            {"seed", seed},
            {"samples", r.samples.size()},
            {"sample_rate_hz", r.mpu_config.sample_rate_hz()},
            {"crashes", crashes},
            {"scenario", json::parse(scenario_to_json(scenario))}};
  out << j.dump(2) << "\n";
}

}  // namespace bbx::sim
