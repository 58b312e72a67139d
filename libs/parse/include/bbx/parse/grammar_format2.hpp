#pragma once
// Dump format 2 (docs/dump-format.md section 13) as data: the fields appended to the version-1
// tables of grammar.hpp, the tables of the new sections h and e, the g record `sentences` bits
// and the magnetometer not-new marker. tests/parse/grammar_doc_test.cpp checks the doc against them.
#include <array>
#include <cstdint>

#include <bbx/parse/field_spec.hpp>

namespace bbx::parse {

/// Latest format version the firmware prints; formats 1 .. dump_format_latest are defined.
inline constexpr int dump_format_latest = 2;
/// docs/dump-format.md table `grammar:l_v2` (appended to section l).
inline constexpr std::array<FieldSpec, 16> poweron_fields_v2{{
    {"firmware_version", FieldType::text, 11, "-", "-", "firmware that printed the dump (BBX_FW_VERSION)"},
    {"device_serial", FieldType::i32, 0, "-", "-", "unit serial from the internal EEPROM device record (-1: not programmed)"},
    {"event_number", FieldType::u32, 0, "-", "-", "number of this acquisition's event in the event table (0: no event)"},
    {"event_counter", FieldType::u32, 0, "-", "-", "events recorded by this unit since manufacture, this one included"},
    {"trigger_source", FieldType::u8, 0, "code", "-", "0 no trigger, 1 accel/gyro threshold (trigger_fired_*), 2 rollover"},
    {"trigger_rollover_tilt_deg", FieldType::u16, 0, "deg", "-", "rollover: tilt that fires alone (critical angle; 0: rollover trigger off, R0)"},
    {"trigger_rollover_rate_dps", FieldType::u16, 0, "dps", "-", "rollover: rate that fires at zero tilt on the rate-angle line (0: off)"},
    {"trigger_tilt_deg", FieldType::i16, 0, "deg", "-", "tilt from the power-on attitude at the trigger (0: below 10 deg, not computed)"},
    {"trigger_tilt_rate_dps", FieldType::i16, 0, "dps", "-", "rate about horizontal axes at the trigger (0: tilt below 10 deg)"},
    {"peak_tilt_deg", FieldType::i16, 0, "deg", "-", "largest tilt from the power-on attitude in the acquisition (0: below 10 deg)"},
    {"delta_v_kmh_x10", FieldType::u16, 0, "km/h/10", "-", "largest 150 ms delta-V magnitude from the trigger on (lower bound if clipped)"},
    {"accel_clipped_samples", FieldType::u16, 0, "-", "-", "samples with an accel axis at >= 98 % of full scale"},
    {"event_locked", FieldType::code, 0, "-", "-", "the event reached the lock criterion and is locked"},
    {"lock_reason", FieldType::u8, 0, "code", "-", "0 not locked, 1 delta-V >= 25 km/h, 2 rollover"},
    {"imu_self_test", FieldType::u8, 0, "code", "-", "0 not run (no factory record), 1 passed, 2 failed"},
    {"mag_self_test", FieldType::u8, 0, "code", "-", "0 not run (no factory record), 1 passed, 2 failed"},
}};
/// docs/dump-format.md table `grammar:m_header_v2` (appended to the m header).
inline constexpr std::array<FieldSpec, 1> imu_header_fields_v2{{
    {"first_sample_number", FieldType::u32, 0, "-", "-", "sample number (from 0 at S) of the oldest slot in the dump"},
}};
/// docs/dump-format.md table `grammar:g_record_v2` (appended to every g record).
inline constexpr std::array<FieldSpec, 7> gps_record_fields_v2{{
    {"sentences", FieldType::u8, 0, "-", "-", "bits of what the record holds: 1 RMC, 2 VTG, 4 GGA, 8 GSA, 16 PPS stamp"},
    {"rmc_sample", FieldType::i32, 0, "-", "-", "sample number at which the RMC's `$` was read (-1: no RMC in this epoch)"},
    {"vtg_sample", FieldType::i32, 0, "-", "-", "same for VTG (-1: none)"},
    {"gga_sample", FieldType::i32, 0, "-", "-", "same for GGA (-1: none)"},
    {"gsa_sample", FieldType::i32, 0, "-", "-", "same for GSA (-1: none)"},
    {"pps_sample", FieldType::i32, 0, "-", "-", "sample whose data-ready edge was the last before this epoch's PPS edge (-1: no PPS)"},
    {"pps_offset_us", FieldType::i32, 0, "us", "-", "microseconds from that data-ready edge to the PPS edge (-1: no PPS)"},
}};
/// docs/dump-format.md table `grammar:h` (section h).
inline constexpr std::array<FieldSpec, 18> health_fields{{
    {"samples_written", FieldType::u32, 0, "-", "-", "samples written since S (more than the ring holds when it wrapped)"},
    {"mag_present", FieldType::u8, 0, "-", "-", "1 if the AK8963 answered at power-on, 0 if the acquisition ran without it"},
    {"mag_not_ready", FieldType::u16, 0, "-", "-", "samples whose magnetometer reading was not new (marked -32767)"},
    {"mag_overflow", FieldType::u16, 0, "-", "-", "samples with AK8963 ST2.HOFL (marked -32768)"},
    {"imu_read_errors", FieldType::u16, 0, "-", "-", "failed sample reads (all nine values -32768)"},
    {"drdy_timeouts", FieldType::u16, 0, "-", "-", "waits of 30 ms without data-ready (no slot written for the wait)"},
    {"i2c_failures", FieldType::u16, 0, "-", "-", "failed I2C transfers during the acquisition"},
    {"gps_sentences_ok", FieldType::u16, 0, "-", "-", "NMEA sentences accepted"},
    {"gps_sentences_bad", FieldType::u16, 0, "-", "-", "NMEA sentences rejected (checksum, framing, length, field size)"},
    {"gps_records", FieldType::u16, 0, "-", "-", "GPS records stored (the ring keeps the last 256)"},
    {"gps_records_incomplete", FieldType::u16, 0, "-", "-", "stored records missing one of RMC, VTG, GGA, GSA"},
    {"gps_sentences_orphaned", FieldType::u16, 0, "-", "-", "epochs of untimed sentences only (VTG/GSA without RMC/GGA), not stored"},
    {"gps_pps_edges", FieldType::u16, 0, "-", "-", "PPS rising edges seen while recording"},
    {"sample_service_mean_us", FieldType::u16, 0, "us", "-", "mean time from data-ready to the record stored (sleep included)"},
    {"sample_service_max_us", FieldType::u16, 0, "us", "-", "longest such time"},
    {"stop_reason", FieldType::u8, 0, "code", "-", "0 none, 1 trigger + window, 2 user, 3 memory full, 4 IMU lost"},
    {"eeprom_copy", FieldType::u8, 0, "code", "-", "24AA1025 copy: 0 not done, 1 done and verified, 2 failed, 3 skipped (no crash or E0), 4 skipped: the pair holds a locked event"},
    {"reset_cause", FieldType::u8, 0, "-", "-", "MCUSR at boot (1 power-on, 2 external, 4 brown-out, 8 watchdog)"},
}};
/// docs/dump-format.md table `grammar:e_header` (section e header).
inline constexpr std::array<FieldSpec, 4> event_header_fields{{
    {"event_counter", FieldType::u32, 0, "-", "-", "events recorded by this unit since manufacture"},
    {"table_slots", FieldType::u8, 0, "-", "-", "slots in the table (8)"},
    {"copy_event", FieldType::u32, 0, "-", "-", "event whose acquisition the 24AA1025 copy holds (0: none)"},
    {"copy_locked", FieldType::u8, 0, "-", "-", "1: that copy is locked and is not overwritten by a later event"},
}};
/// docs/dump-format.md table `grammar:e_record` (section e records).
inline constexpr std::array<FieldSpec, 11> event_record_fields{{
    {"slot", FieldType::u8, 0, "-", "-", "table slot"},
    {"event_number", FieldType::u32, 0, "-", "-", "event number (1 = first event of the unit)"},
    {"trigger_source", FieldType::u8, 0, "code", "-", "1 accel/gyro threshold, 2 rollover"},
    {"lock_reason", FieldType::u8, 0, "code", "-", "0 not locked (slot reusable), 1 delta-V >= 25 km/h, 2 rollover"},
    {"delta_v_kmh_x10", FieldType::u16, 0, "km/h/10", "-", "largest 150 ms delta-V magnitude (lower bound if clipped)"},
    {"peak_tilt_deg", FieldType::i16, 0, "deg", "-", "largest tilt (0: below 10 deg)"},
    {"accel_clipped_samples", FieldType::u16, 0, "-", "-", "samples with an accel axis at >= 98 % of full scale"},
    {"samples_written", FieldType::u32, 0, "-", "-", "samples written in that acquisition"},
    {"trigger_sample", FieldType::u32, 0, "-", "-", "sample number of the trigger"},
    {"date", FieldType::token, 6, "-", "-", "GPS date of the last epoch before the trigger (ddmmyy, `-` none)"},
    {"utc_time", FieldType::token, 10, "-", "-", "GPS time of that epoch (hhmmss.ss, `-` none)"},
}};
/// Format-2 g record `sentences` bits.
inline constexpr unsigned gps_sentence_rmc = 1, gps_sentence_vtg = 2, gps_sentence_gga = 4, gps_sentence_gsa = 8,
                          gps_sentence_pps = 16;
/// Format-2 magnetometer marker: hx = hy = hz = this value means "reading not new".
inline constexpr std::int16_t mag_not_new_raw = -32767;

}  // namespace bbx::parse
