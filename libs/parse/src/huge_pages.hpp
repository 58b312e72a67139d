#pragma once
// Internal seam for one speed trick: ask the kernel for transparent huge pages for a large
// buffer that is written once (the m sample vector). A hint only; measured gain: bench/README.md.
#include <cstddef>

namespace bbx::parse::detail {

void advise_huge_pages(void* data, std::size_t bytes) noexcept;

}  // namespace bbx::parse::detail
