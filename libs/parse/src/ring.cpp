#include "ring.hpp"

namespace bbx::parse::detail {

std::optional<std::int64_t> ring_position(const RingGeometry& ring, std::uint32_t address) {
  if (!ring.first_address || ring.record_bytes == 0) return std::nullopt;
  if (address < ring.start_address || address >= ring.end_address) return std::nullopt;
  if ((address - ring.start_address) % ring.record_bytes != 0) return std::nullopt;
  const std::int64_t n = ring.slot_count();
  const std::int64_t slot = (address - ring.start_address) / ring.record_bytes;
  const std::int64_t first = (*ring.first_address - ring.start_address) / ring.record_bytes;
  return ((slot - first) % n + n) % n;
}

}  // namespace bbx::parse::detail
