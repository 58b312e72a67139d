#pragma once
// One row of a dump grammar table (docs/dump-format.md section 4 types); the tables are in
// grammar.hpp (format 1) and grammar_format2.hpp (format 2 additions).
#include <array>
#include <cstddef>
#include <string_view>

namespace bbx::parse {

/// Value types of docs/dump-format.md section 4.
enum class FieldType { i16, u8, u16, i32, u32, addr, code, text, token };

struct FieldSpec {
  std::string_view name;     ///< English snake_case name printed in the dump
  FieldType type;
  std::size_t max_len;       ///< text/token: maximum characters (Defs.h size minus NUL); else 0
  std::string_view unit;     ///< "-" none, "raw" counts, or a unit
  std::string_view defs_h;   ///< Defs.h field it stores ("-" when none)
  std::string_view meaning;
};

/// Table `a` followed by table `b` (a format-2 section = its version-1 table + the additions).
template <std::size_t A, std::size_t B>
[[nodiscard]] constexpr std::array<FieldSpec, A + B> concat_fields(const std::array<FieldSpec, A>& a,
                                                                   const std::array<FieldSpec, B>& b) {
  std::array<FieldSpec, A + B> out{};
  for (std::size_t i = 0; i < A; ++i) out[i] = a[i];
  for (std::size_t i = 0; i < B; ++i) out[A + i] = b[i];
  return out;
}

}  // namespace bbx::parse
