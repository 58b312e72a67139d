#include <bbx/sim/dump.hpp>

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <bbx/parse/dump_writer.hpp>
#include <bbx/parse/grammar.hpp>

namespace bbx::sim {

std::string write_dump(const SimResult& r, const DumpParams& p) {
  constexpr std::uint32_t record_bytes = 18;
  const std::uint32_t slots = (p.ring_end_address - p.ring_start_address) / record_bytes;
  const std::size_t n = r.samples.size();
  const std::size_t kept = std::min<std::size_t>(n, slots);
  const std::size_t oldest = n - kept;  // sample index of the oldest kept sample
  auto address_of = [&](std::size_t sample) {
    return p.ring_start_address + static_cast<std::uint32_t>(sample % slots) * record_bytes;
  };
  std::optional<std::size_t> trigger;
  if (p.trigger_at_crash && !r.crashes.empty()) {
    for (std::size_t i = oldest; i < n; ++i) {
      if (r.samples[i].t_s >= r.crashes.front().t0_s - 1e-9) {
        trigger = i;
        break;
      }
    }
  }
  std::string out;
  bbx::parse::DumpWriter w(out);
  w.console_line("bbx-sim dump (simulated acquisition)");
  w.version_line();
  w.begin(bbx::parse::SectionId::m);
  const MpuConfig& c = r.mpu_config;
  for (const bbx::parse::FieldSpec& f : bbx::parse::imu_header_fields) {
    const std::string_view name = f.name;
    std::int64_t v = 0;
    if (name == "sample_period_us") v = 1000LL * c.tick_divider();
    else if (name == "smplrt_div") v = c.smplrt_div;
    else if (name == "gyro_dlpf_cfg") v = c.dlpf_code();
    else if (name == "accel_dlpf_cfg") v = c.accel_dlpf_code();
    else if (name == "accel_fs_code") v = c.accel_fs_code();
    else if (name == "gyro_fs_code") v = c.gyro_fs_code();
    else if (name == "mag_bits") v = r.mag_config.output_bits();
    else if (name == "mag_mode") v = r.mag_config.mode();
    else if (name == "asa_x") v = r.errors.mag.asa[0];
    else if (name == "asa_y") v = r.errors.mag.asa[1];
    else if (name == "asa_z") v = r.errors.mag.asa[2];
    else if (name == "record_bytes") v = record_bytes;
    else if (name == "ring_start_address") v = p.ring_start_address;
    else if (name == "ring_end_address") v = p.ring_end_address;
    else if (name == "first_address") v = kept == 0 ? std::int64_t{-1} : std::int64_t{address_of(oldest)};
    else if (name == "last_address") v = kept == 0 ? std::int64_t{-1} : std::int64_t{address_of(n - 1)};
    else if (name == "trigger_address") v = trigger ? std::int64_t{address_of(*trigger)} : std::int64_t{-1};
    else throw std::logic_error("write_dump: unknown m header field " + std::string(name));
    w.field(name, v);
  }
  // Plain memory dump: slots in address order (docs/dump-format.md section 6).
  std::vector<std::optional<std::size_t>> slot_sample(slots);
  for (std::size_t i = oldest; i < n; ++i) slot_sample[i % slots] = i;
  for (std::uint32_t slot = 0; slot < slots; ++slot) {
    if (!slot_sample[slot]) continue;
    const auto& s = r.samples[*slot_sample[slot]];
    const std::array<std::int16_t, 9> raw{s.accel_raw.xyz[0], s.accel_raw.xyz[1], s.accel_raw.xyz[2],
                                          s.gyro_raw.xyz[0],  s.gyro_raw.xyz[1],  s.gyro_raw.xyz[2],
                                          s.mag_raw.xyz[0],   s.mag_raw.xyz[1],   s.mag_raw.xyz[2]};
    w.imu_record(slot, p.ring_start_address + slot * record_bytes, raw);
  }
  w.end();
  w.end_marker();
  return out;
}

}  // namespace bbx::sim
