// The planner's number printer (json_number.h): exact integer arithmetic only, so the text does
// not depend on the C library (glibc natively, musl in the WebAssembly build).
//
// Shortest digits: Burger & Dybvig's free-format algorithm ("Printing floating-point numbers
// quickly and accurately", PLDI 1996) on exact big integers. The value v and the half-way points
// to its neighbours, v - m-/s and v + m+/s, are kept as integers r, m-, m+ over a common
// denominator s; digits are generated until the rest lies within the rounding interval, which
// includes its ends when v's significand is even (the reader rounds ties to even). Of the
// shortest candidates the nearest to v is kept. Notation as libstdc++ chooses it: fixed unless
// scientific is shorter (ties: fixed); a fixed integer with trailing zeros is printed exactly
// ("123456792", not "123456790"), as printf("%.0f") would.
#include "runtime/planner/json_number.h"

#include <cstdint>
#include <cstring>

namespace holostep::runtime::detail {
namespace {

// An unsigned integer of up to kWords 32-bit words (little-endian), enough for a double's
// integer part (2^1024) and for every quantity of the float algorithm (< 2^190).
struct Big {
  static constexpr int kWords = 36;
  std::uint32_t w[kWords] = {};
  int n = 0;  // words in use; w[n - 1] != 0 unless n == 0

