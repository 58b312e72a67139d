#include <bbx/parse/crc16.hpp>

#include <cstdint>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace {

// Bitwise definition of CRC-16/CCITT-FALSE, the reference for the table-driven code.
std::uint16_t crc_bitwise(const std::string& s) {
  std::uint16_t crc = 0xFFFF;
  for (const char ch : s) {
    crc = static_cast<std::uint16_t>(crc ^ (static_cast<unsigned char>(ch) << 8));
    for (int i = 0; i < 8; ++i) {
      crc = static_cast<std::uint16_t>((crc & 0x8000) != 0 ? (crc << 1) ^ 0x1021 : crc << 1);
    }
  }
  return crc;
}

TEST(Crc16, StandardCheckValue) {
  // Catalogue of parametrised CRC algorithms: CRC-16/IBM-3740 (alias CCITT-FALSE) check 0x29B1.
  EXPECT_EQ(bbx::parse::crc16("123456789"), 0x29B1);
  EXPECT_EQ(bbx::parse::crc16(""), 0xFFFF);
}

TEST(Crc16, DocExampleLine) {
  // docs/dump-format.md section 2 example, computed by testdata/make_testdata.py's bitwise CRC.
  EXPECT_EQ(bbx::parse::crc16("smplrt_div 9"), 0x6C9C);
}

TEST(Crc16, SlicedEqualsBitwiseAndStreams) {
  std::mt19937 rng(1234);
  std::uniform_int_distribution<int> byte(0, 255);
  for (std::size_t len = 0; len < 70; ++len) {
    std::string s;
    for (std::size_t i = 0; i < len; ++i) s.push_back(static_cast<char>(byte(rng)));
    const std::uint16_t ref = crc_bitwise(s);
    EXPECT_EQ(bbx::parse::crc16(s), ref) << "length " << len;
    const std::size_t cut = len / 3;
    const std::uint16_t part = bbx::parse::crc16_update(bbx::parse::crc16_init, s.substr(0, cut));
    EXPECT_EQ(bbx::parse::crc16_update(part, s.substr(cut)), ref) << "streamed, length " << len;
  }
}

}  // namespace
