// Writes the parse bench's generated dump (big_dump.hpp, ~120 MB) to a file, for timing bbx-parse
// end to end: bbx_parse_make_input OUT.txt
#include <cstdio>
#include <fstream>

#include "big_dump.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: bbx_parse_make_input OUT.txt\n");
    return 2;
  }
  const std::string& dump = bbx::parse::bench::big_dump();
  std::ofstream out(argv[1], std::ios::binary | std::ios::trunc);
  out.write(dump.data(), static_cast<std::streamsize>(dump.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "bbx_parse_make_input: cannot write %s\n", argv[1]);
    return 1;
  }
  return 0;
}
