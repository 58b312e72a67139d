#include <bbx/event/capture.hpp>

#include <fmt/format.h>

namespace bbx::event {

CaptureInfo capture_info(const parse::ParseResult& dump, std::string tool_version,
                         std::vector<std::string>* assumed) {
  CaptureInfo c;
  c.input_sha256 = dump.input_sha256;
  c.tool_version = std::move(tool_version);
  auto note = [&](const char* what) {
    if (assumed) assumed->push_back(fmt::format("{} not in the m header: Defs.h default assumed", what));
  };
  if (dump.imu.sample_period_s) c.sample_period_s = *dump.imu.sample_period_s; else note("sample period");
  const auto& h = dump.imu.header;
  if (auto v = h.integer("accel_fs_code")) c.accel_fs_code = static_cast<int>(*v); else note("accel_fs_code");
  if (auto v = h.integer("accel_dlpf_cfg")) c.accel_dlpf_code = static_cast<int>(*v); else note("accel_dlpf_cfg");
  if (auto v = h.integer("gyro_dlpf_cfg")) c.gyro_dlpf_code = static_cast<int>(*v); else note("gyro_dlpf_cfg");
  if (dump.imu.trigger_sample && *dump.imu.trigger_sample < dump.imu.samples.size())
    c.device_trigger_s = dump.imu.samples[*dump.imu.trigger_sample].t_s;
  c.missing_samples = dump.imu.missing_samples;
  return c;
}

}  // namespace bbx::event
