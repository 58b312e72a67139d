#pragma once
// Human-readable summaries for bbx-calib's stdout.
#include <string>

#include <bbx/calib/calibration.hpp>

namespace bbx::calib_app {

[[nodiscard]] std::string format_report(const std::string& title, const calib::FitReport& r);
[[nodiscard]] std::string format_calibration(const calib::Calibration& c);
[[nodiscard]] std::string format_imu_self_test(const calib::ImuSelfTestResult& r);
[[nodiscard]] std::string format_mag_self_test(const calib::MagSelfTestResult& r);
[[nodiscard]] std::string format_drift(const calib::DriftResult& r);

}  // namespace bbx::calib_app
