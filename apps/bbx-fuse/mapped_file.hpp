#pragma once
// Read-only view of a whole input file: memory-mapped (a 100 MB imu.csv is neither copied nor
// zero-filled), or read into memory when it cannot be mapped (empty file, pipe).
#include <optional>
#include <string>
#include <string_view>

namespace bbx::fuse_app {

class MappedFile {
 public:
  /// nullopt if the file cannot be opened or read.
  [[nodiscard]] static std::optional<MappedFile> open(const std::string& path);
  MappedFile(MappedFile&& other) noexcept;
  MappedFile& operator=(MappedFile&&) = delete;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile();

  [[nodiscard]] std::string_view view() const { return view_; }

 private:
  MappedFile() = default;
  void* map_ = nullptr;
  std::size_t map_bytes_ = 0;
  std::string fallback_;
  std::string_view view_;
};

}  // namespace bbx::fuse_app
