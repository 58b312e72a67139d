#include <bbx/fusion/fixed_format.hpp>

#include <array>
#include <cmath>
#include <cstdint>

namespace bbx::fusion {
namespace {

__extension__ typedef unsigned __int128 u128;  // GCC/Clang extension, exact 128-bit products

constexpr std::array<std::uint64_t, 16> pow10{1ULL,
                                              10ULL,
                                              100ULL,
                                              1000ULL,
                                              10000ULL,
                                              100000ULL,
                                              1000000ULL,
                                              10000000ULL,
                                              100000000ULL,
                                              1000000000ULL,
                                              10000000000ULL,
                                              100000000000ULL,
                                              1000000000000ULL,
                                              10000000000000ULL,
                                              100000000000000ULL,
                                              1000000000000000ULL};

void append_digits(fmt::memory_buffer& out, std::uint64_t v, int min_digits) {
  std::array<char, 24> tmp{};
  int n = 0;
  do {
    tmp[static_cast<std::size_t>(n++)] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  while (n < min_digits) tmp[static_cast<std::size_t>(n++)] = '0';
  while (n > 0) out.push_back(tmp[static_cast<std::size_t>(--n)]);
}

}  // namespace

void append_fixed(fmt::memory_buffer& out, double value, int decimals) {
  if (decimals < 0 || decimals > 15 || !std::isfinite(value) ||
      std::abs(value) >= 1e17 / static_cast<double>(pow10[static_cast<std::size_t>(decimals)])) {
    fmt::format_to(fmt::appender(out), "{:.{}f}", value, decimals);
    return;
  }
  const auto scale = pow10[static_cast<std::size_t>(decimals)];
  // |value| = m * 2^e exactly, m < 2^53; then value * 10^p = m * 10^p * 2^e, m * 10^p < 2^103.
  int exp = 0;
  const double fraction = std::frexp(std::abs(value), &exp);  // in [0.5, 1)
  const auto m = static_cast<std::uint64_t>(std::ldexp(fraction, 53));
  const int e = exp - 53;
  const u128 n = static_cast<u128>(m) * scale;
  std::uint64_t q = 0;
  if (e >= 0) {
    q = static_cast<std::uint64_t>(n << e);  // |value| >= 2^53 here only for decimals == 0
  } else if (-e <= 110) {
    const int s = -e;
    const u128 one = 1;
    const u128 rem = n & ((one << s) - 1);
    const u128 half = one << (s - 1);
    q = static_cast<std::uint64_t>(n >> s);
    if (rem > half || (rem == half && (q & 1U) != 0)) ++q;  // round half to even
  }  // else n < 2^103 <= half an output unit: rounds to 0
  if (std::signbit(value)) out.push_back('-');
  append_digits(out, q / scale, 1);
  if (decimals > 0) {
    out.push_back('.');
    append_digits(out, q % scale, decimals);
  }
}

}  // namespace bbx::fusion
