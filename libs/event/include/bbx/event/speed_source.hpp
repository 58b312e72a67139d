#pragma once
// Where the pre-crash speed and the speed at time zero come from (bbx-event and bbx-report
// --speed-source; docs/bbx-event.md "Speed source").
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bbx::event {

/// navigation: the GPS-aided inertial smoother at every sample ("nav", the default); gps: the
/// 1 Hz GPS speed, interpolated ("gps").
enum class SpeedSource { navigation, gps };

/// "nav" / "gps"; nullopt for anything else.
[[nodiscard]] std::optional<SpeedSource> speed_source_from_name(std::string_view name);
/// Every name speed_source_from_name takes, for the CLIs' checks.
[[nodiscard]] std::vector<std::string> speed_source_names();

}  // namespace bbx::event
