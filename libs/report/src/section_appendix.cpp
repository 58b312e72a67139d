// Section 9: the full-resolution tables, written beside report.html and linked relative to it.
#include <fmt/format.h>

#include "html.hpp"
#include "sections.hpp"

namespace bbx::report {

std::string section_appendix(const std::vector<std::string>& files) {
  std::string out = "<section id=\"appendix\"><h2>9. Appendix: machine outputs</h2>\n"
                    "<p>Every table at full resolution, in the formats of the tools that make them (docs/bbx-report.md "
                    "\"Outputs\"), in the same folder as this report:</p>\n<ul>\n";
  for (const auto& f : files)
    if (f != "report.html") out += fmt::format("<li><a href=\"{0}\">{0}</a></li>\n", esc(f));
  return out + "</ul>\n</section>\n";
}

}  // namespace bbx::report
