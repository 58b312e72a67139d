// Section 2: data limitations that apply to this dump, in plain language. The event analysis's
// own list (docs/bbx-event.md "Limitations") first, then what the navigation and the orientation
// filters reported.
#include <fmt/format.h>

#include "html.hpp"
#include "sections.hpp"

namespace bbx::report {

std::string section_limitations(const Evidence& e) {
  std::vector<std::string> items = e.analysis.limitations;
  if (!e.nav) items.push_back("No GPS-aided inertial track: " + e.nav_problem);
  else
    for (const auto& w : e.nav->warnings) items.push_back("Navigation: " + w);
  for (const FilterRun* f : {&e.default_filter, &e.seed_filter})
    if (!f->result) items.push_back(fmt::format("Orientation filter {} failed: {}", f->name, f->problem));
  if (!e.calib.mag.calibrated)
    items.push_back("The magnetometer is not calibrated: headings from it (orientation filters) carry the "
                    "uncorrected hard- and soft-iron error.");
  items.push_back(
      "The orientation of section 7 is that of the device (the sensor frame of docs/conventions.md), not "
      "of the vehicle; the vehicle's roll, pitch and heading are those of the navigation (section 5).");
  return "<section id=\"limitations\"><h2>2. Data limitations</h2>\n" + bullet_list(items) + "</section>\n";
}

}  // namespace bbx::report
