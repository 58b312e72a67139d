// The first GPS-course heading carried back to the start (docs/nav.md "Initialisation").
// Without a magnetometer heading at the start the initial heading is a guess (60 deg sigma, or one
// course). The course alignment later resets the heading as process noise of its node
// (measurements.cpp), which the smoother holds too, so it cannot carry the aligned heading back
// across it: the samples before it kept the guess. A car parked facing 240 deg kept 301 deg with
// an 8.5 deg sigma until it reached 3 m/s, and on 16 straight braking drives with a Doppler-noisy
// receiver the heading NEES was 20 (tests/nav/drives_test.cpp, the noisy-course drives). Offline the
// whole record is known: one forward pass finds the alignment, x0's heading is turned by what the
// updates up to it corrected (a rotation about the vertical commutes with the body-frame
// integration) and takes the aligned sigma, and the heading counts as measured from the start.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "setup.hpp"

namespace bbx::nav::detail {
namespace {

double vehicle_heading_rad(const Eigen::Quaterniond& ned_from_body) {
  const Vec3 x = ned_from_body * Vec3::UnitX();
  return std::atan2(x.y(), x.x());
}

}  // namespace

void carry_back_course_heading(Setup& s, const NavParams& prm) {
  Prepared& p = s.prepared;
  if (p.x0_heading_from_magnetometer) return;
  const ForwardRun f = run_forward(p, prm);
  if (!f.first_course_alignment_node) return;
  // Every heading correction up to the alignment (the GPS velocity updates before it corrected
  // some already), each a turn about the vertical.
  double turn = 0.0;
  for (std::size_t k = 0; k <= *f.first_course_alignment_node; ++k)
    turn += std::remainder(vehicle_heading_rad(f.nodes[k].filtered.q) - vehicle_heading_rad(f.nodes[k].predicted.q),
                           2.0 * std::numbers::pi);
  const Node& n = f.nodes[*f.first_course_alignment_node];
  p.x0.q = (Eigen::AngleAxisd(turn, Vec3::UnitZ()) * p.x0.q).normalized();
  // The aligned heading's variance: the attitude covariance about the vertical (body frame).
  const Vec3 up_body = n.filtered.q.conjugate() * Vec3::UnitZ();
  const double old_var = p.x0_heading_sigma_rad * p.x0_heading_sigma_rad;
  const double var = std::min(old_var, up_body.dot(n.p_filt.unpack().block<3, 3>(ia, ia) * up_body));
  p.p0(ia + 2, ia + 2) += var - old_var;
  p.x0_heading_sigma_rad = std::sqrt(var);
  p.x0_heading_carried_back = true;
  std::erase(s.warnings, std::string(kUnknownInitialHeading));
  s.warnings.push_back(fmt::format(
      "no magnetometer heading at the start: the heading of the GPS course at {:.2f} s ({:.1f} deg sigma) is carried "
      "back to the start (the car turned only as the gyro says before it)",
      p.t_s[n.sample], p.x0_heading_sigma_rad * 180.0 / std::numbers::pi));
}

}  // namespace bbx::nav::detail
