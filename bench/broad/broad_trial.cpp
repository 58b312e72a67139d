#include "broad_trial.hpp"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <matio.h>

namespace bbx::bench {
namespace {

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};

template <typename T>
void copy_as_double(const void* data, std::size_t n, std::vector<double>& out) {
  const T* p = static_cast<const T*>(data);
  out.assign(p, p + n);
}

// Variable `name` as doubles (column-major), with its rows and columns.
std::vector<double> read_var(mat_t* mat, const std::string& file, const char* name,
                             std::size_t& rows, std::size_t& cols) {
  std::unique_ptr<matvar_t, VarFreer> var(Mat_VarRead(mat, name));
  if (!var) throw std::runtime_error(fmt::format("{}: variable {} missing", file, name));
  if (var->rank != 2 || var->isComplex || !var->data)
    throw std::runtime_error(fmt::format("{}: variable {} is not a real 2-D array", file, name));
  rows = var->dims[0];
  cols = var->dims[1];
  const std::size_t n = rows * cols;
  std::vector<double> out;
  switch (var->data_type) {
    case MAT_T_DOUBLE: copy_as_double<double>(var->data, n, out); break;
    case MAT_T_SINGLE: copy_as_double<float>(var->data, n, out); break;
    case MAT_T_UINT8: copy_as_double<std::uint8_t>(var->data, n, out); break;
    case MAT_T_INT8: copy_as_double<std::int8_t>(var->data, n, out); break;
    case MAT_T_INT32: copy_as_double<std::int32_t>(var->data, n, out); break;
    case MAT_T_UINT32: copy_as_double<std::uint32_t>(var->data, n, out); break;
    case MAT_T_INT16: copy_as_double<std::int16_t>(var->data, n, out); break;
    case MAT_T_UINT16: copy_as_double<std::uint16_t>(var->data, n, out); break;
    default:
      throw std::runtime_error(fmt::format("{}: variable {} has an unsupported type", file, name));
  }
  return out;
}

std::vector<double> read_shape(mat_t* mat, const std::string& file, const char* name,
                               std::size_t n, std::size_t cols) {
  std::size_t r = 0, c = 0;
  auto v = read_var(mat, file, name, r, c);
  if (r != n || c != cols)
    throw std::runtime_error(
        fmt::format("{}: {} is {} x {}, expected {} x {}", file, name, r, c, n, cols));
  return v;
}

std::vector<Eigen::Vector3d> triples(const std::vector<double>& v, std::size_t n) {
  std::vector<Eigen::Vector3d> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {v[i], v[i + n], v[i + 2 * n]};
  return out;
}

}  // namespace

BroadTrial read_broad_trial(const std::filesystem::path& mat_file) {
  const std::string file = mat_file.string();
  std::unique_ptr<mat_t, MatCloser> mat(Mat_Open(file.c_str(), MAT_ACC_RDONLY));
  if (!mat) throw std::runtime_error(fmt::format("{}: cannot open as a MATLAB file", file));
  BroadTrial t;
  t.name = mat_file.stem().string();
  std::size_t n = 0, cols = 0;
  const auto gyro = read_var(mat.get(), file, "imu_gyr", n, cols);
  if (cols != 3 || n == 0) throw std::runtime_error(fmt::format("{}: imu_gyr is not N x 3", file));
  t.gyro_rads = triples(gyro, n);
  t.accel_mps2 = triples(read_shape(mat.get(), file, "imu_acc", n, 3), n);
  t.mag_uT = triples(read_shape(mat.get(), file, "imu_mag", n, 3), n);
  const auto q = read_shape(mat.get(), file, "opt_quat", n, 4);
  t.enu_from_sensor.resize(n);
  for (std::size_t i = 0; i < n; ++i)  // file order w x y z
    t.enu_from_sensor[i] = Eigen::Quaterniond(q[i], q[i + n], q[i + 2 * n], q[i + 3 * n]);
  const auto mv = read_shape(mat.get(), file, "movement", n, 1);
  t.movement.resize(n);
  for (std::size_t i = 0; i < n; ++i) t.movement[i] = mv[i] != 0.0;
  t.sampling_rate_hz = read_shape(mat.get(), file, "sampling_rate", 1, 1)[0];
  if (!(t.sampling_rate_hz > 0.0))
    throw std::runtime_error(fmt::format("{}: sampling_rate {} is not positive", file, t.sampling_rate_hz));
  for (std::size_t i = 0; i < n; ++i)
    if (!t.gyro_rads[i].allFinite() || !t.accel_mps2[i].allFinite() || !t.mag_uT[i].allFinite())
      throw std::runtime_error(fmt::format("{}: non-finite IMU value at sample {}", file, i));
  return t;
}

std::vector<std::filesystem::path> list_broad_trials(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".mat") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace bbx::bench
