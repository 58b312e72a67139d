#include <bbx/parse/damage.hpp>

#include <fmt/format.h>

namespace bbx::parse {

std::vector<std::string> damage_warnings(const ParseResult& r, std::string_view used) {
  std::vector<std::string> w;
  if (r.error_count() > 0)
    w.push_back(fmt::format("the dump has {} parse errors (bbx-parse lists them); {} the {} "
                            "accepted samples",
                            r.error_count(), used, r.imu.samples.size()));
  if (r.imu.missing_samples > 0)
    w.push_back(fmt::format("{} of {} recorded samples are missing from the dump",
                            r.imu.missing_samples, r.imu.expected_samples));
  if (!r.imu.samples.empty() && !r.imu.chronological)
    w.emplace_back("the dump's ring buffer could not be unrolled: samples are in address order");
  return w;
}

}  // namespace bbx::parse
