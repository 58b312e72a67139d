#pragma once
// Test harness: a scenario run through the offline simulator, calibrated with the simulator's true
// errors, its NMEA turned into GPS records the way firmware 1 stores them (RMC of the epoch with
// the previous epoch's GGA/GSA, stamped with the sample at the RMC's last byte), navigated, and
// compared with the truth. Metrics are over t >= 10 s.
#include <string>
#include <vector>

#include <bbx/calib/calibration.hpp>
#include <bbx/nav/navigate.hpp>
#include <bbx/sim/scenario.hpp>
#include <bbx/sim/offline_run.hpp>

namespace navtest {

struct Drive {
  bbx::sim::Scenario scenario;
  bbx::sim::SimResult sim;
  std::vector<bbx::imu::ImuSample> calibrated;
  std::vector<bbx::nav::GpsFix> gps;
};

/// The calibration that removes the simulator's true errors (gyro bias, accel offset and matrix,
/// hard and soft iron; the gyro scale / misalignment stays, as bbx::calib leaves it).
bbx::calib::Calibration true_calibration(const bbx::sim::DeviceErrors& e);
/// name: file in testdata/scenarios (without .json).
bbx::sim::Scenario load_drive_scenario(const std::string& name);
/// load_drive_scenario + simulate_scenario. seed 0: the scenario's own noise seed.
Drive simulate_drive(const std::string& name, std::uint64_t seed = 0);
/// The scenario through the offline simulator, calibrated with true_calibration, GPS as firmware 1
/// stores it.
Drive simulate_scenario(bbx::sim::Scenario scenario, std::uint64_t seed = 0);
std::vector<bbx::nav::GpsFix> firmware1_gps(const bbx::sim::SimResult& sim, const bbx::sim::Scenario& s);
/// The defaults with earth_rotation off: libs/sim does not model the Earth rate.
bbx::nav::NavParams sim_params();
/// The navigator's input for a drive: samples, fixes, mounting, the scenario's gravity and the
/// DLPF delays of its sensor configuration (register-map table, imu_delay.hpp).
bbx::nav::NavInput nav_input(const Drive& d);

struct Metrics {
  double roll_rms_deg = 0, roll_max_deg = 0, pitch_rms_deg = 0, pitch_max_deg = 0;
  double heading_rms_deg = 0, heading_max_deg = 0;
  double speed_rms_kmh = 0, speed_max_kmh = 0;
  double position_rms_m = 0;
  double position_sigma_rms_m = 0;  ///< RMS of the reported horizontal position sigma
  double nees_mean = 0;           ///< attitude NEES averaged over samples (expected 3)
  double nees_axis[3] = {0, 0, 0};  ///< per body axis: mean e_k^2 / P_kk (expected 1 each)
  double nees_inside_95 = 0;      ///< fraction of samples with NEES <= chi2(3, 0.95) = 7.815
  double window_s = 0;            ///< time span the metrics cover
};

/// Wilson-Hilferty approximation of the chi-square quantile with `dof` degrees of freedom at the
/// standard-normal quantile z (Wilson & Hilferty 1931; within 0.1 % for dof >= 30).
double chi2_quantile(double dof, double z);

Metrics compare(const Drive& d, const std::vector<bbx::nav::NavSample>& est, double t_from_s = 10.0);
/// The same against any truth per estimate sample (truth[i] at est[i]); t_from_s on truth time.
Metrics compare(const bbx::sim::Scenario& scenario, const std::vector<bbx::sim::TruthState>& truth,
                const std::vector<bbx::nav::NavSample>& est, double t_from_s);
/// Madgwick MARG (libs/fusion, seed alignment) roll/pitch errors of the vehicle on the same data.
Metrics madgwick_tilt(const Drive& d, double t_from_s = 10.0);
/// RMS horizontal error of the GPS fixes themselves against truth at their epochs (t >= t_from_s).
double gps_position_rms_m(const Drive& d, double t_from_s = 10.0);
std::string describe(const std::string& name, const Metrics& m);

}  // namespace navtest
