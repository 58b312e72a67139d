#pragma once
// The 49 CFR Part 563.5 definitions on a sampled acceleration record, independent of any device:
// event (delta-V of at least 8 km/h within 150 ms, longitudinal or lateral), time zero (first
// point of the first 20 ms, lateral 5 ms, interval with a cumulative delta-V over 0.8 km/h), end
// of event (resultant delta-V within 20 ms at or below 0.8 km/h). docs/bbx-event.md "Definitions".
//
// Model of the samples: acceleration a_k holds over [t_k - dt/2, t_k + dt/2) (zero-order hold),
// so the cumulative delta-V is piecewise linear between the half-sample knots and a window of any
// length is evaluated exactly (windows slide on a grid of Part563Params::grid_s).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace bbx::event {

struct Part563Params {
  double event_dv_kmh = 8.0;          ///< 563.5 trigger threshold (km/h, > 0)
  double event_window_s = 0.150;      ///< ... within this interval (s, > 0)
  double time_zero_dv_kmh = 0.8;      ///< 563.5 time zero: cumulative delta-V over this (km/h)
  double time_zero_long_window_s = 0.020;  ///< longitudinal interval (s)
  double time_zero_lat_window_s = 0.005;   ///< lateral interval (s)
  double end_dv_kmh = 0.8;            ///< end of event: resultant delta-V at or below this ...
  double end_window_s = 0.020;        ///< ... within this interval (s)
  /// Time zero is searched from this long before the first 150 ms window that meets the event
  /// threshold (s, >= 0): a 0.8 km/h / 20 ms burst earlier than that is not this event's start.
  double time_zero_lookback_s = 0.050;
  double grid_s = 0.001;              ///< sliding-window step (s, > 0, <= sample period)
  /// Equality tolerance of the threshold comparisons (m/s): "at the threshold" counts.
  double tolerance_mps = 1e-9;
  [[nodiscard]] std::vector<std::string> validate() const;
};

/// Cumulative delta-V (m/s) of a uniformly sampled longitudinal and lateral acceleration.
class DeltaVTrack {
 public:
  DeltaVTrack() = default;
  /// t_first_s: time of sample 0; a_long/a_lat in m/s^2 (same length).
  DeltaVTrack(double t_first_s, double dt_s, std::span<const double> a_long_mps2,
              std::span<const double> a_lat_mps2);
  [[nodiscard]] double long_at(double t_s) const { return at(long_, t_s); }
  [[nodiscard]] double lat_at(double t_s) const { return at(lat_, t_s); }
  [[nodiscard]] double begin_s() const { return t0_; }  ///< first knot (t_first - dt/2)
  [[nodiscard]] double end_s() const;                    ///< last knot
  [[nodiscard]] double dt_s() const { return dt_; }

 private:
  [[nodiscard]] double at(const std::vector<double>& v, double t_s) const;
  double t0_ = 0.0;
  double dt_ = 0.01;
  std::vector<double> long_, lat_;  ///< at knots t0 + k dt, k = 0..n
};

struct Part563Event {
  double trigger_window_s = 0.0;  ///< start of the first 150 ms window meeting the threshold
  bool longitudinal = false;      ///< the longitudinal delta-V met the threshold
  bool lateral = false;           ///< the lateral delta-V met the threshold
  double time_zero_s = 0.0;
  std::string time_zero_axis;     ///< "longitudinal" or "lateral" (the criterion met first)
  double end_s = 0.0;
  bool end_found = false;         ///< false: the record ended first (end_s = record end)
};

/// Every event in the record, in time order; the search for the next starts at the previous end.
[[nodiscard]] std::vector<Part563Event> find_events(const DeltaVTrack& track, const Part563Params& p = {});

}  // namespace bbx::event
