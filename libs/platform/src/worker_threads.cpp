#include <bbx/platform/worker_threads.hpp>

#include <algorithm>
#include <thread>

namespace bbx::platform {

unsigned worker_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n <= 1 ? 0u : std::min(n, 2u);
}

}  // namespace bbx::platform
