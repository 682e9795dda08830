#pragma once
// Internal: the two numeric kernels of the BVH hot loop. Profiling the reader on the CMU BVH
// corpus showed glibc's sincos and fast_float's general parser at about 30 % of the time each;
// these specialisations keep full double accuracy for the inputs motion files hold.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define STEPGRAPH_HAVE_AVX2_KERNEL 1
#endif

#include "TextScan.h"

namespace stepgraph::io::detail {

constexpr bool kLittleEndian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

/// The leading decimal digits of the 8 bytes at p (the first byte is the most significant
/// digit): returns how many there are (0-8) and sets `value` to the number they spell. Eight
/// bytes at a time, without a branch per character (the whole and fraction parts of motion
/// numbers vary in length from one value to the next, so a loop per character mispredicts its
/// exit on about every number).
inline int leadingDigits(const char* p, uint64_t& value) {
  uint64_t word;
  std::memcpy(&word, p, sizeof word);
  if constexpr (!kLittleEndian) word = __builtin_bswap64(word);
  const uint64_t x = word ^ 0x3030303030303030ULL;  // a digit byte becomes its value, 0-9
  // A byte is not a digit when it is 10 or more now: adding 0x76 then sets its high bit (or it
  // was set already). A carry out of a byte only reaches the bytes after it, past the first
  // non-digit, which is all that is used.
  const uint64_t nonDigit = (x | (x + 0x7676767676767676ULL)) & 0x8080808080808080ULL;
  const int count = nonDigit == 0 ? 8 : __builtin_ctzll(nonDigit) >> 3;
  if (count == 0) {
    value = 0;
    return 0;
  }
  // The digits moved to the last bytes, zeros (leading zero digits) before them; then pairs,
  // fours and the eight combined by multiplications (two digits per byte, four per 16 bits...).
  uint64_t v = x << (64 - 8 * count);
  v = v * 10 + (v >> 8);
  v = (((v & 0x000000FF000000FFULL) * (100 + (1000000ULL << 32))) +
       (((v >> 16) & 0x000000FF000000FFULL) * (1 + (10000ULL << 32)))) >>
      32;
  value = static_cast<uint32_t>(v);
  return count;
}

/// The blank-separated tokens of one line, from p (at a token or a blank) to the line's end
/// ('\n', '\r' or `end`): the start and end of the first `maxTokens` tokens go to starts and
/// ends; returns how many tokens the line has (all of them, also past maxTokens) and sets eol.
/// Sixteen bytes are classified at a time and the token boundaries taken from the bit masks, so
/// that where each number starts is known before any is read: the numbers of a line are then
/// independent, and converting one need not wait for the end of the one before (a scan that
/// finds each number's end by reading it makes every number wait on the last).
inline int lineTokens(const char* p, const char* end, int maxTokens, const char** starts,
                      const char** ends, const char*& eol) {
  int count = 0, ended = 0;
  bool inToken = false;
  for (const char* base = p;; base += 16) {
    uint32_t separator = 0, lineEnd = 0;
#if defined(__SSE2__)
    if (end - base >= 16) {
      const __m128i bytes = _mm_loadu_si128(reinterpret_cast<const __m128i*>(base));
      // Blanks and line ends: ' ', and '\t' '\n' '\v' '\f' '\r' (9-13).
      const __m128i fromTab = _mm_sub_epi8(bytes, _mm_set1_epi8(9));
      const __m128i control = _mm_cmpeq_epi8(_mm_min_epu8(fromTab, _mm_set1_epi8(4)), fromTab);
      separator = static_cast<uint32_t>(
          _mm_movemask_epi8(_mm_or_si128(control, _mm_cmpeq_epi8(bytes, _mm_set1_epi8(' ')))));
      lineEnd = static_cast<uint32_t>(_mm_movemask_epi8(_mm_or_si128(
          _mm_cmpeq_epi8(bytes, _mm_set1_epi8('\n')), _mm_cmpeq_epi8(bytes, _mm_set1_epi8('\r')))));
    } else
#endif
    {
      const int width = static_cast<int>(std::min<std::ptrdiff_t>(end - base, 16));
      for (int i = 0; i < width; ++i) {
        if (isSpace(base[i])) separator |= 1u << i;
        if (isEol(base[i])) lineEnd |= 1u << i;
      }
      lineEnd |= 0xFFFFu << width & 0xFFFFu;  // the text's end ends the line
    }
    int stop = 16;
    if (lineEnd != 0) {
      stop = __builtin_ctz(lineEnd);
      separator |= 0xFFFFu << stop & 0xFFFFu;  // nothing after the line end counts
    }
    const uint32_t previousIsSeparator = ((separator << 1) | (inToken ? 0u : 1u)) & 0xFFFFu;
    uint32_t tokenStarts = ~separator & previousIsSeparator & 0xFFFFu;
    uint32_t tokenEnds = separator & ~previousIsSeparator & 0xFFFFu;
    for (; tokenStarts != 0; tokenStarts &= tokenStarts - 1, ++count) {
      if (count < maxTokens) starts[count] = base + __builtin_ctz(tokenStarts);
    }
    for (; tokenEnds != 0; tokenEnds &= tokenEnds - 1, ++ended) {
      if (ended < maxTokens) ends[ended] = base + __builtin_ctz(tokenEnds);
    }
    if (lineEnd != 0) {
      eol = base + stop;
      return count;
    }
    inToken = (separator & 0x8000u) == 0;
  }
}

/// The correctly rounded double of mantissa / 10^fraction (both exact doubles: mantissa below
/// 10^15, fraction at most 15), the sign applied.
inline double decimalValue(uint64_t mantissa, int fraction, bool negative) {
  static constexpr double kPow10[16] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  double value = static_cast<double>(mantissa);
  if (fraction > 0) value /= kPow10[fraction];
  return negative ? -value : value;
}

/// Decimal numbers without exponent and with at most 15 significant digits ("-0.3071",
/// "17.6356", "0") are converted exactly like strtod (a 15-digit mantissa and 10^k, k <= 15,
/// are exact doubles, so one correctly rounded division gives the correctly rounded result);
/// anything else (exponents, long mantissas, nan/inf, a leading '+') goes to scanDouble.
/// Where 17 bytes follow the sign, the whole and fraction parts are read 8 bytes at a time
/// (leadingDigits): the same mantissa and digit count, so the same value, as the loop below.
inline const char* scanDecimal(const char* p, const char* end, double& out) {
  static constexpr uint64_t kPow10Int[8] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000};
  const char* q = p;
  const bool negative = q < end && *q == '-';
  if (negative) ++q;
  if (end - q >= 17) {  // 8 bytes of whole part, the point, 8 of fraction: all readable
    uint64_t whole = 0, fractionValue = 0;
    const int wholeDigits = leadingDigits(q, whole);
    if (wholeDigits < 8) {
      const char* r = q + wholeDigits;
      int fraction = 0;
      if (*r == '.') {
        fraction = leadingDigits(r + 1, fractionValue);
        r += 1 + fraction;
      }
      if (fraction < 8) {
        // r < end: at most q + 16.
        if (wholeDigits + fraction == 0 || *r == 'e' || *r == 'E') return scanDouble(p, end, out);
        out = decimalValue(whole * kPow10Int[fraction] + fractionValue, fraction, negative);
        return r;
      }
    }
  }
  uint64_t mantissa = 0;
  int digits = 0;
  while (q < end && static_cast<unsigned>(*q - '0') < 10u) {
    mantissa = mantissa * 10 + static_cast<unsigned>(*q - '0');
    ++q;
    ++digits;
  }
  int fraction = 0;
  if (q < end && *q == '.') {
    ++q;
    while (q < end && static_cast<unsigned>(*q - '0') < 10u) {
      mantissa = mantissa * 10 + static_cast<unsigned>(*q - '0');
      ++q;
      ++fraction;
    }
  }
  digits += fraction;
  if (digits == 0 || digits > 15 || (q < end && (*q == 'e' || *q == 'E'))) {
    return scanDouble(p, end, out);
  }
  out = decimalValue(mantissa, fraction, negative);
  return q;
}

