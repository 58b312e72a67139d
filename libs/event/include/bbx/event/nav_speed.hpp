#pragma once
// The seam between libs/nav and the event analysis (docs/bbx-event.md "Speed source"): the
// GPS-aided inertial speed (RTS smoothed, with its 1-sigma) as the SpeedSeries analyze() takes.
// libs/event depends on libs/nav, never the reverse.
//   const auto nav = bbx::event::navigated_speed(calibrated, dump, mounting);
//   auto a = bbx::event::analyze(calibrated, dump.gps.records, info, mounting, {}, nav.series);
#include <span>
#include <string>

#include <bbx/event/analysis.hpp>
#include <bbx/imu/sample.hpp>
#include <bbx/nav/navigate.hpp>
#include <bbx/parse/dump.hpp>
#include <bbx/vehicle/mounting.hpp>

namespace bbx::event {

/// Speed and its sigma at every smoothed sample (bbx::nav::state_at), source from libs/nav.
[[nodiscard]] SpeedSeries speed_series(const nav::NavResult& result);

struct NavSpeed {
  SpeedSeries series;   ///< empty when the navigation failed: analyze() then uses the GPS speed
  std::string problem;  ///< why it failed ("" on success), for the limitations
};

/// speed_series of a navigation that ran, checked: a non-finite speed or sigma, or fewer than 2
/// states, gives an empty series and the reason.
[[nodiscard]] NavSpeed checked_speed(const nav::NavResult& result);

/// Runs bbx::nav::navigate on the dump's calibrated samples (bbx::nav::dump_nav_input: its GPS,
/// recorded gravity and DLPF delays, as bbx-nav), then checked_speed. Never throws on data: a
/// navigation that throws gives an empty series and the reason.
[[nodiscard]] NavSpeed navigated_speed(std::span<const imu::ImuSample> samples, const parse::ParseResult& dump,
                                       const vehicle::Mounting& mounting, const nav::NavParams& params = {});

/// The limitation to list when the navigated speed was asked for and failed ("" when it did not).
[[nodiscard]] std::string speed_fallback_limitation(const NavSpeed& speed);

}  // namespace bbx::event
