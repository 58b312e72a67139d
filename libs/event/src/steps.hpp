#pragma once
// Internal: the per-event steps of analyze() (analysis.cpp).
#include <optional>
#include <string>

#include "series.hpp"

namespace bbx::event::detail {

/// Sample clock -> UTC through the GPS records (RMC time and date against the record's stamp).
struct UtcMap {
  bool available = false;
  double offset_s = 0.0;  ///< utc_epoch_s = offset_s + rate * t_s
  double rate = 1.0;      ///< UTC seconds per IMU-time-base second (MPU clock error)
  double error_s = 0.0;   ///< 1-sigma
  std::size_t records = 0;
  parse::FixTimeSource source = parse::FixTimeSource::none;  ///< fix times used
  [[nodiscard]] std::optional<std::string> format(double t_s) const;
};
[[nodiscard]] UtcMap map_utc(std::span<const parse::GpsRecord> gps);

/// Pre-crash tables (both rates) and the rollover table of one event.
void precrash_tables(const BodySeries& s, const GpsTrack& gps, const SpeedSeries& speed,
                     const EventParams& p, EventResult& e);

/// Speed (km/h) at t_s from the seam (nav) or the GPS; nullopt if neither covers t_s.
[[nodiscard]] std::optional<double> speed_kmh_at(const GpsTrack& gps, const SpeedSeries& speed, double t_s);
/// 1-sigma of speed_kmh_at: the series' sigma at the nearest earlier sample, the GPS noise
/// without a series, nullopt for a series without sigma.
[[nodiscard]] std::optional<double> speed_sigma_kmh_at(const SpeedSeries& speed, const EventParams& p, double t_s);

/// Quasi-static roll and pitch (deg) at t_s: gravity = GPS/gyro kinematic acceleration minus the
/// mean specific force over t_s +- 0.5 s.
[[nodiscard]] Eigen::Vector2d tilt_deg(const BodySeries& s, const GpsTrack& gps, double t_s, double g_mps2);

}  // namespace bbx::event::detail

namespace bbx::event::detail {

/// Gravity tracked through an event: reference vector (body frame) at sample k_ref.
struct GravityRef {
  std::size_t k_ref = 0;
  Eigen::Vector3d g_body = Eigen::Vector3d::Zero();
  double event_end_s = 0.0;  ///< end of the event that used it
};

/// Everything about one event from its pass-1 detection: gravity compensation, clipping
/// reconstruction, refined Part 563 times, delta-V table and maxima, PDOF, peak, rotation change,
/// GPS cross-check. Returns the gravity reference it used (the next close event continues it).
GravityRef event_facts(const BodySeries& s, const GpsTrack& gps, const Part563Event& first_pass,
                       const std::optional<GravityRef>& previous, const EventParams& p,
                       EventResult& e);

}  // namespace bbx::event::detail
