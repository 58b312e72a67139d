// OrderedWriter: chunks formatted on worker threads reach the stream in submission order, exactly
// the bytes of the plain (no thread) form; a formatter's exception stops the output and is
// rethrown by finish().
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include <bbx/platform/ordered_writer.hpp>

namespace bbx::platform {
namespace {

// Chunk i is "i:" followed by i % 7 + 1 letters; later chunks often finish first (they sleep less).
std::string run(unsigned workers, std::size_t pending, int chunks) {
  std::ostringstream out;
  OrderedWriter w(out, workers, pending);
  for (int i = 0; i < chunks; ++i) {
    w.submit([i](std::string& text) {
      std::this_thread::sleep_for(std::chrono::microseconds((5 - i % 5) * 20));
      text = std::to_string(i) + ":" + std::string(static_cast<std::size_t>(i % 7 + 1), char('a' + i % 26)) + "\n";
    });
  }
  w.finish();
  return out.str();
}

TEST(OrderedWriter, ThreadedOutputIsTheSequentialOutput) {
  std::string expected;
  for (int i = 0; i < 200; ++i)
    expected += std::to_string(i) + ":" + std::string(static_cast<std::size_t>(i % 7 + 1), char('a' + i % 26)) + "\n";
  EXPECT_EQ(run(0, 1, 200), expected);
  EXPECT_EQ(run(1, 4, 200), expected);
  EXPECT_EQ(run(2, 1, 200), expected);
  EXPECT_EQ(run(2, 8, 200), expected);
  EXPECT_EQ(run(4, 3, 200), expected);
}

TEST(OrderedWriter, FinishRethrowsAndNothingAfterTheFailedChunkIsWritten) {
  for (const unsigned workers : {0u, 2u}) {
    std::ostringstream out;
    OrderedWriter w(out, workers, 4);
    w.submit([](std::string& t) { t = "first\n"; });
    w.submit([](std::string&) { throw std::runtime_error("chunk 2 failed"); });
    w.submit([](std::string& t) { t = "third\n"; });
    try {
      w.finish();
      FAIL() << "finish() did not rethrow";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "chunk 2 failed");
    }
    EXPECT_EQ(out.str(), "first\n") << "workers " << workers;
    EXPECT_NO_THROW(w.finish());  // idempotent; the error was reported once
  }
}

TEST(OrderedWriter, EmptyRunWritesNothing) {
  std::ostringstream out;
  { OrderedWriter w(out, 2, 2); }
  EXPECT_EQ(out.str(), "");
}

}  // namespace
}  // namespace bbx::platform
