#pragma once
// The HTML document: head with the stylesheet (screen and A4 print), the sections, the plot
// specifications as one JSON block, the inlined plotting library and the script that renders
// every plot to SVG. Nothing is loaded from outside the file.
#include <string>

#include "plot.hpp"

namespace bbx::report {

struct PageParts {
  std::string title;
  std::string header_html;  ///< under the title (case, dump, date)
  std::string body_html;    ///< the sections in order
};

[[nodiscard]] std::string render_page(const PageParts& parts, const Figures& figures);

}  // namespace bbx::report
