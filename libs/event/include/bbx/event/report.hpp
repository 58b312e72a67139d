#pragma once
// Text renderings of an Analysis (docs/bbx-event.md "Outputs"): event.json, the CSV tables and the
// stdout summary. Deterministic; every output carries the input SHA-256 and the tool version.
#include <string>

#include <bbx/event/analysis.hpp>

namespace bbx::event {

[[nodiscard]] std::string event_json(const Analysis& a);
/// event,t_ms,dv_long_kmh,dv_lat_kmh,dv_resultant_kmh,dv_long_lower_kmh,dv_long_upper_kmh,...
[[nodiscard]] std::string delta_v_csv(const Analysis& a);
/// event,table,t_s,speed_kmh,speed_source,accel_long_mps2,accel_lat_mps2,yaw_rate_dps,heading_deg,...
[[nodiscard]] std::string precrash_csv(const Analysis& a);
/// 563.8(b) style: event,axis,TS_s,NFP,NLP,sample,t_ms,value_g
[[nodiscard]] std::string acceleration_csv(const Analysis& a);
/// event,t_s,roll_deg
[[nodiscard]] std::string rollover_csv(const Analysis& a);
/// The readable summary (one screen per event).
[[nodiscard]] std::string summary(const Analysis& a);

}  // namespace bbx::event
