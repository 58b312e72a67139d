#pragma once
// One speed trick behind one seam: ask the kernel for transparent huge pages for a large buffer
// that is filled once (the m sample vector, the input bytes, an imu.csv's samples). A hint only
// (madvise(MADV_HUGEPAGE) on the 2 MiB-aligned interior of buffers of 8 MiB or more); no result
// depends on it. On this project's VM every 4 KiB page fault is a costly exit to the hypervisor;
// measured gain: bench/README.md.
#include <cstddef>

namespace bbx::platform {

void advise_huge_pages(void* data, std::size_t bytes) noexcept;

/// Returns the whole 2 MiB pages inside [data, data + bytes) to the kernel
/// (madvise(MADV_DONTNEED): they read as zeros afterwards), for a buffer the caller owns and
/// will not read there again; returns the end of the released part (`data` if none), where the
/// next call should start. Lowers the peak memory of a parse that owns its input.
char* release_pages(char* data, std::size_t bytes) noexcept;

}  // namespace bbx::platform
