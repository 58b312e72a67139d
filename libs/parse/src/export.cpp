#include <bbx/parse/export.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <bbx/parse/imu_csv.hpp>

#include <bbx/version.hpp>

#include <cmath>
#include <fstream>
#include <iterator>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace bbx::parse {
namespace {

using Json = nlohmann::ordered_json;

// Fixed formats so output bytes are reproducible: SI values with 9 significant digits, t_s with
// microseconds, degrees with 9 decimals. NaN prints "nan", an absent optional an empty cell.
void put_g9(std::string& line, double v) { fmt::format_to(std::back_inserter(line), "{:.9g}", v); }

void put_opt(std::string& line, const std::optional<double>& v, const char* format_is_fixed9) {
  if (!v) return;
  if (format_is_fixed9 != nullptr) {
    fmt::format_to(std::back_inserter(line), "{:.9f}", *v);
  } else {
    put_g9(line, *v);
  }
}

Json named_json(const NamedRecord& rec) {
  Json fields = Json::object();
  for (std::size_t i = 0; i < rec.spec.size(); ++i) {
    const FieldSpec& spec = rec.spec[i];
    if (i >= rec.values.size() || !rec.values[i]) {
      fields[std::string(spec.name)] = nullptr;
      continue;
    }
    const FieldValue& v = *rec.values[i];
    Json f = Json::object();
    if (int_range(spec.type)) {
      f["value"] = v.number;
    } else {
      f["value"] = v.text == "-" ? std::string() : v.text;
    }
    if (spec.type == FieldType::code) {
      f["meaning"] = v.number == code_yes ? "yes" : v.number == code_no ? "no" : "invalid";
    }
    f["unit"] = std::string(spec.unit);
    f["defs_h"] = std::string(spec.defs_h);
    f["line"] = v.line;
    f["checksummed"] = v.checksummed;
    fields[std::string(spec.name)] = std::move(f);
  }
  return fields;
}

Json header_json(const ParseResult& r, const char* section) {
  Json j = Json::object();
  j["tool"] = "bbx-parse";
  j["bbx_version"] = version_string;
  j["git_hash"] = git_hash;
  j["source"] = r.source_name;
  j["input_sha256"] = r.input_sha256;
  j["format_version"] = r.format_version;
  if (section != nullptr) j["section"] = section;
  return j;
}

Json section_json(const ParseResult& r, const NamedRecord& rec, const char* section) {
  Json j = header_json(r, section);
  j["present"] = rec.present;
  j["begin_line"] = rec.begin_line;
  j["end_line"] = rec.end_line;
  j["fields"] = named_json(rec);
  return j;
}

Json count_json(const SectionCount& c) {
  Json j = Json::object();
  j["present"] = c.present;
  j["lines"] = c.lines;
  j["accepted"] = c.accepted;
  j["rejected"] = c.rejected;
  j["blank"] = c.blank;
  if (c.declared) {
    j["declared"] = *c.declared;
  } else {
    j["declared"] = nullptr;
  }
  return j;
}

template <class T>
Json opt_json(const std::optional<T>& v) {
  return v ? Json(*v) : Json(nullptr);
}

// Writes `path` completely or not at all: a temporary file next to it, renamed into place.
template <class F>
void write_file(const std::filesystem::path& path, F&& fill) {
  // The temporary name is created exclusively (O_EXCL), so a file this run did not create is
  // never truncated or removed, whatever its name.
  std::filesystem::path tmp;
  for (unsigned attempt = 0;; ++attempt) {
    tmp = path;
    tmp += fmt::format(".partial-{}-{}", ::getpid(), attempt);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
    if (fd >= 0) {
      ::close(fd);
      break;
    }
    if (errno != EEXIST || attempt > 100)
      throw WriteError(fmt::format("{}: cannot create a temporary file", path.string()));
  }
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) fill(out);
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw WriteError(fmt::format("{}: cannot write", path.string()));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw WriteError(fmt::format("{}: cannot write: {}", path.string(), ec.message()));
  }
}

}  // namespace

void write_gps_csv(std::ostream& out, const ParseResult& r) {
  out << "index,sram_address,mpu_address,t_s,valid_fix,lat_deg,lon_deg,speed_kmh,speed_knots,"
         "course_deg,altitude_m,pdop,hdop,vdop,satellites";
  for (std::size_t k = gps_first_text_field; k < gps_record_fields.size(); ++k) {
    out << ",raw_" << gps_record_fields[k].name;
  }
  out << ",flags,line,utc_epoch_s,fix_t_s,fix_t_sigma_s,fix_time_source\n";
  std::string line;
  for (const GpsRecord& g : r.gps.records) {
    line.clear();
    auto it = std::back_inserter(line);
    fmt::format_to(it, "{},{},", g.index, g.sram_address);
    if (g.mpu_address) fmt::format_to(it, "{}", *g.mpu_address);
    line.push_back(',');
    if (g.t_s) fmt::format_to(it, "{:.6f}", *g.t_s);
    fmt::format_to(it, ",{},", g.valid_fix ? 1 : 0);
    put_opt(line, g.lat_deg, "f9");
    line.push_back(',');
    put_opt(line, g.lon_deg, "f9");
    for (const auto* v : {&g.speed_kmh, &g.speed_knots, &g.course_deg, &g.altitude_m, &g.pdop,
                          &g.hdop, &g.vdop}) {
      line.push_back(',');
      put_opt(line, *v, nullptr);
    }
    line.push_back(',');
    if (g.satellites) fmt::format_to(it, "{}", *g.satellites);
    for (const std::string& t : g.text) {
      line.push_back(',');
      line += t;  // tokens cannot contain ',' or spaces (dump-format.md section 4)
    }
    fmt::format_to(it, ",{},{},", g.flags, g.line);
    // The decoded RMC UTC and the fix time the analyses use (docs/dump-format.md "GPS fix time").
    if (g.utc) fmt::format_to(it, "{:.3f}", g.utc->epoch_s());
    line.push_back(',');
    if (g.fix_t_s) fmt::format_to(it, "{:.6f},{:.6f}", *g.fix_t_s, g.fix_t_sigma_s);
    else line.push_back(',');
    fmt::format_to(it, ",{}\n", id(g.fix_time_source));
    out << line;
  }
}

