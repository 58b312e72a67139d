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

std::optional<RingGeometry> ring_from_header(const NamedRecord& h, std::size_t line,
                                             const DiagFn& diag) {
  const auto rb = h.integer("record_bytes");
  const auto rs = h.integer("ring_start_address");
  const auto re = h.integer("ring_end_address");
  const auto first = h.integer("first_address");
  const auto last = h.integer("last_address");
  if (!rb || !rs || !re || !first || !last) return std::nullopt;  // missing_field reported
  const auto bad = [&](std::string field, std::string msg) {
    diag(Severity::error, DiagKind::inconsistent_header, line, std::move(field), std::move(msg));
    return std::nullopt;
  };
  if (*rb <= 0 || *re <= *rs || (*re - *rs) % *rb != 0) {
    return bad("ring_end_address",
               fmt::format("ring [{}, {}) is not a positive whole number of {}-byte records", *rs,
                           *re, *rb));
  }
  RingGeometry g;
  g.record_bytes = static_cast<std::uint32_t>(*rb);
  g.start_address = static_cast<std::uint32_t>(*rs);
  g.end_address = static_cast<std::uint32_t>(*re);
  if ((*first < 0) != (*last < 0)) {
    return bad("first_address", "first_address and last_address must both be -1 or both set");
  }
  if (*first >= 0) {
    const auto on_ring = [&](std::int64_t a) {
      return a >= *rs && a < *re && (a - *rs) % *rb == 0;
    };
    if (!on_ring(*first) || !on_ring(*last)) {
      return bad("first_address", fmt::format("first {} / last {} not record boundaries inside "
                                              "the ring",
                                              *first, *last));
    }
    g.first_address = static_cast<std::uint32_t>(*first);
    g.last_address = static_cast<std::uint32_t>(*last);
  }
  return g;
}

}  // namespace bbx::parse::detail
