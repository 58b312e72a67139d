#include <bbx/parse/huge_pages.hpp>

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace bbx::parse {

void advise_huge_pages(void* data, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  if (bytes < 4 * huge) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t a = (begin + huge - 1) & ~(huge - 1);
  const std::uintptr_t e = (begin + bytes) & ~(huge - 1);
  if (e > a) (void)madvise(reinterpret_cast<void*>(a), e - a, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

char* release_pages(char* data, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_DONTNEED)
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t a = (begin + huge - 1) & ~(huge - 1);
  const std::uintptr_t e = (begin + bytes) & ~(huge - 1);
  if (e <= a) return data;
  if (madvise(reinterpret_cast<void*>(a), e - a, MADV_DONTNEED) != 0) return data;
  return data + (e - begin);
#else
  (void)bytes;
  return data;
#endif
}

BackHalfPrefault::BackHalfPrefault(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  if (bytes < 8 * huge || std::thread::hardware_concurrency() < 2) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t a = (begin + bytes / 2 + huge - 1) & ~(huge - 1);
  const std::uintptr_t e = (begin + bytes) & ~(huge - 1);
  if (e <= a) return;
  thread_ = std::thread([a, e] {
    // In 2 MiB steps: an unsupported kernel (EINVAL) stops at the first.
    for (std::uintptr_t p = a; p < e; p += huge)
      if (madvise(reinterpret_cast<void*>(p), huge, MADV_POPULATE_WRITE) != 0) return;
  });
#else
  (void)data;
  (void)bytes;
#endif
}

BackHalfPrefault::~BackHalfPrefault() {
  if (thread_.joinable()) thread_.join();
}

}  // namespace bbx::parse

