#include <bbx/io/input.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bbx/platform/huge_pages.hpp>
#include <bbx/platform/trailing_sha256.hpp>
#include <bbx/platform/worker_threads.hpp>

namespace bbx::io {

namespace {

[[noreturn]] void unreadable(const std::string& name, const std::string& why) {
  throw Failure(ExitCode::unreadable, name + ": " + why);
}

std::string errno_text(int err) { return std::strerror(err); }

std::string kind_of_mode(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

class Fd {
 public:
  explicit Fd(int fd, bool owned) : fd_(fd), owned_(owned) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (owned_ && fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
  bool owned_;
};

struct ReadBytes {
  std::string bytes;
  std::string sha256;
};

// Reads until EOF, refusing more than max_bytes (an endless pipe stops at the limit), and hashes
// the bytes as they arrive: with a second core the hash trails the read on a worker
// (platform::TrailingSha256), else each piece is hashed while it is still in cache.
ReadBytes read_all(int fd, const std::string& name, std::uint64_t expected, std::uint64_t max_bytes) {
  ReadBytes out;
  std::string& bytes = out.bytes;
  constexpr std::size_t chunk = 1 << 16;
  if (expected > 0) {
    // Room for the whole file plus the chunk of the read that finds the end, so the buffer is
    // never regrown (a regrowth copies it and holds it twice).
    bytes.reserve(static_cast<std::size_t>(expected) + chunk);
    platform::advise_huge_pages(bytes.data(), bytes.capacity());  // a hint (huge_pages.hpp)
  }
  // The worker needs a buffer that stays put: a file of known size (a pipe's buffer regrows).
  platform::TrailingSha256 hash(expected > 0 && platform::worker_threads() > 0);
  std::size_t used = 0;
  for (;;) {
    if (bytes.size() < used + chunk) {
      if (used + chunk > bytes.capacity()) hash.settle();  // the file grew: the buffer moves
      bytes.resize(used + chunk);
    }
    const ssize_t n = ::read(fd, bytes.data() + used, chunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      unreadable(name, "read error: " + errno_text(errno));
    }
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
    if (used > max_bytes)
      unreadable(name, "more than the input limit of " + std::to_string(max_bytes) +
                           " bytes (an endless stream?); nothing processed");
    hash.publish(bytes.data(), used);
  }
  bytes.resize(used);
  out.sha256 = hash.hex_digest();
  return out;
}

}  // namespace

FileId file_id(const std::string& path) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0) return {};
  return {static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino), true};
}

Input read_input(const std::string& path, const ReadParams& params) {
  Input in;
  in.name = path;
  const bool is_stdin = path == "-";
  const std::string name = is_stdin ? std::string("standard input") : path;
  int raw = STDIN_FILENO;
  if (!is_stdin) {
    // O_NONBLOCK so that opening a FIFO without a writer cannot hang; cleared after the checks.
    raw = ::open(path.c_str(), O_RDONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
    if (raw < 0) unreadable(name, "cannot open: " + errno_text(errno));
  }
  const Fd fd(raw, !is_stdin);
  struct stat st{};
  if (::fstat(fd.get(), &st) != 0) {
    if (is_stdin && errno == EBADF) unreadable(name, "standard input is closed");
    unreadable(name, "cannot stat: " + errno_text(errno));
  }
  if (!S_ISREG(st.st_mode) && !S_ISFIFO(st.st_mode))
    unreadable(name, "is " + kind_of_mode(st.st_mode) + ", not a regular file or pipe");
  if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > params.max_bytes)
    unreadable(name, std::to_string(st.st_size) + " bytes, more than the input limit of " +
                         std::to_string(params.max_bytes) + " bytes");
  if (!is_stdin) {
    const int flags = ::fcntl(fd.get(), F_GETFL);
    if (flags >= 0) ::fcntl(fd.get(), F_SETFL, flags & ~O_NONBLOCK);
    std::error_code ec;
    in.resolved = std::filesystem::canonical(path, ec).string();
  }
  in.id = {static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino), true};
  ReadBytes read = read_all(fd.get(), name, S_ISREG(st.st_mode) ? static_cast<std::uint64_t>(st.st_size) : 0,
                            params.max_bytes);
  in.bytes = std::move(read.bytes);
  in.sha256 = std::move(read.sha256);
  in.kind = classify(in.bytes);
  return in;
}

}  // namespace bbx::io
