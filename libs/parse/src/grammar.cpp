#include <bbx/parse/grammar.hpp>

namespace bbx::parse {

std::string type_name(const FieldSpec& spec) {
  switch (spec.type) {
    case FieldType::i16: return "i16";
    case FieldType::u8: return "u8";
    case FieldType::u16: return "u16";
    case FieldType::i32: return "i32";
    case FieldType::u32: return "u32";
    case FieldType::addr: return "addr";
    case FieldType::code: return "code";
    case FieldType::text: return "text:" + std::to_string(spec.max_len);
    case FieldType::token: return "token:" + std::to_string(spec.max_len);
  }
  return "?";
}

}  // namespace bbx::parse
