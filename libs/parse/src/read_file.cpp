#include <bbx/parse/dump.hpp>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

namespace bbx::parse {

std::string read_file_bytes(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ReadError(fmt::format("{}: is a directory", path.string()));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ReadError(fmt::format("{}: cannot open: {}", path.string(), std::strerror(errno)));
  }
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) {
    throw ReadError(fmt::format("{}: read error: {}", path.string(), std::strerror(errno)));
  }
  return bytes;
}

ParseResult parse_dump_file(const std::filesystem::path& path) {
  const std::string bytes = read_file_bytes(path);
  ParseOptions options;
  options.source_name = path.string();
  return parse_dump(bytes, options);
}

}  // namespace bbx::parse
