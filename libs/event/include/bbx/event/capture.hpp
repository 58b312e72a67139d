#pragma once
// The CaptureInfo of a parsed dump (sample period, range, filter codes, device trigger).
#include <string>

#include <bbx/event/analysis.hpp>
#include <bbx/parse/dump.hpp>

namespace bbx::event {

/// Missing header fields fall back to the Defs.h operation settings (100 Hz, +-8 g, DLPF 3), and
/// each fallback is named in `assumed`.
[[nodiscard]] CaptureInfo capture_info(const parse::ParseResult& dump, std::string tool_version,
                                       std::vector<std::string>* assumed = nullptr);

}  // namespace bbx::event
