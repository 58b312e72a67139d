// SPDX-License-Identifier: GPL-3.0-or-later
// 23LC1024 instruction set and modes (datasheet DS20005142 sections 2.2-2.6).
#include <bbx/rig/sram_23lc1024.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace bbx::rig {
namespace {

std::vector<std::uint8_t> xfer(Sram23lc1024& s, std::vector<std::uint8_t> out) {
  std::vector<std::uint8_t> in;
  s.select(true);
  for (auto b : out) in.push_back(s.transfer(b));
  s.select(false);
  return in;
}

TEST(Sram23lc1024, SequentialWriteReadAcrossPagesAndWrap) {
  Sram23lc1024 s(7);
  EXPECT_EQ(xfer(s, {0x05, 0x00})[1], 0x40);  // RDMR: sequential is the power-on mode
  xfer(s, {0x02, 0x01, 0xFF, 0xFE, 1, 2, 3, 4});  // 0x1FFFE.. wraps to 0x00000
  EXPECT_EQ(s.memory()[0x1FFFE], 1);
  EXPECT_EQ(s.memory()[0x1FFFF], 2);
  EXPECT_EQ(s.memory()[0x00000], 3);
  EXPECT_EQ(s.memory()[0x00001], 4);
  const auto r = xfer(s, {0x03, 0xFF, 0xFF, 0xFE, 0, 0, 0, 0});  // A23..A17 ignored
  EXPECT_EQ(std::vector<std::uint8_t>(r.begin() + 4, r.end()), (std::vector<std::uint8_t>{1, 2, 3, 4}));
}

TEST(Sram23lc1024, PageModeWrapsInside32Bytes) {
  Sram23lc1024 s(7);
  xfer(s, {0x01, 0x80});  // WRMR page mode
  EXPECT_EQ(s.mode_register(), 0x80);
  xfer(s, {0x02, 0x00, 0x00, 0x1F, 9, 8});
  EXPECT_EQ(s.memory()[0x1F], 9);
  EXPECT_EQ(s.memory()[0x00], 8);
}

TEST(Sram23lc1024, ByteModeTakesOneByteAndChipSelectEndsInstruction) {
  Sram23lc1024 s(7);
  const std::uint8_t before = s.memory()[0x11];
  xfer(s, {0x01, 0x00});
  xfer(s, {0x02, 0x00, 0x00, 0x10, 0x5A, 0x6B});
  EXPECT_EQ(s.memory()[0x10], 0x5A);
  EXPECT_EQ(s.memory()[0x11], before);
  // Deselected: SO high impedance, nothing happens.
  EXPECT_EQ(s.transfer(0x03), 0xFF);
  EXPECT_EQ(s.protocol_errors(), 0u);
  xfer(s, {0x77});
  EXPECT_EQ(s.protocol_errors(), 1u);
}

TEST(Sram23lc1024, PowerUpContentsDependOnSeedOnly) {
  Sram23lc1024 a(3), b(3), c(4);
  EXPECT_EQ(a.memory(), b.memory());
  EXPECT_NE(a.memory(), c.memory());
}

}  // namespace
}  // namespace bbx::rig
