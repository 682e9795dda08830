// The BVH reader's numeric kernels against the standard library: the number scanner must give
// exactly strtod's double, sin/cos must stay within a few ulps.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "FastMath.h"

namespace stepgraph::io::detail {
namespace {

TEST(FastMath, ScanDecimalEqualsStrtodOnRandomDecimals) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> digit(0, 9), length(0, 9), pick(0, 99);
  const char* const tails[] = {" ", "\t", "\n", "\r\n", "", "x", ".", "e3", "E-2", ","};
  for (int i = 0; i < 200000; ++i) {
    std::string s;
    if (pick(rng) < 40) s += '-';
    for (int k = length(rng); k > 0; --k) s += static_cast<char>('0' + digit(rng));
    if (pick(rng) < 80) {
      s += '.';
      for (int k = length(rng); k > 0; --k) s += static_cast<char>('0' + digit(rng));
    }
    const std::string number = s;
    s += tails[pick(rng) % 10];
    if (pick(rng) < 50) s += std::string(30, ' ');  // long enough for the 8-byte loads
    double fast = -1.0;
    const char* end = s.data() + s.size();
    const char* after = scanDecimal(s.data(), end, fast);
    double reference = 0.0;
    const char* refAfter = scanDouble(s.data(), end, reference);
    ASSERT_EQ(after, refAfter) << "[" << s << "]";
    if (after) {
      ASSERT_EQ(fast, reference) << "[" << s << "]";
      // And both agree with strtod on the number itself (exponent tails included).
      char* strtodEnd = nullptr;
      const std::string consumed(s.c_str(), static_cast<size_t>(after - s.c_str()));
      ASSERT_EQ(fast, std::strtod(consumed.c_str(), &strtodEnd)) << consumed;
    }
  }
}

TEST(FastMath, ScanDecimalHandlesEveryNumberShapeAtTheEndOfTheText) {
  for (const char* text : {"0", "-0", "5.", ".5", "-.25", "17.6356", "123456789012345",
                           "1234567890123456789", "0.000000000000001", "1e5", "+3"}) {
    const std::string s(text);
    double fast = 0.0, reference = 0.0;
    const char* after = scanDecimal(s.data(), s.data() + s.size(), fast);
    const char* refAfter = scanDouble(s.data(), s.data() + s.size(), reference);
    EXPECT_EQ(after, refAfter) << text;
    EXPECT_EQ(fast, reference) << text;
  }
  double v = 0.0;
  for (const char* bad : {"", "-", ".", "-.", "abc", "+-1"}) {
    const std::string s(bad);
    EXPECT_EQ(scanDecimal(s.data(), s.data() + s.size(), v), nullptr) << bad;
  }
}

TEST(FastMath, SinCosMatchesTheLibrary) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-4000.0, 4000.0);
  double worst = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    double x = angle(rng);
    if (i % 3 == 0) x *= 1e-3;
    if (i % 5 == 0) x = std::ldexp(x, -40);
    double s = 0.0, c = 0.0;
    sinCos(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  EXPECT_LT(worst, 1e-15);
  for (double x : {0.0, M_PI / 4, M_PI / 2, M_PI, -M_PI, 1e6, -3e7}) {
    double s = 0.0, c = 0.0;
    sinCos(x, s, c);
    EXPECT_NEAR(s, std::sin(x), 1e-15) << x;
    EXPECT_NEAR(c, std::cos(x), 1e-15) << x;
  }
}

TEST(FastMath, BatchedHalfAngleSinCosMatchesTheLibrary) {
  std::vector<double> degrees;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-720.0, 720.0);
  for (int i = 0; i < 100000; ++i) degrees.push_back(i % 10 == 0 ? 0.0 : angle(rng));
  for (double d : {90.0, 180.0, -180.0, 360.0, 1e5, -2e6, 1e300}) degrees.push_back(d);
  std::vector<double> s(degrees.size()), c(degrees.size());
  sinCosHalfDegrees(degrees.data(), static_cast<int>(degrees.size()), s.data(), c.data());
  for (size_t i = 0; i < degrees.size(); ++i) {
    const double half = degrees[i] * M_PI / 360.0;
    // The argument itself carries a rounding error of about one ulp of |half|.
    const double tolerance = 1e-15 * std::max(1.0, std::abs(half));
    ASSERT_NEAR(s[i], std::sin(half), tolerance) << degrees[i];
    ASSERT_NEAR(c[i], std::cos(half), tolerance) << degrees[i];
  }
}

