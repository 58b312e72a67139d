#include "mapped_file.hpp"

#include <fstream>
#include <iterator>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace bbx::fuse_app {

std::optional<MappedFile> MappedFile::open(const std::string& path) {
  MappedFile f;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd >= 0) {
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
      const auto bytes = static_cast<std::size_t>(st.st_size);
      void* p = ::mmap(nullptr, bytes, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (p != MAP_FAILED) {
        ::close(fd);
        f.map_ = p;
        f.map_bytes_ = bytes;
        f.view_ = std::string_view(static_cast<const char*>(p), bytes);
        return f;
      }
    }
    ::close(fd);
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  f.fallback_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) return std::nullopt;
  f.view_ = f.fallback_;
  return f;
}

MappedFile::MappedFile(MappedFile&& other) noexcept
    : map_(other.map_), map_bytes_(other.map_bytes_), fallback_(std::move(other.fallback_)) {
  view_ = map_ != nullptr ? other.view_ : std::string_view(fallback_);
  other.map_ = nullptr;
  other.map_bytes_ = 0;
  other.view_ = {};
}

MappedFile::~MappedFile() {
  if (map_ != nullptr) ::munmap(map_, map_bytes_);
}

}  // namespace bbx::fuse_app
