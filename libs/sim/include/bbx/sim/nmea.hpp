#pragma once
// NMEA 0183 output of the simulated GPS receiver (RMC, GGA, GSA, VTG), from truth plus noise.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <bbx/sim/scenario.hpp>

namespace bbx::sim {

class Trajectory;

struct NmeaSentence {
  double t_s = 0.0;   ///< scenario time of the first byte on UART3
  double t_epoch_s = 0.0;  ///< the fix epoch the sentence describes
  std::string text;   ///< complete sentence "$GPRMC,...*hh\r\n"
};

/// XOR of the bytes between '$' and '*' (exclusive), NMEA 0183.
[[nodiscard]] std::uint8_t nmea_checksum(std::string_view body);

/// All sentences of a run, in transmission order. Deterministic for (scenario, seed).
[[nodiscard]] std::vector<NmeaSentence> generate_nmea(const Scenario& scenario,
                                                      const Trajectory& trajectory,
                                                      std::uint64_t seed);

}  // namespace bbx::sim