std::string factory_json(const ParseResult& r) {
  return section_json(r, r.factory, "f").dump(2) + "\n";
}

std::string poweron_json(const ParseResult& r) {
  return section_json(r, r.poweron, "l").dump(2) + "\n";
}

std::string health_json(const ParseResult& r) {
  return section_json(r, r.health, "h").dump(2) + "\n";
}

std::string events_json(const ParseResult& r) {
  Json j = section_json(r, r.events.header, "e");
  Json records = Json::array();
  for (const EventRecord& e : r.events.records) {
    Json x = Json::object();
    x["slot"] = e.slot;
    x["event_number"] = e.number;
    x["trigger_source"] = e.trigger_source;
    x["lock_reason"] = e.lock_reason;
    x["locked"] = e.locked();
    x["delta_v_kmh"] = e.delta_v_kmh;
    x["peak_tilt_deg"] = e.peak_tilt_deg;
    x["accel_clipped_samples"] = e.clipped_samples;
    x["samples_written"] = e.samples_written;
    x["trigger_sample"] = e.trigger_sample;
    x["date"] = e.date;
    x["utc_time"] = e.utc_time;
    x["line"] = e.line;
    records.push_back(std::move(x));
  }
  j["records"] = std::move(records);
  return j.dump(2) + "\n";
}

std::string report_json(const ParseResult& r, const ReportOptions& options) {
  Json j = header_json(r, nullptr);
  j["input_bytes"] = r.input_bytes;
  j["is_dump"] = r.is_dump;
  j["version_line_seen"] = r.version_line_seen;
  j["end_marker_seen"] = r.end_marker_seen;
  j["strict"] = options.strict;
  j["strict_ok"] = r.error_count() == 0;
  Json counts = Json::object();
  counts["total_lines"] = r.counts.total_lines;
  counts["structural"] = r.counts.structural;
  counts["console"] = r.counts.console;
  counts["unknown"] = r.counts.unknown;
  for (const SectionId s : all_sections) {
    counts[std::string(1, section_letter(s))] = count_json(r.counts.of(s));
  }
  j["counts"] = std::move(counts);
  Json imu = Json::object();
  imu["header"] = named_json(r.imu.header);
  imu["sample_period_s"] = opt_json(r.imu.sample_period_s);
  imu["chronological"] = r.imu.chronological;
  imu["samples"] = r.imu.samples.size();
  imu["expected_samples"] = r.imu.expected_samples;
  imu["missing_samples"] = r.imu.missing_samples;
  imu["trigger_address"] = opt_json(r.imu.trigger_address);
  if (r.imu.trigger_sample) {
    const imu::ImuSample& t = r.imu.samples[*r.imu.trigger_sample];
    imu["trigger_sample"] = {{"row", *r.imu.trigger_sample}, {"index", t.index}, {"line", t.line}};
  } else {
    imu["trigger_sample"] = nullptr;
  }
  j["imu"] = std::move(imu);
  Json gps = Json::object();
  gps["header"] = named_json(r.gps.header);
  gps["chronological"] = r.gps.chronological;
  gps["records"] = r.gps.records.size();
  gps["expected_records"] = r.gps.expected_records;
  gps["missing_records"] = r.gps.missing_records;
  j["gps"] = std::move(gps);
  j["summary"] = {{"errors", r.error_count()}, {"warnings", r.warning_count()}};
  Json diags = Json::array();
  for (const Diagnostic& d : r.diagnostics) {
    Json e = Json::object();
    e["severity"] = std::string(to_string(d.severity));
    e["kind"] = std::string(to_string(d.kind));
    e["line"] = d.line;
    e["section"] = d.section;
    e["field"] = d.field;
    e["message"] = d.message;
    diags.push_back(std::move(e));
  }
  j["diagnostics"] = std::move(diags);
  // Messages may quote raw input bytes: replace invalid UTF-8 rather than throw.
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

void write_outputs(const std::filesystem::path& dir, const ParseResult& r,
                   const ReportOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw WriteError(fmt::format("{}: cannot create directory: {}", dir.string(), ec.message()));
  const auto text = [](std::string s) { return [s = std::move(s)](std::ostream& o) { o << s; }; };
  write_file(dir / "imu.csv", [&](std::ostream& o) { write_imu_csv(o, r); });
  write_file(dir / "gps.csv", [&](std::ostream& o) { write_gps_csv(o, r); });
  write_file(dir / "factory.json", text(factory_json(r)));
  write_file(dir / "poweron.json", text(poweron_json(r)));
  write_file(dir / "health.json", text(health_json(r)));
  write_file(dir / "events.json", text(events_json(r)));
  write_file(dir / "parse-report.json", text(report_json(r, options)));
}

}  // namespace bbx::parse