/// The minimax polynomials of sin(r) and cos(r) on [-pi/4, pi/4] (Cephes), with z = r * r:
/// sin r = r + r z (s0 + z (s1 + ... + z s5)), cos r = 1 - z / 2 + z^2 (c0 + z (c1 + ... + z c5)).
/// One table for the scalar and the batched sin/cos below, which evaluate them with the same
/// operations in the same order (Horner, innermost first), so all give the same bits.
constexpr double kSinPolynomial[6] = {-1.66666666666666307295e-1, 8.33333333332211858878e-3,
                                      -1.98412698295895385996e-4, 2.75573136213857245213e-6,
                                      -2.50507477628578072866e-8, 1.58962301576546568060e-10};
constexpr double kCosPolynomial[6] = {4.16666666666665929218e-2, -1.38888888888730564116e-3,
                                      2.48015872888517045348e-5, -2.75573141792967388112e-7,
                                      2.08757008419747316778e-9, -1.13585365213876817300e-11};

inline double sinKernel(double r, double z) {
  double p = z * kSinPolynomial[5];
  for (int i = 4; i >= 1; --i) p = z * (kSinPolynomial[i] + p);
  return r + r * z * (kSinPolynomial[0] + p);
}
inline double cosKernel(double z) {
  double p = z * kCosPolynomial[5];
  for (int i = 4; i >= 1; --i) p = z * (kCosPolynomial[i] + p);
  return 1.0 - 0.5 * z + z * z * (kCosPolynomial[0] + p);
}

