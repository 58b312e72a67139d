#include <bbx/event/speed_source.hpp>

#include <array>
#include <utility>

namespace bbx::event {
namespace {

constexpr std::array<std::pair<std::string_view, SpeedSource>, 2> kNames{
    {{"nav", SpeedSource::navigation}, {"gps", SpeedSource::gps}}};

}  // namespace

std::optional<SpeedSource> speed_source_from_name(std::string_view name) {
  for (const auto& [n, s] : kNames)
    if (n == name) return s;
  return std::nullopt;
}

std::vector<std::string> speed_source_names() {
  std::vector<std::string> out;
  for (const auto& entry : kNames) out.emplace_back(entry.first);
  return out;
}

}  // namespace bbx::event
