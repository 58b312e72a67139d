#pragma once
// Human-readable summaries of calibration results (bbx-calib prints them).
#include <string>

#include <bbx/calib/calibration.hpp>

namespace bbx::calib {

[[nodiscard]] std::string format_report(const std::string& title, const FitReport& r);
[[nodiscard]] std::string format_calibration(const Calibration& c);
[[nodiscard]] std::string format_imu_self_test(const ImuSelfTestResult& r);
[[nodiscard]] std::string format_mag_self_test(const MagSelfTestResult& r);
[[nodiscard]] std::string format_drift(const DriftResult& r);

}  // namespace bbx::calib
