#include <bbx/parse/dump_writer.hpp>

#include <bbx/parse/crc16.hpp>

#include <charconv>
#include <stdexcept>

#include <fmt/format.h>

namespace bbx::parse {
namespace {

void append_int(std::string& out, std::int64_t v) {
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, res.ptr);
}

}  // namespace

DumpWriter::DumpWriter(std::string& out, DumpWriterOptions options)
    : out_(out), options_(options) {}

void DumpWriter::terminate() { out_.append(options_.crlf ? "\r\n" : "\n"); }

void DumpWriter::version_line(int version) {
  out_.append("#[bbx ");
  append_int(out_, version);
  out_.append("]#");
  terminate();
}

void DumpWriter::console_line(std::string_view text) {
  out_.append(text);
  terminate();
}

void DumpWriter::begin(SectionId section) {
  if (open_ != 0) throw std::logic_error("DumpWriter::begin: a section is already open");
  open_ = section_letter(section);
  records_ = 0;
  out_.append("#[");
  out_.push_back(open_);
  terminate();
}

void DumpWriter::record(std::string_view payload) {
  if (open_ == 0) throw std::logic_error("DumpWriter: record outside a section");
  const std::size_t start = out_.size();
  out_.append(payload);
  if (options_.checksums) {
    const std::uint16_t crc = crc16(std::string_view(out_).substr(start));
    static constexpr char hex[] = "0123456789ABCDEF";
    const char suffix[6] = {' ', '*', hex[(crc >> 12) & 0xF], hex[(crc >> 8) & 0xF],
                            hex[(crc >> 4) & 0xF], hex[crc & 0xF]};
    out_.append(suffix, sizeof suffix);
  }
  terminate();
  ++records_;
}

void DumpWriter::field(std::string_view name, std::int64_t value) {
  std::string p(name);
  p.push_back(' ');
  append_int(p, value);
  record(p);
}

void DumpWriter::field(std::string_view name, std::string_view text) {
  std::string p(name);
  p.push_back(' ');
  p.append(text.empty() ? std::string_view("-") : text);
  record(p);
}

void DumpWriter::imu_record(std::uint32_t index, std::uint32_t address,
                            const std::array<std::int16_t, 9>& raw) {
  std::string& p = scratch_;
  p.clear();
  append_int(p, index);
  p.push_back(' ');
  append_int(p, address);
  for (const std::int16_t v : raw) {
    p.push_back(' ');
    append_int(p, v);
  }
  record(p);
}

void DumpWriter::gps_record(std::uint32_t index, std::uint32_t address, std::int64_t mpu_address,
                            const std::array<std::string_view, gps_text_field_count>& text) {
  std::string p;
  append_int(p, index);
  p.push_back(' ');
  append_int(p, address);
  p.push_back(' ');
  append_int(p, mpu_address);
  for (const std::string_view t : text) {
    p.push_back(' ');
    p.append(t.empty() ? std::string_view("-") : t);
  }
  record(p);
}

void DumpWriter::end() {
  if (open_ == 0) throw std::logic_error("DumpWriter::end: no open section");
  const std::size_t start = out_.size();
  out_.push_back(open_);
  out_.append("]# ");
  append_int(out_, static_cast<std::int64_t>(records_));
  if (options_.checksums) {
    const std::uint16_t crc = crc16(std::string_view(out_).substr(start));
    out_.append(fmt::format(" *{:04X}", crc));
  }
  terminate();
  open_ = 0;
}

void DumpWriter::end_marker() {
  out_.append("#[end]#");
  terminate();
}

}  // namespace bbx::parse
