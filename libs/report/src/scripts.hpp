#pragma once
// The plotting library's JavaScript, embedded at build time from the npm packages that
// scripts/install-deps.sh installs at pinned versions (libs/report/CMakeLists.txt): inlined into
// every report so it renders offline.
#include <string_view>

namespace bbx::report::scripts {

extern const std::string_view vega_js;       ///< vega/build/vega.min.js
extern const std::string_view vega_lite_js;  ///< vega-lite/build/vega-lite.min.js
extern const std::string_view versions;      ///< "vega X, vega-lite Y" (from their package.json)

}  // namespace bbx::report::scripts
