#pragma once
// Writers for bbx-sim's outputs (docs/scenarios.md "Outputs"): self-describing CSV with units in
// the column names. Deterministic text (fixed precision, '\n' line ends).
#include <cstdint>
#include <ostream>

#include <bbx/sim/offline_run.hpp>

namespace bbx::sim {

void write_truth_csv(std::ostream& out, const SimResult& result);
/// Same columns for any truth series (e.g. truth_at_rate(scenario, 1000.0), the internal rate).
void write_truth_csv(std::ostream& out, const std::vector<TruthState>& truth);
void write_samples_csv(std::ostream& out, const SimResult& result);
/// Raw UART3 byte stream (sentences in order, CRLF ends).
void write_nmea(std::ostream& out, const SimResult& result);
/// Run description: seed, scenario name, true errors, crash truth (JSON).
void write_sim_json(std::ostream& out, const SimResult& result, const Scenario& scenario,
                    std::uint64_t seed);

}  // namespace bbx::sim
