// CSV tables and the stdout summary. First line of every CSV: "# bbx-event VERSION input_sha256 H".
#include <bbx/event/report.hpp>

#include <cmath>

#include <fmt/format.h>

namespace bbx::event {

namespace {

std::string header(const Analysis& a) {
  return fmt::format("# bbx-event {} input_sha256 {}\n", a.tool_version, a.input_sha256);
}

std::string opt(const std::optional<double>& v, int digits = 2) {
  return v ? fmt::format("{:.{}f}", *v, digits) : std::string();
}

std::string clock(double pdof_deg) {
  double h = std::fmod(pdof_deg / 30.0 + 12.0, 12.0);
  int hh = static_cast<int>(std::lround(h));
  if (hh == 0) hh = 12;
  return fmt::format("{} o'clock", hh);
}

}  // namespace

std::string delta_v_csv(const Analysis& a) {
  std::string s = header(a);
  s += "event,t_ms,dv_long_kmh,dv_lat_kmh,dv_resultant_kmh,dv_long_lower_kmh,dv_long_upper_kmh,"
       "dv_lat_lower_kmh,dv_lat_upper_kmh,dv_resultant_lower_kmh,dv_resultant_upper_kmh,clipped\n";
  for (const auto& e : a.events)
    for (const auto& r : e.table)
      s += fmt::format("{},{:.0f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{:.2f},{}\n", e.number,
                       r.t_ms, r.dv_long_kmh, r.dv_lat_kmh, r.dv_resultant_kmh, r.dv_long_lower_kmh,
                       r.dv_long_upper_kmh, r.dv_lat_lower_kmh, r.dv_lat_upper_kmh, r.dv_resultant_lower_kmh,
                       r.dv_resultant_upper_kmh, e.clip.clipped ? 1 : 0);
  return s;
}

std::string precrash_csv(const Analysis& a) {
  std::string s = header(a);
  s += "event,table,t_s,speed_kmh,speed_source,accel_long_mps2,accel_lat_mps2,yaw_rate_dps,heading_true_deg,"
       "roll_deg,pitch_deg\n";
  for (const auto& e : a.events)
    for (const auto* t : {&e.precrash_2hz, &e.precrash_10hz})
      for (const auto& r : *t)
        s += fmt::format("{},{},{:.1f},{},\"{}\",{:.3f},{:.3f},{:.2f},{},{:.1f},{:.1f}\n", e.number,
                         t == &e.precrash_2hz ? "2hz_5s" : "10hz_20s", r.t_s, opt(r.speed_kmh, 1),
                         a.speed_source, r.accel_long_mps2, r.accel_lat_mps2, r.yaw_rate_dps,
                         opt(r.heading_deg, 1), r.roll_deg, r.pitch_deg);
  return s;
}

std::string acceleration_csv(const Analysis& a) {
  std::string s = header(a);
  s += "event,axis,TS_s,NFP,NLP,sample,t_ms,value_g\n";
  static constexpr const char* axes[] = {"longitudinal", "lateral", "normal"};
  for (const auto& e : a.events)
    for (std::size_t ax = 0; ax < 3; ++ax)
      for (std::size_t i = 0; i < e.accel_g.size(); ++i) {
        const int n = e.nfp + static_cast<int>(i);
        s += fmt::format("{},{},{:.3f},{},{},{},{:.0f},{:.4f}\n", e.number, axes[ax], a.sample_period_s, e.nfp,
                         e.nlp, n, n * a.sample_period_s * 1000.0, e.accel_g[i][ax]);
      }
  return s;
}

std::string rollover_csv(const Analysis& a) {
  std::string s = header(a);
  s += "event,t_s,roll_deg\n";
  for (const auto& e : a.events)
    for (const auto& r : e.rollover) s += fmt::format("{},{:.1f},{:.1f}\n", e.number, r.t_s, r.roll_deg);
  return s;
}

std::string summary(const Analysis& a) {
  std::string s = fmt::format("bbx-event {}  input sha256 {}\n", a.tool_version, a.input_sha256);
  const auto& m = a.mounting;
  s += fmt::format("mounting: {}, 1-sigma {:.2f} deg\n", vehicle::to_string(m.method), m.uncertainty_deg);
  s += fmt::format("events (Part 563: delta-V >= 8 km/h within 150 ms): {}\n", a.events.size());
  for (const auto& e : a.events) {
    s += fmt::format("\nEVENT {}  time zero t = {:.3f} s ({}){}\n", e.number, e.time_zero_s,
                     e.time_zero_utc ? *e.time_zero_utc + fmt::format(" +- {:.1f} ms", e.utc_error_s * 1000.0)
                                     : std::string("UTC unknown"),
                     e.time_from_previous_s ? fmt::format(", {:.2f} s after event {}", *e.time_from_previous_s, e.number - 1) : "");
    s += fmt::format("  end of event      {:.0f} ms after time zero{}\n", e.pulse_duration_ms,
                     e.end_found ? "" : " (recording ended)");
    if (e.clip.clipped) {
      s += fmt::format("  delta-V resultant {:.1f} km/h estimate, CLIPPED: interval [{:.1f}, {:.1f}] km/h\n",
                       e.dv_resultant_max_kmh, e.dv_resultant_bounds_kmh.lo, e.dv_resultant_bounds_kmh.hi);
    } else {
      s += fmt::format("  delta-V resultant {:.1f} km/h (max at {:.0f} ms)\n", e.dv_resultant_max_kmh, e.time_of_max_ms);
    }
    s += fmt::format("  delta-V long/lat  {:+.1f} / {:+.1f} km/h\n", e.dv_long_max_kmh, e.dv_lat_max_kmh);
    s += fmt::format("  PDOF              {:+.0f} deg ({}; 0 = from dead ahead, clockwise +)\n", e.pdof_deg, clock(e.pdof_deg));
    s += fmt::format("  peak accel        {:.1f} g{}\n", e.peak_accel_g, e.clip.clipped ? " recorded (true peak higher)" : "");
    if (e.clip.clipped && e.clip.first_clipped_s)
      s += fmt::format("  first beyond range t = {:.3f} s ({} samples near full scale)\n", *e.clip.first_clipped_s,
                       e.clip.clipped_samples);
    s += fmt::format("  speed at time zero {} +- {} km/h (1 sigma); GPS: {}\n", opt(e.speed_at_time_zero_kmh, 1),
                     opt(e.speed_at_time_zero_sigma_kmh, 1), e.gps.finding);
    s += fmt::format("  yaw/roll/pitch change {:+.1f} / {:+.1f} / {:+.1f} deg; max roll rate {:.0f} dps\n",
                     e.yaw_change_deg, e.roll_change_deg, e.pitch_change_deg, e.max_roll_rate_dps);
    if (e.device_trigger_s)
      s += fmt::format("  device trigger    t = {:.3f} s ({:+.0f} ms from time zero)\n", *e.device_trigger_s,
                       *e.trigger_minus_time_zero_s * 1000.0);
  }
  s += "\nlimitations:\n";
  for (const auto& l : a.limitations) s += "  - " + l + "\n";
  return s;
}

}  // namespace bbx::event
