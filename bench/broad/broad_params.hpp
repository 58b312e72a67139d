#pragma once
// Filter choice and parameters of the BROAD harness, settable by name ("bbx.tilt_tau_s=3").
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <bbx/fusion/bbx_ahrs.hpp>
#include <bbx/fusion/madgwick.hpp>
#include <bbx/fusion/mahony.hpp>

#include "broad_trial.hpp"

namespace bbx::bench {

struct BenchParams {
  std::string filter = "bbx";  ///< madgwick | mahony | bbx | bbx-offline
  fusion::MadgwickParams madgwick;
  fusion::MahonyParams mahony;
  fusion::BbxAhrsParams bbx;
};

/// Throws std::invalid_argument for an unknown name or a value that is not a number.
void set_param(BenchParams& p, const std::string& name_eq_value);
[[nodiscard]] std::vector<std::string> param_names(BenchParams& p);

/// nwu_from_sensor per sample. Madgwick and Mahony start from the e-compass orientation of the
/// first sample (BROAD trials start at rest); bbx initialises itself the same way.
[[nodiscard]] std::vector<Eigen::Quaterniond> run_filter(const BroadTrial& t, const BenchParams& p);

}  // namespace bbx::bench
