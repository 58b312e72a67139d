#pragma once
// Internal to libs/sim: the strict JSON object reader behind scenario_json.hpp (typed getters,
// JSON-pointer paths in every error, unknown keys rejected), shared by the scenario reader files.
#include <array>
#include <cmath>
#include <limits>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <nlohmann/json.hpp>

#include <bbx/sim/scenario.hpp>

namespace bbx::sim::detail {

using nlohmann::json;

/// Strict reader of one JSON object: typed getters, JSON-pointer paths, unknown keys rejected.
class Reader {
 public:
  Reader(const json& j, std::string path, const std::string& source)
      : j_(j), path_(std::move(path)), source_(source) {
    if (!j_.is_object()) fail(path_, "must be an object");
  }
  [[noreturn]] void fail(const std::string& path, const std::string& why) const {
    throw ScenarioError(source_, path.empty() ? "/" : path, why);
  }
  [[nodiscard]] std::string at(const char* key) const { return path_ + "/" + key; }
  [[nodiscard]] const json* find(const char* key) {
    used_.insert(key);
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  void number(const char* key, double& out) {
    if (const json* v = find(key)) {
      if (!v->is_number()) fail(at(key), "must be a number");
      out = v->get<double>();
      if (!std::isfinite(out)) fail(at(key), "number out of range");
    }
  }
  void optional_number(const char* key, std::optional<double>& out) {
    if (const json* v = find(key)) {
      if (v->is_null()) {
        out.reset();
        return;
      }
      if (!v->is_number()) fail(at(key), "must be a number or null");
      out = v->get<double>();
      if (!std::isfinite(*out)) fail(at(key), "number out of range");
    }
  }
  void integer(const char* key, int& out) {
    if (const json* v = find(key)) {
      if (!v->is_number_integer()) fail(at(key), "must be an integer");
      const bool fits = v->is_number_unsigned()
                            ? v->get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                            : v->get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                                  v->get<std::int64_t>() <= std::numeric_limits<int>::max();
      if (!fits) fail(at(key), "integer out of range");
      out = v->get<int>();
    }
  }
  void unsigned64(const char* key, std::uint64_t& out) {
    if (const json* v = find(key)) {
      if (!v->is_number_unsigned() && !(v->is_number_integer() && v->get<std::int64_t>() >= 0)) {
        fail(at(key), "must be a non-negative integer");
      }
      out = v->get<std::uint64_t>();
    }
  }
  void boolean(const char* key, bool& out) {
    if (const json* v = find(key)) {
      if (!v->is_boolean()) fail(at(key), "must be true or false");
      out = v->get<bool>();
    }
  }
  void string(const char* key, std::string& out) {
    if (const json* v = find(key)) {
      if (!v->is_string()) fail(at(key), "must be a string");
      out = v->get<std::string>();
    }
  }
  void vector3(const char* key, Eigen::Vector3d& out) {
    if (const json* v = find(key)) out = to_vector3(*v, at(key));
  }
  [[nodiscard]] Eigen::Vector3d to_vector3(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 3) fail(path, "must be an array of 3 numbers");
    Eigen::Vector3d r;
    for (std::size_t i = 0; i < 3; ++i) {
      if (!v[i].is_number()) fail(path, "must be an array of 3 numbers");
      r(static_cast<Eigen::Index>(i)) = v[i].get<double>();
    }
    return r;
  }
  void matrix3(const char* key, Eigen::Matrix3d& out) {
    if (const json* v = find(key)) {
      if (!v->is_array() || v->size() != 3) fail(at(key), "must be 3 rows of 3 numbers");
      for (std::size_t i = 0; i < 3; ++i) {
        out.row(static_cast<Eigen::Index>(i)) =
            to_vector3((*v)[i], at(key) + "/" + std::to_string(i)).transpose();
      }
    }
  }
  void bytes3(const char* key, std::array<std::uint8_t, 3>& out) {
    if (const json* v = find(key)) {
      if (!v->is_array() || v->size() != 3) fail(at(key), "must be an array of 3 integers 0..255");
      for (std::size_t i = 0; i < 3; ++i) {
        if (!(*v)[i].is_number_integer() || (*v)[i].get<int>() < 0 || (*v)[i].get<int>() > 255) {
          fail(at(key), "must be an array of 3 integers 0..255");
        }
        out[i] = static_cast<std::uint8_t>((*v)[i].get<int>());
      }
    }
  }
  /// Call after reading: rejects keys nobody asked for (typos must not be silently ignored).
  void done() const {
    for (const auto& [k, v] : j_.items()) {
      if (used_.count(k) == 0) fail(path_ + "/" + k, "unknown key");
    }
  }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& source() const { return source_; }

 private:
  const json& j_;
  std::string path_;
  const std::string& source_;
  std::set<std::string> used_;
};

/// One motion segment object (docs/scenarios.md "Segments"); scenario_segments_json.cpp.
[[nodiscard]] Segment parse_segment(const json& j, const std::string& path,
                                    const std::string& source);

}  // namespace bbx::sim::detail
