#include <bbx/platform/huge_pages.hpp>

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace bbx::platform {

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

}  // namespace bbx::platform
