// Each GPS record's fix time on the IMU time base (docs/dump-format.md 13.4 "UTC of a sample" and
// 7 "GPS fix time"): the one place the toolchain turns record stamps into the instant a fix holds.
#include <algorithm>
#include <cmath>
#include <string_view>

#include "section_logs.hpp"

namespace bbx::parse::detail {

namespace {

// PPS stamp: ISR latency behind a pending data-ready ISR plus micros()' 4 us step (13.4).
constexpr double kPpsSigmaS = 1e-4;
// Without any PPS in the dump the receiver's output latency is only known to lie in 0..1 s
// (NMEA for a fix is sent within its second): the middle, with a uniform distribution's sigma.
constexpr double kUnknownLatencyS = 0.5;
constexpr double kUnknownLatencySigmaS = 0.2887;  // 1 s / sqrt(12)
// At least this many PPS records to measure the latency of this dump's receiver.
constexpr std::size_t kMinLatencyRecords = 3;

// The earliest sentence stamp of the epoch (sample number).
std::optional<std::int64_t> first_stamp(const GpsStamps& s) {
  std::optional<std::int64_t> best;
  for (const auto& v : {s.rmc_sample, s.vtg_sample, s.gga_sample, s.gsa_sample})
    if (v && (!best || *v < *best)) best = v;
  return best;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

void assign_fix_times(std::vector<GpsRecord>& gps, int format_version,
                      std::optional<std::int64_t> first_sample_number,
                      std::optional<std::int64_t> trigger_position, std::optional<std::int64_t> period_us) {
  if (format_version < 2) {
    for (GpsRecord& r : gps) {
      if (!r.t_s) continue;
      // Firmware 1.0.0 stores a record with the sample at which its RMC sentence ended.
      r.fix_t_s = *r.t_s - format1_record_fix_delay_s;
      r.fix_t_sigma_s = format1_record_fix_delay_sigma_s;
      r.fix_time_source = FixTimeSource::record_stamp;
    }
    return;
  }
  if (!first_sample_number || !period_us || *period_us <= 0) return;
  // Sample number n is at ring position n - first_sample_number (13.1); t_s counts from the
  // trigger's position (or the oldest sample's).
  const double period_s = static_cast<double>(*period_us) * 1e-6;
  const auto t_of = [&](std::int64_t n) {
    return static_cast<double>(n - *first_sample_number - trigger_position.value_or(0)) * period_s;
  };
  std::vector<double> latency;
  for (GpsRecord& r : gps) {
    if (!r.stamps || !r.stamps->pps_sample || !r.stamps->pps_offset_us) continue;
    if (!r.utc) continue;
    // The fix holds at the second's fraction after the PPS edge (a 1 Hz receiver gives .000).
    const double frac = r.utc->second_of_day - std::floor(r.utc->second_of_day);
    r.fix_t_s = t_of(*r.stamps->pps_sample) + static_cast<double>(*r.stamps->pps_offset_us) * 1e-6 + frac;
    r.fix_t_sigma_s = kPpsSigmaS;
    r.fix_time_source = FixTimeSource::pps;
    if (const auto f = first_stamp(*r.stamps)) latency.push_back(t_of(*f) - *r.fix_t_s);
  }
  // Epochs without PPS: this receiver's latency as measured on the PPS epochs of the same dump
  // (median; spread by the MAD, at least the stamp's one-sample bracket), else unknown.
  double lat = kUnknownLatencyS, lat_sigma = kUnknownLatencySigmaS;
  if (latency.size() >= kMinLatencyRecords) {
    lat = median(latency);
    std::vector<double> dev;
    for (double l : latency) dev.push_back(std::abs(l - lat));
    lat_sigma = std::max(1.4826 * median(dev), period_s / std::sqrt(12.0));
  }
  for (GpsRecord& r : gps) {
    if (r.fix_time_source != FixTimeSource::none || !r.stamps) continue;
    const auto f = first_stamp(*r.stamps);
    if (!f) continue;
    r.fix_t_s = t_of(*f) - lat;
    r.fix_t_sigma_s = lat_sigma;
    r.fix_time_source = FixTimeSource::sentence_stamp;
  }
}

}  // namespace bbx::parse::detail
