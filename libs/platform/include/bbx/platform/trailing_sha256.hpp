#pragma once
// One speed trick behind one seam: the SHA-256 of a buffer that is being filled (a file being
// read) is computed on a worker thread that trails the writer, so hashing costs no time on the
// reading thread when a second core is free. The plain form (no worker) hashes each published
// piece on the caller's thread as it is published. Either way the digest is that of exactly the
// bytes published, in order. Used by bbx::io::read_input; measured gain: bench/README.md
// "Input hashed behind the read".
#include <atomic>
#include <cstddef>
#include <exception>
#include <string>
#include <thread>

#include <bbx/platform/sha256.hpp>

namespace bbx::platform {

class TrailingSha256 {
 public:
  /// `worker`: hash on a worker thread (false: on the caller's thread).
  explicit TrailingSha256(bool worker);
  TrailingSha256(const TrailingSha256&) = delete;
  TrailingSha256& operator=(const TrailingSha256&) = delete;
  /// Stops the worker (what it has not hashed is dropped).
  ~TrailingSha256();

  /// Bytes [0, size) at `data` are final (size never decreases). With a worker, `data` must stay
  /// where it is (std::logic_error otherwise) until settle() or hex_digest().
  void publish(const char* data, std::size_t size);
  /// Waits until everything published is hashed and stops the worker; later pieces are hashed
  /// on the caller's thread. Call it before the buffer moves (a reallocation).
  void settle();
  /// The digest of the bytes published (waits for the worker; rethrows its error).
  [[nodiscard]] std::string hex_digest();

 private:
  static constexpr std::size_t stop_bit = std::size_t{1} << (sizeof(std::size_t) * 8 - 1);
  void work();

  Sha256 sha_;
  const char* data_ = nullptr;   // the buffer the worker reads (fixed while it runs)
  std::size_t hashed_ = 0;       // bytes hashed by the caller's thread (after settle, or plain)
  std::size_t published_ = 0;
  std::atomic<std::size_t> state_{0};  // published size, | stop_bit when the worker is to stop
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace bbx::platform