  void set(std::uint64_t x) {
    n = 0;
    while (x != 0) {
      w[n++] = static_cast<std::uint32_t>(x);
      x >>= 32;
    }
  }
  void mul_small(std::uint32_t m) {
    std::uint64_t carry = 0;
    for (int i = 0; i < n; ++i) {
      const std::uint64_t p = static_cast<std::uint64_t>(w[i]) * m + carry;
      w[i] = static_cast<std::uint32_t>(p);
      carry = p >> 32;
    }
    if (carry != 0) w[n++] = static_cast<std::uint32_t>(carry);
  }
  void mul_pow10(int k) {
    static constexpr std::uint32_t kPow10[9] = {1,      10,      100,      1000,     10000,
                                                100000, 1000000, 10000000, 100000000};
    for (; k >= 9; k -= 9) mul_small(1000000000u);
    if (k > 0) mul_small(kPow10[k]);
  }
  void shl(int bits) {
    if (n == 0 || bits == 0) return;
    const int words = bits / 32;
    const int b = bits % 32;
    if (b == 0) {
      for (int i = n - 1; i >= 0; --i) w[i + words] = w[i];
      for (int i = 0; i < words; ++i) w[i] = 0;
      n += words;
      return;
    }
    {
      w[n + words] = 0;
      for (int i = n - 1; i >= 0; --i) {
        w[i + words + 1] |= w[i] >> (32 - b);
        w[i + words] = w[i] << b;
      }
    }
    for (int i = 0; i < words; ++i) w[i] = 0;
    n += words + 1;
    while (n > 0 && w[n - 1] == 0) --n;
  }
  void add(const Big& o) {
    const int m = n > o.n ? n : o.n;
    std::uint64_t carry = 0;
    for (int i = 0; i < m; ++i) {
      const std::uint64_t s =
          static_cast<std::uint64_t>(i < n ? w[i] : 0u) + (i < o.n ? o.w[i] : 0u) + carry;
      w[i] = static_cast<std::uint32_t>(s);
      carry = s >> 32;
    }
    n = m;
    if (carry != 0) w[n++] = static_cast<std::uint32_t>(carry);
  }
  void sub(const Big& o) {  // *this >= o
    std::int64_t borrow = 0;
    for (int i = 0; i < n; ++i) {
      std::int64_t d = static_cast<std::int64_t>(w[i]) - (i < o.n ? o.w[i] : 0u) - borrow;
      borrow = d < 0 ? 1 : 0;
      if (d < 0) d += std::int64_t{1} << 32;
      w[i] = static_cast<std::uint32_t>(d);
    }
    while (n > 0 && w[n - 1] == 0) --n;
  }
  std::uint32_t divmod_small(std::uint32_t d) {  // *this /= d; returns the remainder
    std::uint64_t rem = 0;
    for (int i = n - 1; i >= 0; --i) {
      const std::uint64_t cur = (rem << 32) | w[i];
      w[i] = static_cast<std::uint32_t>(cur / d);
      rem = cur % d;
    }
    while (n > 0 && w[n - 1] == 0) --n;
    return static_cast<std::uint32_t>(rem);
  }
};

int compare(const Big& a, const Big& b) {
  if (a.n != b.n) return a.n < b.n ? -1 : 1;
  for (int i = a.n - 1; i >= 0; --i) {
    if (a.w[i] != b.w[i]) return a.w[i] < b.w[i] ? -1 : 1;
  }
  return 0;
}

// a + b against c.
int compare_sum(const Big& a, const Big& b, const Big& c) {
  Big s = a;
  s.add(b);
  return compare(s, c);
}

// The same operations on one 128-bit integer: every quantity of the algorithm fits when v lies
// between about 1e-29 and 1e27, several times faster than Big.
__extension__ typedef unsigned __int128 U128;  // a GCC/Clang extension, on x86-64 and wasm32
struct Wide {
  U128 v = 0;
  void set(std::uint64_t x) { v = x; }
  void mul_small(std::uint32_t m) { v *= m; }
  void mul_pow10(int k) {
    for (; k > 0; --k) v *= 10u;
  }
  void shl(int bits) { v <<= bits; }
  void add(const Wide& o) { v += o.v; }
  void sub(const Wide& o) { v -= o.v; }
};
int compare(const Wide& a, const Wide& b) { return a.v < b.v ? -1 : (a.v > b.v ? 1 : 0); }
int compare_sum(const Wide& a, const Wide& b, const Wide& c) { return compare(Wide{a.v + b.v}, c); }

// And on one 64-bit integer, where a digit is one division: values between about 1e-9 and 1e11.
struct Narrow {
  std::uint64_t v = 0;
  void set(std::uint64_t x) { v = x; }
  void mul_small(std::uint32_t m) { v *= m; }
  void mul_pow10(int k) {
    for (; k > 0; --k) v *= 10u;
  }
  void shl(int bits) { v <<= bits; }
  void add(const Narrow& o) { v += o.v; }
  void sub(const Narrow& o) { v -= o.v; }
};
int compare(const Narrow& a, const Narrow& b) { return a.v < b.v ? -1 : (a.v > b.v ? 1 : 0); }
int compare_sum(const Narrow& a, const Narrow& b, const Narrow& c) {
  return compare(Narrow{a.v + b.v}, c);
}

// r = r mod s, returning r / s (0..9 here).
template <class Int>
int digit_of(Int& r, const Int& s) {
  int d = 0;
  while (compare(r, s) >= 0) {
    r.sub(s);
    ++d;
  }
  return d;
}
template <>
int digit_of<Narrow>(Narrow& r, const Narrow& s) {
  const auto d = static_cast<int>(r.v / s.v);
  r.v %= s.v;
  return d;
}

// A lower bound of log10(f * 2^e) rounded up: never above the k sought, at most two below.
int estimate_k(std::uint64_t f, int e) {
  int bits = 0;
  for (std::uint64_t x = f; x != 0; x >>= 1) ++bits;
  const double log10_low = (e + bits - 1) * 0.30102999566398119521 - 1e-9;
  int k = static_cast<int>(log10_low);
  if (static_cast<double>(k) < log10_low) ++k;  // ceil
  return k;
}

// The shortest digits of f * 2^e (f > 0) that read back as it, and k with value = 0.digits *
// 10^k. `lower_closer`: the neighbour below is half as far as the one above (f is a power of two
// above the smallest normal exponent). `Int` holds every quantity (Big always; Wide when
// fits_wide says so).
template <class Int>
int shortest_digits(std::uint64_t f, int e, bool lower_closer, int k, char* digits, int* k_out) {
  const bool even = (f & 1u) == 0;
  Int r, s, m_plus, m_minus;
  // v = r / s; the interval is (r - m_minus, r + m_plus) / s.
  const int up = lower_closer ? 1 : 0;
  if (e >= 0) {
    r.set(f);
    r.shl(e + 1 + up);
    s.set(2u << up);
    m_plus.set(1);
    m_plus.shl(e + up);
    m_minus.set(1);
    m_minus.shl(e);
  } else {
    r.set(f);
    r.shl(1 + up);
    s.set(1);
    s.shl(1 + up - e);
    m_plus.set(1u << up);
    m_minus.set(1);
  }
  if (k >= 0) {
    s.mul_pow10(k);
  } else {
    r.mul_pow10(-k);
    m_plus.mul_pow10(-k);
    m_minus.mul_pow10(-k);
  }
  for (;;) {  // k is the least with v + m+ below 10^k (not reaching it when the end is included)
    const int c = compare_sum(r, m_plus, s);
    if (even ? c < 0 : c <= 0) break;
    s.mul_small(10);
    ++k;
  }
  int count = 0;
  for (;;) {
    r.mul_small(10);
    m_plus.mul_small(10);
    m_minus.mul_small(10);
    int d = digit_of(r, s);
    const int c_low = compare(r, m_minus);
    const int c_high = compare_sum(r, m_plus, s);
    const bool low_ok = even ? c_low <= 0 : c_low < 0;     // stopping at d stays inside
    const bool high_ok = even ? c_high >= 0 : c_high > 0;  // d + 1 is inside
    if (!low_ok && !high_ok) {
      digits[count++] = static_cast<char>('0' + d);
      continue;
    }
    if (low_ok && high_ok) {  // both inside: the nearer, ties to an even digit
      Int twice = r;
      twice.shl(1);
      const int c = compare(twice, s);
      if (c > 0 || (c == 0 && (d & 1) != 0)) ++d;
    } else if (high_ok) {
      ++d;
    }
    // d + 1 never reaches 10: the step before (or the choice of k) would have stopped.
    digits[count++] = static_cast<char>('0' + d);
    break;
  }
  *k_out = k;
  return count;
}

int write_uint(std::uint64_t v, char* out) {
  char tmp[24];
  int n = 0;
  do {
    tmp[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  for (int i = 0; i < n; ++i) out[i] = tmp[n - 1 - i];
  return n;
}

int write_special(bool negative, const char* what, char* out) {
  int n = 0;
  if (negative) out[n++] = '-';
  for (const char* p = what; *p != '\0'; ++p) out[n++] = *p;
  return n;
}

}  // namespace

int shortest_float_chars(float v, char (&buf)[kShortestFloatCharsMax]) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  const bool negative = (bits >> 31) != 0;
  const std::uint32_t biased = (bits >> 23) & 0xffu;
  const std::uint32_t fraction = bits & 0x7fffffu;
  if (biased == 0xffu)
    return write_special(negative && fraction == 0, fraction == 0 ? "inf" : "nan", buf);
  char* out = buf;
  if (negative) *out++ = '-';
  if (biased == 0 && fraction == 0) {
    *out++ = '0';
    return static_cast<int>(out - buf);
  }
  // v = f * 2^e
  const std::uint64_t f = biased == 0 ? fraction : (fraction | 0x800000u);
  const int e = biased == 0 ? -149 : static_cast<int>(biased) - 150;
  const bool lower_closer = fraction == 0 && biased > 1;
  char digits[12];
  int k = estimate_k(f, e);
  // The denominator s is the largest quantity (r, m+ and m- stay below it, 10 r below 10 s): at
  // most 2 + max(-e, 0) bits times 10^(k + 2), with 4 bits per decimal digit.
  const int s_bits = 2 + (e < 0 ? -e : 0) + (k + 2 > 0 ? 4 * (k + 2) : 0);
  int n = 0;
  if (s_bits <= 58) {
    n = shortest_digits<Narrow>(f, e, lower_closer, k, digits, &k);
  } else if (s_bits <= 120) {
    n = shortest_digits<Wide>(f, e, lower_closer, k, digits, &k);
  } else {
    n = shortest_digits<Big>(f, e, lower_closer, k, digits, &k);
  }

  const int exp10 = k - n;  // value = digits * 10^exp10
  const int sci_exp = k - 1;
  const int abs_sci = sci_exp < 0 ? -sci_exp : sci_exp;
  const int fixed_len = exp10 >= 0 ? n + exp10 : (k > 0 ? n + 1 : 2 - k + n);
  const int sci_len = n + (n > 1 ? 1 : 0) + 2 + (abs_sci >= 100 ? 3 : 2);
  if (fixed_len <= sci_len) {
    if (exp10 > 0) {  // an integer with zeros after its shortest digits: printed exactly
      const std::uint64_t whole = e >= 0 ? (f << e) : (f >> -e);
      out += write_uint(whole, out);
    } else if (exp10 == 0) {
      std::memcpy(out, digits, static_cast<std::size_t>(n));
      out += n;
    } else if (k > 0) {
      std::memcpy(out, digits, static_cast<std::size_t>(k));
      out += k;
      *out++ = '.';
      std::memcpy(out, digits + k, static_cast<std::size_t>(n - k));
      out += n - k;
    } else {
      *out++ = '0';
      *out++ = '.';
      for (int i = 0; i < -k; ++i) *out++ = '0';
      std::memcpy(out, digits, static_cast<std::size_t>(n));
      out += n;
    }
  } else {
    *out++ = digits[0];
    if (n > 1) {
      *out++ = '.';
      std::memcpy(out, digits + 1, static_cast<std::size_t>(n - 1));
      out += n - 1;
    }
    *out++ = 'e';
    *out++ = sci_exp < 0 ? '-' : '+';
    if (abs_sci < 10) *out++ = '0';
    out += write_uint(static_cast<std::uint64_t>(abs_sci), out);
  }
  return static_cast<int>(out - buf);
}

int fixed3_chars(double v, char (&buf)[kFixed3CharsMax]) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  char* out = buf;
  if ((bits >> 63) != 0) *out++ = '-';
  const int biased = static_cast<int>((bits >> 52) & 0x7ffu);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  const std::uint64_t m = biased == 0 ? fraction : (fraction | (std::uint64_t{1} << 52));
  const int e = biased == 0 ? -1074 : biased - 1075;  // |v| = m * 2^e
  if (e >= 0) {                                       // an integer: its exact digits, then ".000"
    Big whole;
    whole.set(m);
    whole.shl(e);
    std::uint32_t chunks[40];  // base 10^9, least significant first
    int count = 0;
    do {
      chunks[count++] = whole.divmod_small(1000000000u);
    } while (whole.n != 0);
    out += write_uint(chunks[count - 1], out);
    for (int i = count - 2; i >= 0; --i) {
      char tmp[12];
      const int len = write_uint(chunks[i], tmp);
      for (int z = len; z < 9; ++z) *out++ = '0';
      std::memcpy(out, tmp, static_cast<std::size_t>(len));
      out += len;
    }
    for (const char c : {'.', '0', '0', '0'}) *out++ = c;
    return static_cast<int>(out - buf);
  }
  // |v| * 1000 = m * 1000 / 2^-e, with m * 1000 < 2^63: rounded to an integer, ties to even.
  const std::uint64_t scaled = m * 1000u;
  const int shift = -e;
  std::uint64_t q = 0;
  if (shift < 64) {
    q = scaled >> shift;
    const std::uint64_t rest = scaled & ((std::uint64_t{1} << shift) - 1);
    const std::uint64_t half = std::uint64_t{1} << (shift - 1);
    if (rest > half || (rest == half && (q & 1u) != 0)) ++q;
  }  // else below 2^63 / 2^64: under half a thousandth, 0
  out += write_uint(q / 1000, out);
  const auto frac = static_cast<unsigned>(q % 1000);
  *out++ = '.';
  *out++ = static_cast<char>('0' + frac / 100);
  *out++ = static_cast<char>('0' + frac / 10 % 10);
  *out++ = static_cast<char>('0' + frac % 10);
  return static_cast<int>(out - buf);
}

}  // namespace holostep::runtime::detail
