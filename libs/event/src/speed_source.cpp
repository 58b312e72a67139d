#include <bbx/event/speed_source.hpp>

namespace bbx::event {

std::optional<SpeedSource> speed_source_from_name(std::string_view name) {
  if (name == "nav") return SpeedSource::navigation;
  if (name == "gps") return SpeedSource::gps;
  return std::nullopt;
}

}  // namespace bbx::event