TEST(FastMath, BatchedHalfAngleSinCosGivesTheScalarKernelsBits) {
  // The SSE2 and AVX2 paths repeat the scalar kernel's operations lane by lane: every count
  // (so every mix of 4-, 2- and 1-wide steps) must give the scalar result bit for bit.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> angle(-5000.0, 5000.0);
  for (int count = 0; count < 40; ++count) {
    std::vector<double> degrees;
    for (int i = 0; i < count; ++i) degrees.push_back(i % 7 == 0 ? 90.0 * i : angle(rng));
    std::vector<double> s(degrees.size()), c(degrees.size());
    sinCosHalfDegrees(degrees.data(), count, s.data(), c.data());
    for (int i = 0; i < count; ++i) {
      double s1 = 0.0, c1 = 0.0;
      sinCosHalfDegree(degrees[static_cast<size_t>(i)], s1, c1);
      ASSERT_EQ(s[static_cast<size_t>(i)], s1) << degrees[static_cast<size_t>(i)];
      ASSERT_EQ(c[static_cast<size_t>(i)], c1) << degrees[static_cast<size_t>(i)];
    }
  }
}

TEST(FastMath, LineTokensFindsEveryTokenOfALine) {
  // Against a plain split, for lines around the 16-byte steps, every blank and line end.
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> pick(0, 99);
  const char blanks[] = {' ', '\t', '\f', '\v'};
  for (int i = 0; i < 20000; ++i) {
    std::string line;
    const int tokens = pick(rng) % 12;
    for (int t = 0; t < tokens; ++t) {
      for (int b = pick(rng) % 3; b > 0; --b) line += blanks[pick(rng) % 4];
      if (t > 0 && line.back() != ' ') line += ' ';
      for (int k = 1 + pick(rng) % 20; k > 0; --k) line += static_cast<char>('0' + pick(rng) % 10);
    }
    for (int b = pick(rng) % 3; b > 0; --b) line += blanks[pick(rng) % 4];
    const char* const ends[] = {"", "\n", "\r\n", "\r", "\n9 9 9 9 9 9 9 9 9 9 9 9"};
    const std::string end = ends[pick(rng) % 5];
    // What follows a line end (more lines, or bytes enough for a 16-byte step) is not read.
    const std::string text =
        line + end + (!end.empty() && pick(rng) < 50 ? std::string(20, '7') : "");
    std::vector<std::pair<size_t, size_t>> expected;
    size_t k = 0;
    while (k < line.size()) {
      while (k < line.size() && isBlank(line[k])) ++k;
      if (k == line.size()) break;
      const size_t start = k;
      while (k < line.size() && !isBlank(line[k])) ++k;
      expected.emplace_back(start, k);
    }
    const int cap = pick(rng) % 14;
    std::vector<const char*> starts(static_cast<size_t>(cap) + 1),
        stops(static_cast<size_t>(cap) + 1);
    const char* eol = nullptr;
    const int found =
        lineTokens(text.data(), text.data() + text.size(), cap, starts.data(), stops.data(), eol);
    ASSERT_EQ(found, static_cast<int>(expected.size())) << "[" << text << "]";
    ASSERT_EQ(eol, text.data() + line.size()) << "[" << text << "]";
    for (int t = 0; t < std::min(found, cap); ++t) {
      ASSERT_EQ(starts[static_cast<size_t>(t)] - text.data(),
                static_cast<std::ptrdiff_t>(expected[static_cast<size_t>(t)].first));
      ASSERT_EQ(stops[static_cast<size_t>(t)] - text.data(),
                static_cast<std::ptrdiff_t>(expected[static_cast<size_t>(t)].second));
    }
  }
}

}  // namespace
}  // namespace stepgraph::io::detail
