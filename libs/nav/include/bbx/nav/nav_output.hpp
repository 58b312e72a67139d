#pragma once
// nav.csv rows and the sidecar summary of a navigation result (docs/bbx-nav.md). Formatting only:
// the caller owns the stream and the file.
#include <ostream>

#include <nlohmann/json.hpp>

#include <bbx/nav/navigate.hpp>

namespace bbx::nav {

/// Header + one row per smoothed sample. lat/lon/alt are empty when the result has no origin.
void write_nav_csv(std::ostream& out, const NavResult& result);

/// Estimates and accounting for the sidecar: origin, gravity, field/declination and sources,
/// biases (start and end of the smoothed run, body and MPU frame, with sigmas), measurement
/// counts, clipped/pulse samples, warnings. mpu_from_body = body_from_mpu^T.
[[nodiscard]] nlohmann::json summary_json(const NavResult& result, const Eigen::Matrix3d& body_from_mpu);

/// Every parameter with its value (for the sidecar).
[[nodiscard]] nlohmann::json params_json(const NavParams& params);

}  // namespace bbx::nav
