// Checks between sections: the power-on record l against the m header (docs/dump-format.md 5.2).
// Disagreements are warnings: the m header is what the samples were recorded with.
#include <fmt/format.h>

#include "section_logs.hpp"

namespace bbx::parse::detail {

void cross_checks(ParseResult& r, Diags& diags) {
  const NamedRecord& l = r.poweron;
  const NamedRecord& m = r.imu.header;
  if (!l.present || !m.present) return;
  const auto check = [&](std::string_view lname, std::string_view mname) {
    const auto a = l.integer(lname);
    const auto b = m.integer(mname);
    if (a && b && *a != *b) {
      diags.add(Severity::warning, DiagKind::cross_check, l.find(lname)->line, SectionId::l,
                std::string(lname), fmt::format("l {} = {} but m header {} = {}", lname, *a, mname, *b));
    }
  };
  check("last_mpu_address", "last_address");
  if (l.yes_no("crashed") == true) check("trigger_mpu_address", "trigger_address");
  check("op_accel_fs_code", "accel_fs_code");
  check("op_gyro_fs_code", "gyro_fs_code");
  check("op_smplrt_div", "smplrt_div");
}

}  // namespace bbx::parse::detail
