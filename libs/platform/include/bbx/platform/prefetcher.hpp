#pragma once
// One speed trick behind one seam: the items of a sequential producer (e.g. blocks of CSV rows
// parsed and calibrated) are made on a worker thread while the consumer uses the previous ones,
// in the same order as a sequential loop; the item buffers are recycled, so their memory is
// touched once. The plain form is workers = 0: next() calls the producer itself. Used by
// bbx-fuse's imu.csv input; measured gain: bench/README.md "Prefetched input blocks".
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace bbx::platform {

template <class Item>
class Prefetcher {
 public:
  /// Fills the next item into the (recycled, possibly non-empty) item it is given; false when
  /// there is none (the item is then ignored).
  using Produce = std::function<bool(Item&)>;

  /// `workers` 0: no thread; otherwise one thread produces up to `depth` (>= 1) items ahead.
  Prefetcher(Produce produce, unsigned workers, std::size_t depth = 2)
      : produce_(std::move(produce)), items_(workers == 0 ? 1 : depth + 1) {
    if (workers == 0) return;
    for (std::size_t i = 0; i < items_.size(); ++i) free_.push_back(i);
    worker_ = std::thread([this] { work(); });
  }
  Prefetcher(const Prefetcher&) = delete;
  Prefetcher& operator=(const Prefetcher&) = delete;
  /// Stops the worker after the item it is making (nothing more is produced).
  ~Prefetcher() {
    if (!worker_.joinable()) return;
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    worker_.join();
  }

  /// The next item in production order, or nullptr at the end; valid until the next call.
  /// Rethrows the producer's exception in its place (after the items made before it).
  Item* next() {
    if (!worker_.joinable()) return produce_(items_[0]) ? &items_[0] : nullptr;
    std::unique_lock lock(mutex_);
    if (current_ != none) {
      free_.push_back(current_);
      current_ = none;
      changed_.notify_all();
    }
    changed_.wait(lock, [this] { return !ready_.empty() || ended_; });
    if (ready_.empty()) {
      if (error_) std::rethrow_exception(error_);
      return nullptr;
    }
    current_ = ready_.front();
    ready_.pop_front();
    return &items_[current_];
  }

 private:
  static constexpr std::size_t none = static_cast<std::size_t>(-1);

  void work() {
    while (true) {
      std::size_t slot = none;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return stop_ || !free_.empty(); });
        if (stop_) return;
        slot = free_.front();
        free_.pop_front();
      }
      bool more = false;
      std::exception_ptr error;
      try {
        more = produce_(items_[slot]);
      } catch (...) {
        error = std::current_exception();
      }
      {
        const std::lock_guard lock(mutex_);
        if (more) {
          ready_.push_back(slot);
        } else {
          error_ = error;
          ended_ = true;
        }
      }
      changed_.notify_all();
      if (!more) return;
    }
  }

  Produce produce_;
  std::vector<Item> items_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::size_t> free_;
  std::deque<std::size_t> ready_;
  std::size_t current_ = none;
  bool ended_ = false;
  bool stop_ = false;
  std::exception_ptr error_;
  std::thread worker_;  // last: started after every member it uses exists
};

}  // namespace bbx::platform
