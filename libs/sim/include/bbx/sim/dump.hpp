#pragma once
// A black-box serial dump (docs/dump-format.md) of an offline run, written with bbx::parse's
// DumpWriter: the m section as the firmware's ring buffer would hold it. Sections f, l and g are
// not produced (the format allows any section to be absent).
#include <cstdint>
#include <string>

#include <bbx/sim/offline_run.hpp>

namespace bbx::sim {

struct DumpParams {
  /// Ring of 18-byte records from 0x00000 to 0x37E60 (thesis Table 3.1: 12,720 samples). Longer
  /// runs wrap: the oldest samples are overwritten, as an event data recorder keeps the latest.
  std::uint32_t ring_start_address = 0x00000;
  std::uint32_t ring_end_address = 0x37E60;
  /// Mark the first sample at or after the first crash's t0 as the trigger (else no trigger).
  bool trigger_at_crash = true;
};

[[nodiscard]] std::string write_dump(const SimResult& result, const DumpParams& params = {});

}  // namespace bbx::sim
