#pragma once
// Internal: the two numeric kernels of the BVH hot loop. Profiling the reader on the CMU BVH
// corpus showed glibc's sincos and fast_float's general parser at about 30 % of the time each;
// these specialisations keep full double accuracy for the inputs motion files hold.

#include <cmath>
#include <cstdint>
#include <cstring>

#include "TextScan.h"

namespace stepgraph::io::detail {

/// Decimal numbers without exponent and with at most 15 significant digits ("-0.3071",
/// "17.6356", "0") are converted exactly like strtod (a 15-digit mantissa and 10^k, k <= 15,
/// are exact doubles, so one correctly rounded division gives the correctly rounded result);
/// anything else (exponents, long mantissas, nan/inf, a leading '+') goes to scanDouble.
inline const char* scanDecimal(const char* p, const char* end, double& out) {
  static constexpr double kPow10[16] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  const char* q = p;
  const bool negative = q < end && *q == '-';
  if (negative) ++q;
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
  double value = static_cast<double>(mantissa);
  if (fraction > 0) value /= kPow10[fraction];
  out = negative ? -value : value;
  return q;
}

/// The minimax polynomials of sin(r) and cos(r) on [-pi/4, pi/4] (Cephes), with z = r * r:
/// shared by the scalar and the batched sin/cos below.
inline double sinKernel(double r, double z) {
  return r +
         r * z *
             (-1.66666666666666307295e-1 +
              z * (8.33333333332211858878e-3 +
                   z * (-1.98412698295895385996e-4 +
                        z * (2.75573136213857245213e-6 +
                             z * (-2.50507477628578072866e-8 + z * 1.58962301576546568060e-10)))));
}
inline double cosKernel(double z) {
  return 1.0 - 0.5 * z +
         z * z *
             (4.16666666666665929218e-2 +
              z * (-1.38888888888730564116e-3 +
                   z * (2.48015872888517045348e-5 +
                        z * (-2.75573141792967388112e-7 +
                             z * (2.08757008419747316778e-9 + z * -1.13585365213876817300e-11)))));
}

/// sin and cos of x (radians), within about one ulp of std::sin/std::cos for |x| < 1e5
/// (Cody-Waite reduction to [-pi/4, pi/4], Cephes minimax polynomials); larger arguments use
/// the library.
inline void sinCos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kPiOver2Hi = 1.57079632673412561417e+00;  // fdlibm pio2_1
  constexpr double kPiOver2Lo = 6.07710050650619224932e-11;  // fdlibm pio2_1t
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

/// sin and cos of half of each angle in degrees: S[i] = sin(deg[i] / 2), C[i] = cos(deg[i] / 2)
/// in radians, i.e. the scalar and vector parts of the axis quaternions of BVH channels.
/// Branch-free (quadrant selection by bit masks, rounding by the 1.5 * 2^52 shift) so that no
/// data-dependent branch mispredicts and the compiler may vectorise; the rare huge angles are
/// redone with the library afterwards.
inline void sinCosHalfDegrees(const double* deg, int count, double* S, double* C) {
  constexpr double kHalfDegToRad = 0.5 * 0.017453292519943295;
  constexpr double kLimitRad = 1e5;
  constexpr double kShift = 0x1.8p52;  // adding it rounds to an integer kept in the low bits
  for (int i = 0; i < count; ++i) {
    const double x0 = deg[i] * kHalfDegToRad;
    const double x1 = x0 < kLimitRad ? x0 : kLimitRad;  // minsd/maxsd, no branch
    const double x = x1 > -kLimitRad ? x1 : -kLimitRad;
    const double shifted = x * 0.63661977236758134308 + kShift;
    uint64_t quadrant;
    std::memcpy(&quadrant, &shifted, sizeof quadrant);
    const double k = shifted - kShift;
    const double r = (x - k * 1.57079632673412561417e+00) - k * 6.07710050650619224932e-11;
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
    std::memcpy(&S[i], &outSin, sizeof outSin);
    std::memcpy(&C[i], &outCos, sizeof outCos);
  }
  for (int i = 0; i < count; ++i) {
    if (!(std::abs(deg[i] * kHalfDegToRad) < kLimitRad)) {
      S[i] = std::sin(deg[i] * kHalfDegToRad);
      C[i] = std::cos(deg[i] * kHalfDegToRad);
    }
  }
}

}  // namespace stepgraph::io::detail
