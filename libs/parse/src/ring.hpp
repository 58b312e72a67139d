#pragma once
// Internal: put ring-buffer records (m samples, g messages) in chronological order from their
// addresses and the declared geometry (docs/dump-format.md 6.1), in place. Not part of the API.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <numeric>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include <bbx/parse/diagnostic.hpp>
#include <bbx/parse/records.hpp>

namespace bbx::parse::detail {

/// Chronological position of a byte address, if it lies on a record boundary inside the ring
/// and the ring declares its oldest record.
[[nodiscard]] std::optional<std::int64_t> ring_position(const RingGeometry& ring,
                                                        std::uint32_t address);

using DiagFn = std::function<void(Severity, DiagKind, std::size_t line, std::string field,
                                  std::string message)>;

/// Ring geometry declared by an m or g header (record_bytes, ring_start/end_address,
/// first/last_address); reports an inconsistent header through `diag` at `line`. nullopt if a field
/// is missing (already reported) or the geometry is unusable.
[[nodiscard]] std::optional<RingGeometry> ring_from_header(const NamedRecord& header,
                                                           std::size_t line, const DiagFn& diag);

struct Placement {
  /// Chronological position of each kept record (a slot offset or an SRAM address: 32 bits
  /// suffice, and half the memory of 64: the m section's copy is alive at the parse's peak).
  std::vector<std::uint32_t> pos;
  std::size_t rejected = 0;
  std::size_t expected = 0;
  std::size_t missing = 0;
  bool chronological = false;
};

/// Keeps records whose `index` and `sram_address` fit the ring, orders them by chronological
/// position (address order if the ring has no first/last), rejects duplicates and reports gaps.
/// T has members index, sram_address, line, flags (ImuSample, GpsRecord). `end_line` is the
/// section's last line (no report goes beyond it).
template <class T>
Placement place_records(std::vector<T>& recs, const std::optional<RingGeometry>& ring,
                        std::size_t end_line, const DiagFn& diag) {
  Placement out;
  const bool usable = ring && ring->first_address && ring->last_address;
  std::int64_t last_pos = -1;
  if (usable) {
    last_pos = *ring_position(*ring, *ring->last_address);
    out.expected = static_cast<std::size_t>(last_pos + 1);
  }
  const bool declares_none = ring && !ring->first_address && !ring->last_address;
  // 1. Validate and compute keys, compacting rejected records out.
  std::vector<std::uint32_t> key;  // < 2^32: slot offsets within the ring, or SRAM addresses
  key.reserve(recs.size());
  std::size_t kept = 0;
  // One division per record: slot and boundary check together; position without a modulo.
  const std::int64_t n_slots = ring ? static_cast<std::int64_t>(ring->slot_count()) : 0;
  const std::int64_t first_slot =
      usable ? (*ring->first_address - ring->start_address) / ring->record_bytes : 0;
  for (std::size_t i = 0; i < recs.size(); ++i) {
    const T& e = recs[i];
    bool ok = true;
    if (ring) {
      const std::uint32_t off = e.sram_address - ring->start_address;
      const std::uint32_t slot = off / ring->record_bytes;
      const bool inside = e.sram_address >= ring->start_address &&
                          e.sram_address < ring->end_address &&
                          slot * ring->record_bytes == off;
      if (!inside || slot != e.index) {
        diag(Severity::error, DiagKind::address_mismatch, e.line, "address",
             inside ? fmt::format("index {} does not match address {} (slot {}): rejected",
                                  e.index, e.sram_address, slot)
                    : fmt::format("address {} is not a record boundary inside the ring "
                                  "[{}, {}) of {}-byte records: rejected",
                                  e.sram_address, ring->start_address, ring->end_address,
                                  ring->record_bytes));
        ok = false;
      } else if (usable) {
        std::int64_t p = static_cast<std::int64_t>(slot) - first_slot;
        if (p < 0) p += n_slots;
        if (p > last_pos) {
          diag(Severity::error, DiagKind::outside_recorded_range, e.line, "address",
               fmt::format("address {} is outside the recorded range first {} .. last {}: "
                           "rejected",
                           e.sram_address, *ring->first_address, *ring->last_address));
          ok = false;
        } else {
          key.push_back(static_cast<std::uint32_t>(p));  // 0 <= p <= last_pos < slot count
        }
      } else if (declares_none) {
        diag(Severity::error, DiagKind::outside_recorded_range, e.line, "address",
             fmt::format("address {}: the header declares no records (first/last = -1): "
                         "rejected",
                         e.sram_address));
        ok = false;
      } else {
        key.push_back(e.sram_address);
      }
    } else {
      key.push_back(e.sram_address);
    }
    if (!ok) {
      ++out.rejected;
      continue;
    }
    if (kept != i) recs[kept] = std::move(recs[i]);
    ++kept;
  }
  recs.resize(kept);

  // 2. Order by key, stably. The firmware prints in address order, which is a rotation of
  // chronological order: detect that (and "already sorted") before a general sort.
  std::size_t descents = 0;
  std::size_t cut = 0;
  for (std::size_t i = 1; i < key.size(); ++i) {
    if (key[i] < key[i - 1]) {
      ++descents;
      cut = i;
    }
  }
  if (descents == 1 && key.back() < key.front()) {
    std::rotate(recs.begin(), recs.begin() + static_cast<std::ptrdiff_t>(cut), recs.end());
    std::rotate(key.begin(), key.begin() + static_cast<std::ptrdiff_t>(cut), key.end());
  } else if (descents > 0) {
    std::vector<std::size_t> perm(recs.size());
    std::iota(perm.begin(), perm.end(), std::size_t{0});
    std::stable_sort(perm.begin(), perm.end(),
                     [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    std::vector<T> sorted;
    sorted.reserve(recs.size());
    std::vector<std::uint32_t> sorted_key;
    sorted_key.reserve(key.size());
    for (const std::size_t i : perm) {
      sorted.push_back(std::move(recs[i]));
      sorted_key.push_back(key[i]);
    }
    recs = std::move(sorted);
    key = std::move(sorted_key);
  }

  // 3. Duplicates (rejected, the kept one flagged) and gaps (flagged, reported per run).
  out.chronological = usable;
  struct Run {
    std::int64_t first_pos;
    std::int64_t last_pos;
  };
  std::vector<Run> runs;
  kept = 0;
  for (std::size_t i = 0; i < recs.size(); ++i) {
    if (kept > 0 && key[i] == key[kept - 1]) {
      diag(Severity::error, DiagKind::duplicate_sample, recs[i].line, "index",
           fmt::format("second record for slot {} (address {}); first at line {}: rejected",
                       recs[i].index, recs[i].sram_address, recs[kept - 1].line));
      recs[kept - 1].flags |= imu::flag_index_duplicate;
      ++out.rejected;
      continue;
    }
    if (usable) {
      const std::int64_t expected_next = kept > 0 ? std::int64_t{key[kept - 1]} + 1 : 0;
      if (key[i] > expected_next) {
        recs[i].flags |= imu::flag_index_gap;
        runs.push_back({expected_next, std::int64_t{key[i]} - 1});
      }
    }
    if (kept != i) {
      recs[kept] = std::move(recs[i]);
      key[kept] = key[i];
    }
    ++kept;
  }
  recs.resize(kept);
  key.resize(kept);
  if (usable) {
    const std::int64_t next = kept > 0 ? std::int64_t{key[kept - 1]} + 1 : 0;
    if (next <= last_pos) runs.push_back({next, last_pos});
  }
  if (!runs.empty()) {
    // Report each missing run where its lines would have been in address order (the firmware
    // prints slots in address order): just after the nearest present lower slot, else at the
    // nearest higher one; never beyond the section's last line.
    std::vector<std::pair<std::uint32_t, std::size_t>> by_slot;
    by_slot.reserve(recs.size());
    for (const T& r : recs) by_slot.emplace_back(r.index, r.line);
    std::sort(by_slot.begin(), by_slot.end());
    const std::int64_t n = n_slots;
    const auto report = [&](std::int64_t s1, std::int64_t s2) {
      using Pair = std::pair<std::uint32_t, std::size_t>;
      const auto lo = std::lower_bound(by_slot.begin(), by_slot.end(),
                                       Pair(static_cast<std::uint32_t>(s1), 0));
      std::size_t line = end_line;
      if (lo != by_slot.begin()) {
        line = std::min(std::prev(lo)->second + 1, end_line);
      } else {
        const auto hi =
            std::upper_bound(by_slot.begin(), by_slot.end(),
                             Pair(static_cast<std::uint32_t>(s2),
                                  std::numeric_limits<std::size_t>::max()));
        if (hi != by_slot.end()) line = hi->second;
      }
      const auto count = static_cast<std::size_t>(s2 - s1 + 1);
      const auto addr = [&](std::int64_t s) {
        return static_cast<std::int64_t>(ring->start_address) + s * ring->record_bytes;
      };
      diag(Severity::error, DiagKind::missing_samples, line, "index",
           count == 1 ? fmt::format("record for slot {} (address {}) missing", s1, addr(s1))
                      : fmt::format("{} records missing: slots {} .. {} (addresses {} .. {})",
                                    count, s1, s2, addr(s1), addr(s2)));
    };
    for (const Run& run : runs) {
      out.missing += static_cast<std::size_t>(run.last_pos - run.first_pos + 1);
      const std::int64_t a = first_slot + run.first_pos;
      const std::int64_t b = first_slot + run.last_pos;
      if (b < n) {
        report(a, b);
      } else if (a >= n) {
        report(a - n, b - n);
      } else {
        report(a, n - 1);
        report(0, b - n);
      }
    }
  }
  out.pos = std::move(key);
  return out;
}

}  // namespace bbx::parse::detail
