// analyze(): resample into the vehicle frame, find the events on the level-road record (pass 1),
// then per event the gravity-compensated facts (event_facts.cpp), UTC, pre-crash tables and the
// limitations that apply to this dump.
#include <bbx/event/analysis.hpp>

#include <array>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "dlpf_table.hpp"
#include "steps.hpp"

namespace bbx::event {

namespace {

std::vector<std::string> limitations(const CaptureInfo& info, const detail::BodySeries& s,
                                     const detail::GpsTrack& gps, const vehicle::Mounting& m,
                                     const std::string& speed_source, const std::vector<EventResult>& ev) {
  std::vector<std::string> l;
  const double fs_g = 2.0 * std::pow(2.0, info.accel_fs_code);
  l.push_back(fmt::format("sample rate {:.0f} Hz: features shorter than {:.0f} ms are not resolved; the "
                          "Part 563 5 ms lateral time-zero window is evaluated on a zero-order hold of "
                          "the {:.0f} ms samples", 1.0 / info.sample_period_s, 2000.0 * info.sample_period_s,
                          1000.0 * info.sample_period_s));
  const detail::Dlpf ad = detail::accel_dlpf(info.accel_dlpf_code), gd = detail::gyro_dlpf(info.gyro_dlpf_code);
  l.push_back(fmt::format("accelerometer low-pass A_DLPF_CFG {}: {:.1f} Hz bandwidth, {:.2f} ms delay; gyro "
                          "DLPF_CFG {}: {:.0f} Hz, {:.2f} ms (MPU-9250 register map): peaks are smoothed, "
                          "times are late by the delay", info.accel_dlpf_code, ad.bandwidth_hz,
                          ad.delay_ms, info.gyro_dlpf_code, gd.bandwidth_hz, gd.delay_ms));
  std::size_t clipped = 0;
  for (const auto& e : ev) clipped += e.clip.clipped ? 1 : 0;
  l.push_back(fmt::format("accelerometer range +-{:.0f} g; {} of {} event(s) reach full scale (the chip "
                          "clips before its filter, so plateaus sit just below full scale): their delta-V "
                          "is an interval from a pulse model", fs_g, clipped, ev.size()));
  double rate = 0.0;
  if (gps.fixes().size() > 1)
    rate = static_cast<double>(gps.fixes().size() - 1) / (gps.fixes().back().t_s - gps.fixes().front().t_s);
  double t_sigma_max = 0.0;
  for (const auto& f : gps.fixes()) t_sigma_max = std::max(t_sigma_max, f.t_sigma_s);
  l.push_back(fmt::format("GPS {:.1f} Hz, {} valid fixes; speed source: {}; fix times on the sample clock "
                          "within {:.1f} ms (1-sigma, worst fix; docs/dump-format.md \"GPS fix time\")", rate,
                          gps.fixes().size(), speed_source, t_sigma_max * 1000.0));
  l.push_back(fmt::format("mounting: {} (1-sigma {:.2f} deg)", vehicle::to_string(m.method), m.uncertainty_deg));
  l.push_back("heading: GPS course over ground (true north; no magnetic declination applied or needed), "
              "undefined below 5 km/h; roll/pitch before the event are quasi-static (accelerometer minus "
              "GPS/gyro acceleration, 1 s mean)");
  l.push_back("not recorded by this device (a vehicle-bus EDR records them): brake, throttle, engine RPM, "
              "steering angle, seat belt, air bag deployment, ABS/ESC activity");
  if (s.filled > 0 || info.missing_samples > 0)
    l.push_back(fmt::format("{} sample slot(s) missing from the dump, filled by linear interpolation",
                            std::max(s.filled, info.missing_samples)));
  return l;
}

}  // namespace

std::vector<std::string> EventParams::validate() const {
  std::vector<std::string> e = part563.validate();
  if (!(clip_fraction >= 0.5 && clip_fraction <= 1.0)) e.emplace_back("clip_fraction must be in [0.5, 1]");
  if (!(gravity_mps2 > 9.7 && gravity_mps2 < 9.9)) e.emplace_back("gravity_mps2 must be in (9.7, 9.9)");
  if (!(gravity_window_start_s < gravity_window_end_s && gravity_window_end_s < 0.0))
    e.emplace_back("gravity window must satisfy start < end < 0");
  if (!(gravity_carry_s >= 0.0)) e.emplace_back("gravity_carry_s must be >= 0");
  if (!(pulse_model_margin >= 0.0)) e.emplace_back("pulse_model_margin must be >= 0");
  if (!(gps_speed_sigma_kmh >= 0.0)) e.emplace_back("gps_speed_sigma_kmh must be >= 0");
  if (!(accel_offset_sigma_mps2 >= 0.0)) e.emplace_back("accel_offset_sigma_mps2 must be >= 0");
  if (!(accel_scale_sigma >= 0.0 && accel_scale_sigma <= 0.1)) e.emplace_back("accel_scale_sigma must be in [0, 0.1]");
  if (!(heading_min_speed_kmh >= 0.0)) e.emplace_back("heading_min_speed_kmh must be >= 0");
  return e;
}

Analysis analyze(std::span<const imu::ImuSample> samples, std::span<const parse::GpsRecord> gps_records,
                 const CaptureInfo& info, const vehicle::Mounting& mounting, const EventParams& p,
                 const SpeedSeries& speed) {
  if (const auto e = p.validate(); !e.empty()) throw std::invalid_argument(e.front());
  if (!mounting.valid) throw std::invalid_argument("mounting is not valid");
  if (!(info.sample_period_s > 0.0)) throw std::invalid_argument("sample_period_s must be > 0");
  Analysis a;
  a.input_sha256 = info.input_sha256;
  a.tool_version = info.tool_version;
  a.mounting = mounting;
  a.sample_period_s = info.sample_period_s;
  a.speed_source = speed.t_s.empty() ? "GPS (1 Hz RMC speed, linear interpolation)" : speed.source;
  const detail::BodySeries s = detail::make_series(samples, info, mounting.body_from_mpu, p.clip_fraction);
  const detail::GpsTrack gps(gps_records);
  const detail::UtcMap utc = detail::map_utc(gps_records);
  // Pass 1: gravity along body z only (level road); enough to find the events.
  std::vector<double> al(s.size()), at(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    al[k] = s.f_body[k].x();
    at[k] = s.f_body[k].y();
  }
  const auto found = find_events(DeltaVTrack(s.t0_s, s.dt_s, al, at), p.part563);
  std::optional<detail::GravityRef> ref;
  for (std::size_t i = 0; i < found.size(); ++i) {
    EventResult e;
    e.number = static_cast<int>(i + 1);
    ref = detail::event_facts(s, gps, found[i], ref, p, e);
    if (!a.events.empty()) e.time_from_previous_s = e.time_zero_s - a.events.back().time_zero_s;
    if (utc.available) {
      e.time_zero_utc = utc.format(e.time_zero_s);
      e.utc_error_s = utc.error_s;
    }
    e.speed_at_time_zero_kmh = detail::speed_kmh_at(gps, speed, e.time_zero_s);
    if (e.speed_at_time_zero_kmh) e.speed_at_time_zero_sigma_kmh = detail::speed_sigma_kmh_at(speed, p, e.time_zero_s);
    detail::precrash_tables(s, gps, speed, p, e);
    a.events.push_back(std::move(e));
  }
  // The device trigger belongs to the event whose time zero is nearest (within 2 s).
  if (info.device_trigger_s) {
    EventResult* best = nullptr;
    for (auto& e : a.events)
      if (std::abs(e.time_zero_s - *info.device_trigger_s) < 2.0 &&
          (!best || std::abs(e.time_zero_s - *info.device_trigger_s) < std::abs(best->time_zero_s - *info.device_trigger_s)))
        best = &e;
    if (best) {
      best->device_trigger_s = info.device_trigger_s;
      best->trigger_minus_time_zero_s = *info.device_trigger_s - best->time_zero_s;
    }
  }
  for (auto& e : a.events) {
    if (e.clip.clipped) e.findings.push_back(e.clip.note);
    if (e.gps.available && e.gps.finding.starts_with("DISAGREEMENT")) e.findings.push_back(e.gps.finding);
    if (!e.end_found) e.findings.emplace_back("the recording ends before the end of event");
  }
  a.limitations = limitations(info, s, gps, mounting, a.speed_source, a.events);
  if (utc.available) {
    a.limitations.push_back(fmt::format("UTC of time zero: sample clock mapped through {} GPS records "
                                        "({}), 1-sigma {:.1f} ms", utc.records, parse::to_string(utc.source),
                                        utc.error_s * 1000.0));
  } else {
    a.limitations.emplace_back("UTC not available: no valid GPS record with time and date");
  }
  if (info.device_trigger_s && std::none_of(a.events.begin(), a.events.end(),
                                            [](const EventResult& e) { return e.device_trigger_s.has_value(); }))
    a.limitations.push_back(fmt::format("the device trigger at t = {:.2f} s is not a Part 563 event",
                                        *info.device_trigger_s));
  return a;
}

}  // namespace bbx::event