/// The argument reduction of every sin/cos below (Cody-Waite with fdlibm's split of pi/2).
namespace sincos {
constexpr double kHalfDegToRad = 0.5 * 0.017453292519943295;
constexpr double kLimitRad = 1e5;
constexpr double kShift = 0x1.8p52;  // adding it rounds to an integer kept in the low bits
constexpr double kTwoOverPi = 0.63661977236758134308;
constexpr double kPiOver2Hi = 1.57079632673412561417e+00;  // fdlibm pio2_1
constexpr double kPiOver2Lo = 6.07710050650619224932e-11;  // fdlibm pio2_1t
}  // namespace sincos

/// sin and cos of x (radians), within about one ulp of std::sin/std::cos for |x| < 1e5
/// (Cody-Waite reduction to [-pi/4, pi/4], Cephes minimax polynomials); larger arguments use
/// the library.
inline void sinCos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  using sincos::kTwoOverPi, sincos::kPiOver2Hi, sincos::kPiOver2Lo;
  // Round to nearest by truncation (nearbyint is a libm call without SSE4.1).
  const double t = x * kTwoOverPi;
  const auto ki = static_cast<int64_t>(t + (t >= 0.0 ? 0.5 : -0.5));
  const double k = static_cast<double>(ki);
  const double r = (x - k * kPiOver2Hi) - k * kPiOver2Lo;
  const double z = r * r;
  const double sr = sinKernel(r, z);
  const double cr = cosKernel(z);
  switch (ki & 3) {
    case 0:
      s = sr;
      c = cr;
      break;
    case 1:
      s = cr;
      c = -sr;
      break;
    case 2:
      s = -sr;
      c = -cr;
      break;
    default:
      s = -cr;
      c = sr;
      break;
  }
}

/// One angle of sinCosHalfDegrees (the odd one left after the pairs, or every one without SSE2).
inline void sinCosHalfDegree(double deg, double& S, double& C) {
  using namespace sincos;
  const double x0 = deg * kHalfDegToRad;
  const double x1 = x0 < kLimitRad ? x0 : kLimitRad;  // minsd/maxsd, no branch
  const double x = x1 > -kLimitRad ? x1 : -kLimitRad;
  const double shifted = x * kTwoOverPi + kShift;
  uint64_t quadrant;
  std::memcpy(&quadrant, &shifted, sizeof quadrant);
  const double k = shifted - kShift;
  const double r = (x - k * kPiOver2Hi) - k * kPiOver2Lo;
  const double z = r * r;
  const double sr = sinKernel(r, z);
  const double cr = cosKernel(z);
  uint64_t sinBits, cosBits;
  std::memcpy(&sinBits, &sr, sizeof sinBits);
  std::memcpy(&cosBits, &cr, sizeof cosBits);
  // Quadrant k mod 4: 0 (s, c), 1 (c, -s), 2 (-s, -c), 3 (-c, s).
  const uint64_t swap = 0 - (quadrant & 1);
  uint64_t outSin = (sinBits & ~swap) | (cosBits & swap);
  uint64_t outCos = (cosBits & ~swap) | (sinBits & swap);
  outSin ^= (quadrant & 2) << 62;
  outCos ^= ((quadrant + 1) & 2) << 62;
  std::memcpy(&S, &outSin, sizeof outSin);
  std::memcpy(&C, &outCos, sizeof outCos);
}

