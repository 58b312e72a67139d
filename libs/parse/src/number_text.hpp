#pragma once
// Internal seam for the imu.csv writer's speed trick: number text identical to fmt's `{:.9g}` and
// `{:.6f}` (the plain formatters, the reference), produced without formatting every value.
// - G9Cache: per column, the `{:.9g}` text of the last double seen for each int16 raw count.
//   Decoded SI values are a function of the raw count, so after the first rows nearly every value
//   is a cache hit (one compare + copy); a value that differs from the cached one (other scale,
//   calibrated data) is formatted by fmt and cached. Exact by construction.
// - put_fixed6: t_s = n * 1e-6 for an integer n (the time base is whole microseconds); printed
//   from n when the double is exactly the one nearest n / 1e6, else by fmt.
// Measured gain: bench/README.md. Tests: tests/parse/imu_csv_test.cpp (against fmt).
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <memory>
#include <string>

#include <fmt/format.h>

namespace bbx::parse::detail {

inline void put_g9_plain(std::string& out, double v) {
  fmt::format_to(std::back_inserter(out), "{:.9g}", v);
}
inline void put_fixed6_plain(std::string& out, double v) {
  fmt::format_to(std::back_inserter(out), "{:.6f}", v);
}

class G9Cache {
 public:
  void put(std::string& out, std::int16_t raw, double v) {
    if (!slots_) slots_ = std::make_unique<Slot[]>(65536);
    Slot& s = slots_[static_cast<std::uint16_t>(raw)];
    if (s.len == 0 || std::memcmp(&s.value, &v, sizeof v) != 0) {
      const auto r = fmt::format_to_n(s.text, sizeof s.text, "{:.9g}", v);
      if (r.size > sizeof s.text) {  // cannot happen for {:.9g}; stay exact regardless
        s.len = 0;
        put_g9_plain(out, v);
        return;
      }
      s.value = v;
      s.len = static_cast<std::uint8_t>(r.size);
    }
    out.append(s.text, s.len);
  }

 private:
  struct Slot {
    double value = 0.0;
    char text[23] = {};
    std::uint8_t len = 0;  ///< 0 = empty
  };
  std::unique_ptr<Slot[]> slots_;
};

inline void put_fixed6(std::string& out, double v) {
  if (std::isfinite(v) && std::fabs(v) < 1e9 && !(v == 0.0 && std::signbit(v))) {
    const auto n = static_cast<std::int64_t>(std::llround(v * 1e6));
    if (static_cast<double>(n) / 1e6 == v) {
      // v is the double nearest n / 1e6, and |v - n/1e6| < 0.5e-6: {:.6f} prints n / 1e6.
      const std::uint64_t a = n < 0 ? static_cast<std::uint64_t>(-n) : static_cast<std::uint64_t>(n);
      if (n < 0) out.push_back('-');
      char buf[24];
      const auto r = std::to_chars(buf, buf + sizeof buf, a / 1000000u);
      out.append(buf, r.ptr);
      out.push_back('.');
      std::uint64_t frac = a % 1000000u;
      char f[6];
      for (int i = 5; i >= 0; --i) {
        f[i] = static_cast<char>('0' + frac % 10u);
        frac /= 10u;
      }
      out.append(f, 6);
      return;
    }
  }
  put_fixed6_plain(out, v);
}

template <class Int>
inline void put_int(std::string& out, Int v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace bbx::parse::detail
