// Prefetcher: a worker thread makes the items ahead, the consumer sees exactly the sequence of the
// plain (no thread) form, a producer's exception arrives after the items made before it, and a
// consumer that stops early does not hang.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <bbx/platform/prefetcher.hpp>

namespace bbx::platform {
namespace {

// Item i is the block {i, i+1, ..., i + i % 5}; the producer sleeps unevenly; it throws at
// `throw_at` (if reached).
std::vector<std::vector<int>> consume(unsigned workers, std::size_t depth, int items, int throw_at,
                                      bool& threw) {
  int made = 0;
  Prefetcher<std::vector<int>> p(
      [&](std::vector<int>& block) {
        if (made == throw_at) throw std::runtime_error("item " + std::to_string(made));
        if (made == items) return false;
        std::this_thread::sleep_for(std::chrono::microseconds((made % 3) * 50));
        block.clear();  // a recycled buffer keeps its old contents until cleared
        for (int k = 0; k <= made % 5; ++k) block.push_back(made + k);
        ++made;
        return true;
      },
      workers, depth);
  std::vector<std::vector<int>> seen;
  threw = false;
  try {
    while (const auto* block = p.next()) seen.push_back(*block);
  } catch (const std::runtime_error& e) {
    threw = true;
    EXPECT_EQ(std::string(e.what()), "item " + std::to_string(throw_at));
  }
  return seen;
}

TEST(Prefetcher, ThreadedSequenceIsThePlainSequence) {
  bool threw = false;
  const auto plain = consume(0, 1, 200, -1, threw);
  ASSERT_EQ(plain.size(), 200u);
  EXPECT_FALSE(threw);
  for (int i = 0; i < 200; ++i) {
    ASSERT_EQ(plain[static_cast<std::size_t>(i)].size(), static_cast<std::size_t>(i % 5 + 1));
    EXPECT_EQ(plain[static_cast<std::size_t>(i)].front(), i);
  }
  for (const std::size_t depth : {1u, 2u, 5u}) {
    EXPECT_EQ(consume(1, depth, 200, -1, threw), plain) << "depth " << depth;
    EXPECT_FALSE(threw);
  }
}

TEST(Prefetcher, ExceptionComesAfterTheItemsMadeBeforeIt) {
  for (const unsigned workers : {0u, 1u}) {
    bool threw = false;
    const auto seen = consume(workers, 2, 200, 37, threw);
    EXPECT_TRUE(threw) << "workers " << workers;
    EXPECT_EQ(seen.size(), 37u) << "workers " << workers;
  }
}

TEST(Prefetcher, EmptyProducerAndEarlyStop) {
  bool threw = false;
  EXPECT_TRUE(consume(1, 2, 0, -1, threw).empty());
  int made = 0;
  {
    Prefetcher<int> p([&](int& item) { item = made++; return true; }, 1, 2);  // never ends
    ASSERT_NE(p.next(), nullptr);
    EXPECT_EQ(*p.next(), 1);
  }  // destroyed while the worker waits for a free slot: must not hang
  EXPECT_GE(made, 2);
}

}  // namespace
}  // namespace bbx::platform