#if defined(__SSE2__)
/// Two angles of sinCosHalfDegrees at once: the very operations of sinCosHalfDegree, in the
/// same order, on both lanes of an SSE2 register (so the same bits); the compiler does not
/// vectorise the scalar one (its bit selection goes through integer registers).
inline void sinCosHalfDegree2(const double* deg, double* S, double* C) {
  using namespace sincos;
  const __m128d x0 = _mm_mul_pd(_mm_loadu_pd(deg), _mm_set1_pd(kHalfDegToRad));
  const __m128d x = _mm_max_pd(_mm_min_pd(x0, _mm_set1_pd(kLimitRad)), _mm_set1_pd(-kLimitRad));
  const __m128d shifted = _mm_add_pd(_mm_mul_pd(x, _mm_set1_pd(kTwoOverPi)), _mm_set1_pd(kShift));
  const __m128i quadrant = _mm_castpd_si128(shifted);
  const __m128d k = _mm_sub_pd(shifted, _mm_set1_pd(kShift));
  const __m128d r = _mm_sub_pd(_mm_sub_pd(x, _mm_mul_pd(k, _mm_set1_pd(kPiOver2Hi))),
                               _mm_mul_pd(k, _mm_set1_pd(kPiOver2Lo)));
  const __m128d z = _mm_mul_pd(r, r);
  const auto c = [](double v) { return _mm_set1_pd(v); };
  // sinKernel and cosKernel on both lanes.
  __m128d ps = _mm_mul_pd(z, c(kSinPolynomial[5]));
  for (int i = 4; i >= 1; --i) ps = _mm_mul_pd(z, _mm_add_pd(c(kSinPolynomial[i]), ps));
  ps = _mm_add_pd(c(kSinPolynomial[0]), ps);
  const __m128d sr = _mm_add_pd(r, _mm_mul_pd(_mm_mul_pd(r, z), ps));
  __m128d pc = _mm_mul_pd(z, c(kCosPolynomial[5]));
  for (int i = 4; i >= 1; --i) pc = _mm_mul_pd(z, _mm_add_pd(c(kCosPolynomial[i]), pc));
  pc = _mm_add_pd(c(kCosPolynomial[0]), pc);
  const __m128d cr =
      _mm_add_pd(_mm_sub_pd(c(1.0), _mm_mul_pd(c(0.5), z)), _mm_mul_pd(_mm_mul_pd(z, z), pc));
  const __m128i sinBits = _mm_castpd_si128(sr), cosBits = _mm_castpd_si128(cr);
  const __m128i one = _mm_set1_epi64x(1), two = _mm_set1_epi64x(2);
  const __m128i swap = _mm_sub_epi64(_mm_setzero_si128(), _mm_and_si128(quadrant, one));
  __m128i outSin = _mm_or_si128(_mm_andnot_si128(swap, sinBits), _mm_and_si128(swap, cosBits));
  __m128i outCos = _mm_or_si128(_mm_andnot_si128(swap, cosBits), _mm_and_si128(swap, sinBits));
  outSin = _mm_xor_si128(outSin, _mm_slli_epi64(_mm_and_si128(quadrant, two), 62));
  outCos =
      _mm_xor_si128(outCos, _mm_slli_epi64(_mm_and_si128(_mm_add_epi64(quadrant, one), two), 62));
  _mm_storeu_pd(S, _mm_castsi128_pd(outSin));
  _mm_storeu_pd(C, _mm_castsi128_pd(outCos));
}
#endif

