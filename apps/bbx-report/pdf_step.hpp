#pragma once
// The PDF step of bbx-report (docs/bbx-report.md "PDF"): the seam between the pure report
// library and a browser. It prints an already written, self-contained report.html with headless
// Chromium into a private temporary directory and returns the PDF's bytes; the caller writes them
// through bbx::io (complete or nothing, never over an input). Not pure: it runs a process.
#include <string>

namespace bbx::report_app {

struct PdfParams {
  std::string browser = "/usr/bin/chromium";  ///< absent: no PDF (HTML only, with a message)
  /// Virtual time the page gets to run its scripts (render the plots) before printing [ms].
  int script_budget_ms = 20000;
  int timeout_s = 120;  ///< the browser is killed after this wall time
};

struct PdfResult {
  bool browser_found = false;
  bool made = false;
  std::string bytes;    ///< the PDF when made
  std::string message;  ///< why not, when not made (the browser's log tail included)
  double seconds = 0.0; ///< wall time of the browser run
};

/// Never throws on a browser failure: made == false with the reason.
[[nodiscard]] PdfResult print_pdf(const std::string& html_path, const PdfParams& params);

}  // namespace bbx::report_app
