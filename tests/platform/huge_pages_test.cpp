// release_pages returns exactly the whole 2 MiB pages inside the range (they read as zeros), leaves
// every other byte alone and says where the next call starts; advise_huge_pages changes no byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <bbx/platform/huge_pages.hpp>

namespace bbx::platform {
namespace {

constexpr std::size_t huge = std::size_t{2} << 20;

TEST(HugePages, AdviceChangesNoByte) {
  std::vector<char> buffer(5 * huge, 'x');
  advise_huge_pages(buffer.data(), buffer.size());
  EXPECT_TRUE(std::all_of(buffer.begin(), buffer.end(), [](char c) { return c == 'x'; }));
}

TEST(HugePages, ReleaseTouchesOnlyWholePagesInside) {
  std::vector<char> buffer(5 * huge, 'x');
  char* const data = buffer.data();
  const std::size_t bytes = 3 * huge + 12345;
  char* const next = release_pages(data, bytes);
#if defined(__linux__)
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + huge - 1) & ~std::uintptr_t{huge - 1};
  const std::uintptr_t end = (begin + bytes) & ~std::uintptr_t{huge - 1};
  ASSERT_GT(end, first);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(next), end);
  for (std::size_t i = 0; i < buffer.size(); ++i) {
    const auto at = begin + i;
    const char expected = (at >= first && at < end) ? '\0' : 'x';
    ASSERT_EQ(buffer[i], expected) << "byte " << i;
  }
#else
  EXPECT_EQ(next, data);
#endif
}

TEST(HugePages, RangeWithoutAWholePageIsLeftAlone) {
  std::vector<char> buffer(huge, 'x');
  EXPECT_EQ(release_pages(buffer.data(), buffer.size() / 2), buffer.data());
  EXPECT_TRUE(std::all_of(buffer.begin(), buffer.end(), [](char c) { return c == 'x'; }));
}

}  // namespace
}  // namespace bbx::platform
