#include <bbx/calib/dump_inputs.hpp>

#include <bbx/imu/scales.hpp>
#include <bbx/imu/units.hpp>

namespace bbx::calib {

namespace {

// Reads named integer fields; records the names of missing ones.
struct Reader {
  const parse::NamedRecord& rec;
  std::vector<std::string>& missing;
  std::optional<double> get(const char* name) {
    const auto v = rec.integer(name);
    if (!v) {
      missing.emplace_back(name);
      return std::nullopt;
    }
    return static_cast<double>(*v);
  }
  template <std::size_t N>
  std::optional<std::array<double, N>> all(const std::array<const char*, N>& names) {
    std::array<double, N> out{};
    bool ok = true;
    for (std::size_t i = 0; i < N; ++i) {
      const auto v = get(names[i]);
      ok = ok && v.has_value();
      if (v) out[i] = *v;
    }
    if (!ok) return std::nullopt;
    return out;
  }
};

}  // namespace

FactoryInputs factory_inputs(const parse::NamedRecord& f) {
  FactoryInputs in;
  if (!f.present) {
    in.missing.emplace_back("#[f f]# section");
    return in;
  }
  Reader r{f, in.missing};
  const auto fs = r.all<2>({"accel_fs_code", "gyro_fs_code"});
  if (fs) {
    in.accel_fs_code = static_cast<int>((*fs)[0]);
    in.gyro_fs_code = static_cast<int>((*fs)[1]);
  }
  const auto asa = r.all<3>({"asa_x", "asa_y", "asa_z"});
  if (asa) {
    for (std::size_t k = 0; k < 3; ++k) in.asa[k] = static_cast<std::uint8_t>((*asa)[k]);
  }

  const auto off = r.all<6>({"st_off_ax_raw", "st_off_ay_raw", "st_off_az_raw", "st_off_gx_raw",
                             "st_off_gy_raw", "st_off_gz_raw"});
  const auto on = r.all<6>({"st_on_ax_raw", "st_on_ay_raw", "st_on_az_raw", "st_on_gx_raw",
                            "st_on_gy_raw", "st_on_gz_raw"});
  const auto code = r.all<6>({"st_code_ax", "st_code_ay", "st_code_az", "st_code_gx", "st_code_gy",
                              "st_code_gz"});
  if (off && on && code) {
    ImuSelfTestInput st;
    st.off_mean_raw = *off;
    st.on_mean_raw = *on;
    for (std::size_t i = 0; i < 6; ++i) st.st_code[i] = static_cast<std::uint8_t>((*code)[i]);
    in.imu_self_test = st;  // the procedure runs at +-2 g / +-250 dps (codes 0)
  }
  const auto sth = r.all<3>({"mag_st_hx_raw", "mag_st_hy_raw", "mag_st_hz_raw"});
  if (sth) in.mag_self_test = MagSelfTestInput{*sth, 16};

  const auto six = r.all<6>({"six_x_up_raw", "six_x_down_raw", "six_y_up_raw", "six_y_down_raw",
                             "six_z_up_raw", "six_z_down_raw"});
  if (six && fs) {
    const auto lsb = imu::accel_lsb_per_g(in.accel_fs_code);
    if (lsb) {
      const double k = imu::standard_gravity_mps2 / *lsb;
      SixPointReadings s;
      s.cross_axes_known = false;
      s.x_up.x() = (*six)[0] * k;
      s.x_down.x() = (*six)[1] * k;
      s.y_up.y() = (*six)[2] * k;
      s.y_down.y() = (*six)[3] * k;
      s.z_up.z() = (*six)[4] * k;
      s.z_down.z() = (*six)[5] * k;
      in.six_point_mps2 = s;
    }
  }
  const auto mm = r.all<6>({"mag_min_hx_raw", "mag_max_hx_raw", "mag_min_hy_raw", "mag_max_hy_raw",
                            "mag_min_hz_raw", "mag_max_hz_raw"});
  if (mm && asa) {
    MinMax m;
    for (int k = 0; k < 3; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      const double scale = imu::mag_asa_factor(in.asa[ku]) * *imu::mag_uT_per_lsb(16);
      m.min_uT[k] = (*mm)[2 * ku] * scale;
      m.max_uT[k] = (*mm)[2 * ku + 1] * scale;
    }
    in.mag_min_max_uT = m;
  }
  const auto avg = r.all<6>({"mean_ax_raw", "mean_ay_raw", "mean_az_raw", "mean_gx_raw",
                             "mean_gy_raw", "mean_gz_raw"});
  if (avg && fs) {
    in.averages = StaticAverages{{(*avg)[0], (*avg)[1], (*avg)[2]},
                                 {(*avg)[3], (*avg)[4], (*avg)[5]},
                                 in.accel_fs_code,
                                 in.gyro_fs_code};
  }
  return in;
}

std::optional<StaticAverages> poweron_averages(const parse::NamedRecord& l,
                                               std::vector<std::string>* missing) {
  std::vector<std::string> local;
  std::vector<std::string>& m = missing ? *missing : local;
  if (!l.present) {
    m.emplace_back("#[l l]# section");
    return std::nullopt;
  }
  Reader r{l, m};
  const auto v = r.all<8>({"cal_mean_ax_raw", "cal_mean_ay_raw", "cal_mean_az_raw", "cal_mean_gx_raw",
                           "cal_mean_gy_raw", "cal_mean_gz_raw", "cal_accel_fs_code",
                           "cal_gyro_fs_code"});
  if (!v) return std::nullopt;
  return StaticAverages{{(*v)[0], (*v)[1], (*v)[2]},
                        {(*v)[3], (*v)[4], (*v)[5]},
                        static_cast<int>((*v)[6]),
                        static_cast<int>((*v)[7])};
}

}  // namespace bbx::calib
