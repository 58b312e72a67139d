#include <bbx/platform/trailing_sha256.hpp>

#include <stdexcept>
#include <string_view>

namespace bbx::platform {

TrailingSha256::TrailingSha256(bool worker) {
  if (worker) worker_ = std::thread([this] { work(); });
}

TrailingSha256::~TrailingSha256() {
  if (!worker_.joinable()) return;
  state_.store(stop_bit, std::memory_order_release);  // size 0: nothing more to hash
  state_.notify_one();
  worker_.join();
}

// The worker hashes [done, published) whenever the published size grows; it waits on the atomic
// (a futex) when it has caught up, and returns once it has caught up with a stop request.
void TrailingSha256::work() {
  std::size_t done = 0;
  try {
    for (;;) {
      const std::size_t state = state_.load(std::memory_order_acquire);
      const std::size_t size = state & ~stop_bit;
      if (size > done) {
        sha_.update(std::string_view(data_ + done, size - done));
        done = size;
      } else if ((state & stop_bit) != 0) {
        return;
      } else {
        state_.wait(state, std::memory_order_acquire);
      }
    }
  } catch (...) {
    error_ = std::current_exception();
  }
}

void TrailingSha256::publish(const char* data, std::size_t size) {
  if (size < published_) throw std::logic_error("TrailingSha256: published size went down");
  if (worker_.joinable()) {
    if (data_ == nullptr) {
      data_ = data;  // written before the release store below: the worker sees it with the size
    } else if (data != data_) {
      throw std::logic_error("TrailingSha256: the buffer moved while the worker hashes it");
    }
    published_ = size;
    state_.store(size, std::memory_order_release);
    state_.notify_one();
    return;
  }
  sha_.update(std::string_view(data + hashed_, size - hashed_));
  hashed_ = published_ = size;
}

void TrailingSha256::settle() {
  if (!worker_.joinable()) return;
  state_.store(published_ | stop_bit, std::memory_order_release);
  state_.notify_one();
  worker_.join();
  hashed_ = published_;
  if (error_) std::rethrow_exception(error_);
}

std::string TrailingSha256::hex_digest() {
  settle();
  return sha_.hex_digest();
}

}  // namespace bbx::platform
