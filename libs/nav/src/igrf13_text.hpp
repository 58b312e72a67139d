#pragma once
#include <string_view>

namespace bbx::nav::detail {
/// The coefficient table, verbatim (data/igrf13_2015_2025.txt).
std::string_view igrf13_text();
}  // namespace bbx::nav::detail