#if defined(STEPGRAPH_HAVE_AVX2_KERNEL)
/// Four angles at once with AVX2, where the processor has it (chosen at run time: the build
/// targets every x86-64): the same operations as sinCosHalfDegree2 on four lanes (no fused
/// multiply-add, so the same bits).
__attribute__((target("avx2"))) inline void sinCosHalfDegreesAvx2(const double* deg, int count,
                                                                  double* S, double* C) {
  using namespace sincos;
  for (int i = 0; i + 4 <= count; i += 4) {
    const __m256d x0 = _mm256_mul_pd(_mm256_loadu_pd(deg + i), _mm256_set1_pd(kHalfDegToRad));
    const __m256d x =
        _mm256_max_pd(_mm256_min_pd(x0, _mm256_set1_pd(kLimitRad)), _mm256_set1_pd(-kLimitRad));
    const __m256d shifted =
        _mm256_add_pd(_mm256_mul_pd(x, _mm256_set1_pd(kTwoOverPi)), _mm256_set1_pd(kShift));
    const __m256i quadrant = _mm256_castpd_si256(shifted);
    const __m256d k = _mm256_sub_pd(shifted, _mm256_set1_pd(kShift));
    const __m256d r = _mm256_sub_pd(_mm256_sub_pd(x, _mm256_mul_pd(k, _mm256_set1_pd(kPiOver2Hi))),
                                    _mm256_mul_pd(k, _mm256_set1_pd(kPiOver2Lo)));
    const __m256d z = _mm256_mul_pd(r, r);
    // A lambda would not carry the function's avx2 target: _mm256_set1_pd spelt out.
    __m256d ps = _mm256_mul_pd(z, _mm256_set1_pd(kSinPolynomial[5]));
    for (int term = 4; term >= 1; --term)
      ps = _mm256_mul_pd(z, _mm256_add_pd(_mm256_set1_pd(kSinPolynomial[term]), ps));
    ps = _mm256_add_pd(_mm256_set1_pd(kSinPolynomial[0]), ps);
    const __m256d sr = _mm256_add_pd(r, _mm256_mul_pd(_mm256_mul_pd(r, z), ps));
    __m256d pc = _mm256_mul_pd(z, _mm256_set1_pd(kCosPolynomial[5]));
    for (int term = 4; term >= 1; --term)
      pc = _mm256_mul_pd(z, _mm256_add_pd(_mm256_set1_pd(kCosPolynomial[term]), pc));
    pc = _mm256_add_pd(_mm256_set1_pd(kCosPolynomial[0]), pc);
    const __m256d cr =
        _mm256_add_pd(_mm256_sub_pd(_mm256_set1_pd(1.0), _mm256_mul_pd(_mm256_set1_pd(0.5), z)),
                      _mm256_mul_pd(_mm256_mul_pd(z, z), pc));
    const __m256i sinBits = _mm256_castpd_si256(sr), cosBits = _mm256_castpd_si256(cr);
    const __m256i one = _mm256_set1_epi64x(1), two = _mm256_set1_epi64x(2);
    const __m256i swap = _mm256_sub_epi64(_mm256_setzero_si256(), _mm256_and_si256(quadrant, one));
    __m256i outSin =
        _mm256_or_si256(_mm256_andnot_si256(swap, sinBits), _mm256_and_si256(swap, cosBits));
    __m256i outCos =
        _mm256_or_si256(_mm256_andnot_si256(swap, cosBits), _mm256_and_si256(swap, sinBits));
    outSin = _mm256_xor_si256(outSin, _mm256_slli_epi64(_mm256_and_si256(quadrant, two), 62));
    outCos = _mm256_xor_si256(
        outCos, _mm256_slli_epi64(_mm256_and_si256(_mm256_add_epi64(quadrant, one), two), 62));
    _mm256_storeu_pd(S + i, _mm256_castsi256_pd(outSin));
    _mm256_storeu_pd(C + i, _mm256_castsi256_pd(outCos));
  }
}

inline bool haveAvx2() {
  static const bool have = __builtin_cpu_supports("avx2");
  return have;
}
#endif

/// sin and cos of half of each angle in degrees: S[i] = sin(deg[i] / 2), C[i] = cos(deg[i] / 2)
/// in radians, i.e. the scalar and vector parts of the axis quaternions of BVH channels.
/// Branch-free (quadrant selection by bit masks, rounding by the 1.5 * 2^52 shift), two angles
/// at a time where SSE2 is there; the rare huge angles are redone with the library afterwards.
inline void sinCosHalfDegrees(const double* deg, int count, double* S, double* C) {
  using sincos::kHalfDegToRad, sincos::kLimitRad;
  int i = 0;
#if defined(STEPGRAPH_HAVE_AVX2_KERNEL)
  if (haveAvx2()) {
    sinCosHalfDegreesAvx2(deg, count, S, C);
    i = count - count % 4;
  }
#endif
#if defined(__SSE2__)
  for (; i + 2 <= count; i += 2) sinCosHalfDegree2(deg + i, S + i, C + i);
#endif
  for (; i < count; ++i) sinCosHalfDegree(deg[i], S[i], C[i]);
  for (i = 0; i < count; ++i) {
    if (!(std::abs(deg[i] * kHalfDegToRad) < kLimitRad)) {
      S[i] = std::sin(deg[i] * kHalfDegToRad);
      C[i] = std::cos(deg[i] * kHalfDegToRad);
    }
  }
}

}  // namespace stepgraph::io::detail
