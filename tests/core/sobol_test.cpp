// Verifies core/sobol.hpp: the direction-number table against the published text and against
// the list of primitive polynomials over GF(2), the direction numbers against the textbook m
// recurrence, the Gray-code generator against a direct natural-order reference (point for point
// and as sets), first points worked by hand, the net properties (1D stratification, the (0,m,2)-net
// of dimensions 1-2, and the (t,m,2)-net of every pair with Sobol's t), the mean, the range and
// the argument checks.
//
// Also compared once, outside the suite, with SciPy 1.10.1's unscrambled qmc.Sobol(d=21), which
// uses the same table and Gray-code order and includes the origin: its points 1..4095 are
// identical to the first 4095 returned here.
#include "hexapod/core/sobol.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hexapod::sobol_test {
namespace {

constexpr int kBits = SobolSequence::kBits;
constexpr int kDims = SobolSequence::kMaxDimension;
constexpr double kScale = 1.0 / double(std::uint64_t{1} << kBits);

// The first 21 lines of new-joe-kuo-6.21201 (Joe and Kuo, 2008) as published: d, s, a, m_1..m_s.
constexpr char kPublishedTable[] = R"(d       s       a       m_i
2       1       0       1
3       2       1       1 3
4       3       1       1 3 1
5       3       2       1 1 1
6       4       1       1 1 3 3
7       4       4       1 3 5 13
8       5       2       1 1 5 5 17
9       5       4       1 1 5 5 5
10      5       7       1 1 7 11 19
11      5       11      1 1 5 1 1
12      5       13      1 1 1 3 11
13      5       14      1 3 5 5 31
14      6       1       1 3 3 9 7 49
15      6       13      1 1 1 15 21 21
16      6       16      1 3 1 13 27 49
17      6       19      1 1 1 15 7 5
18      6       22      1 3 1 15 13 25
19      6       25      1 1 5 5 19 61
20      7       1       1 3 7 11 23 15 103
21      7       4       1 3 7 13 13 15 69
)";

// Polynomial degree per dimension (0-based), dimension 1 counting as degree 1 (the polynomial x).
int degree(int j) { return j == 0 ? 1 : detail::kJoeKuoRows[j - 1].degree; }

// Direction numbers from the textbook recurrence on the integers m_k (not the shifted form used
// by SobolSequence): m_k = XOR_i 2^i a_i m_(k-i) ^ 2^s m_(k-s) ^ m_(k-s); V_k = m_k 2^(52-k).
std::vector<std::array<std::uint64_t, kBits>> reference_directions() {
  std::vector<std::array<std::uint64_t, kBits>> directions(kDims);
  for (int j = 0; j < kDims; ++j) {
    std::array<std::uint64_t, kBits + 1> m{};  // m[k], k = 1..kBits
    if (j == 0) {
      for (int k = 1; k <= kBits; ++k) m[k] = 1;
    } else {
      const detail::SobolDirectionRow& row = detail::kJoeKuoRows[j - 1];
      const int s = row.degree;
      // a_i for i = 1..s-1: a = a_1 a_2 ... a_(s-1) in binary, a_1 first.
      std::vector<int> a(s, 0);
      for (int i = 1; i < s; ++i) a[i] = (row.coefficients >> (s - 1 - i)) & 1u;
      for (int k = 1; k <= s; ++k) m[k] = row.initial_m[k - 1];
      for (int k = s + 1; k <= kBits; ++k) {
        std::uint64_t value = (m[k - s] << s) ^ m[k - s];
        for (int i = 1; i < s; ++i)
          if (a[i]) value ^= m[k - i] << i;
        m[k] = value;
      }
    }
    for (int k = 1; k <= kBits; ++k) {
      EXPECT_LT(m[k], std::uint64_t{1} << k);  // m_k < 2^k
      EXPECT_EQ(m[k] % 2, 1u);                 // m_k odd
      directions[j][k - 1] = m[k] << (kBits - k);
    }
  }
  return directions;
}

// Point n in natural order: XOR of V_(k+1) over the set bits k of n, per dimension, as integers.
std::vector<std::uint64_t> direct_point(const std::vector<std::array<std::uint64_t, kBits>>& v,
                                        std::uint64_t n, int dims) {
  std::vector<std::uint64_t> x(dims, 0);
  for (int k = 0; n >> k; ++k)
    if ((n >> k) & 1u)
      for (int j = 0; j < dims; ++j) x[j] ^= v[j][k];
  return x;
}

// The first 2^m points x_0..x_(2^m - 1): the (skipped) origin, then 2^m - 1 points returned.
std::vector<std::vector<double>> first_points(int dims, int m) {
  SobolSequence sobol(dims);
  std::vector<std::vector<double>> points;
  points.push_back(std::vector<double>(dims, 0.0));
  for (std::uint64_t n = 1; n < (std::uint64_t{1} << m); ++n) points.push_back(sobol.next());
  return points;
}

// True if the projection on (i, j) of the first 2^m points is a (t, m, 2)-net in base 2: every
// box [a 2^-k, (a+1) 2^-k) x [b 2^-l, (b+1) 2^-l) with k + l = m - t holds exactly 2^t points.
bool is_net(const std::vector<std::vector<double>>& points, int i, int j, int t, int m) {
  const std::size_t n = std::size_t{1} << m;
  EXPECT_GE(points.size(), n);
  if (points.size() < n) return false;
  if (t >= m) return true;
  const int free_bits = m - t;
  for (int k = 0; k <= free_bits; ++k) {
    const int l = free_bits - k;
    std::vector<int> count(std::size_t{1} << free_bits, 0);
    for (std::size_t p = 0; p < n; ++p) {
      const std::vector<double>& x = points[p];
      const auto a = static_cast<std::uint64_t>(std::ldexp(x[i], k));
      const auto b = static_cast<std::uint64_t>(std::ldexp(x[j], l));
      ++count[(a << l) | b];
    }
    for (const int c : count)
      if (c != (1 << t)) return false;
  }
  return true;
}

TEST(SobolSequence, TableMatchesThePublishedText) {
  std::istringstream text(kPublishedTable);
  std::string header;
  std::getline(text, header);
  for (int d = 2; d <= kDims; ++d) {
    int file_d = 0, s = 0;
    unsigned a = 0;
    text >> file_d >> s >> a;
    ASSERT_EQ(file_d, d);
    const detail::SobolDirectionRow& row = detail::kJoeKuoRows[d - 2];
    EXPECT_EQ(row.degree, s) << d;
    EXPECT_EQ(row.coefficients, a) << d;
    for (int k = 0; k < 7; ++k) {
      unsigned m = 0;
      if (k < s) text >> m;
      EXPECT_EQ(row.initial_m[k], m) << "d " << d << " m_" << k + 1;
    }
  }
}

// Joe and Kuo take the primitive polynomials over GF(2) in order of degree and then of a, so the
// 20 rows must be the first 20 of that list: x + 1; x^2 + x + 1; x^3 + x + 1, x^3 + x^2 + 1; ...
TEST(SobolSequence, TablePolynomialsAreTheFirstPrimitivePolynomials) {
  // x has multiplicative order 2^s - 1 modulo p (bits: coefficient of x^i is bit i).
  const auto is_primitive = [](unsigned p, int s) {
    const unsigned period = (1u << s) - 1;
    unsigned power = 1;  // x^0
    for (unsigned e = 1; e <= period; ++e) {
      power <<= 1;
      if (power & (1u << s)) power ^= p;
      if (power == 1) return e == period;
    }
    return false;
  };
  std::vector<std::pair<int, unsigned>> primitive;  // (s, a)
  for (int s = 1; s <= 7 && primitive.size() < 20; ++s)
    for (unsigned a = 0; a < (1u << (s - 1)); ++a)
      if (is_primitive((1u << s) | (a << 1) | 1u, s)) primitive.emplace_back(s, a);
  ASSERT_GE(primitive.size(), 20u);
  for (int d = 2; d <= kDims; ++d) {
    EXPECT_EQ(detail::kJoeKuoRows[d - 2].degree, primitive[d - 2].first) << d;
    EXPECT_EQ(detail::kJoeKuoRows[d - 2].coefficients, primitive[d - 2].second) << d;
    for (int k = 0; k < 7; ++k) {
      if (k < detail::kJoeKuoRows[d - 2].degree) continue;
      EXPECT_EQ(detail::kJoeKuoRows[d - 2].initial_m[k], 0u) << d;  // no stray entries
    }
  }
}

TEST(SobolSequence, DirectionNumbersMatchTheMRecurrence) {
  const std::vector<std::array<std::uint64_t, kBits>> reference = reference_directions();
  const SobolSequence sobol(kDims);
  for (int j = 0; j < kDims; ++j)
    for (int k = 0; k < kBits; ++k) EXPECT_EQ(sobol.directions(j)[k], reference[j][k]) << j << k;
  // Hand check, d = 3 (s = 2, a = 1, m = 1, 3): m_3 = 2*3 ^ 4*1 ^ 1 = 3, m_4 = 2*3 ^ 4*3 ^ 3 = 9.
  EXPECT_EQ(sobol.directions(2)[2], std::uint64_t{3} << (kBits - 3));
  EXPECT_EQ(sobol.directions(2)[3], std::uint64_t{9} << (kBits - 4));
  // d = 2 (s = 1, a = 0, m = 1): m_k = 2 m_(k-1) ^ m_(k-1): 1, 3, 5, 15, 17.
  const std::array<std::uint64_t, 5> m2 = {1, 3, 5, 15, 17};
  for (int k = 1; k <= 5; ++k) EXPECT_EQ(sobol.directions(1)[k - 1], m2[k - 1] << (kBits - k));
}

TEST(SobolSequence, FirstPointsWorkedByHand) {
  // x_n = x_(n-1) ^ v_c, c = 1 + ctz(n): c = 1, 2, 1, 3, 1, 2, 1, 4 for n = 1..8, with
  //   d = 1: v = 1/2, 1/4, 1/8, 1/16;  d = 2: v = 1/2, 3/4, 5/8, 15/16;
  //   d = 3: v = 1/2, 3/4, 3/8, 9/16.
  const std::array<std::array<double, 3>, 8> expected = {{{0.5, 0.5, 0.5},
                                                          {0.75, 0.25, 0.25},
                                                          {0.25, 0.75, 0.75},
                                                          {0.375, 0.375, 0.625},
                                                          {0.875, 0.875, 0.125},
                                                          {0.625, 0.125, 0.875},
                                                          {0.125, 0.625, 0.375},
                                                          {0.1875, 0.3125, 0.9375}}};
  SobolSequence sobol(3);
  EXPECT_EQ(sobol.next_index(), 1u);  // the origin is skipped
  for (int n = 0; n < 8; ++n) {
    const std::vector<double> x = sobol.next();
    ASSERT_EQ(x.size(), 3u);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(x[j], expected[n][j]) << "point " << n + 1 << " d " << j;
  }
  EXPECT_EQ(sobol.next_index(), 9u);
  // The first point is the centre in every dimension.
  SobolSequence all(kDims);
  for (const double x : all.next()) EXPECT_EQ(x, 0.5);
}

TEST(SobolSequence, GrayCodeOrderIsTheDirectPointAtTheGrayIndex) {
  const std::vector<std::array<std::uint64_t, kBits>> v = reference_directions();
  SobolSequence sobol(kDims);
  std::vector<double> x(kDims);
  for (std::uint64_t n = 1; n <= 5000; ++n) {
    sobol.next(x.data());
    const std::vector<std::uint64_t> expected = direct_point(v, n ^ (n >> 1), kDims);
    for (int j = 0; j < kDims; ++j) ASSERT_EQ(x[j], double(expected[j]) * kScale) << n << " " << j;
  }
}

TEST(SobolSequence, FirstPowerOfTwoPointsEqualTheNaturalOrderSet) {
  const std::vector<std::array<std::uint64_t, kBits>> v = reference_directions();
  for (const int m : {1, 4, 11}) {
    std::vector<std::vector<double>> gray = first_points(kDims, m);
    std::vector<std::vector<double>> natural;
    for (std::uint64_t n = 0; n < (std::uint64_t{1} << m); ++n) {
      std::vector<double> x;
      for (const std::uint64_t xi : direct_point(v, n, kDims)) x.push_back(double(xi) * kScale);
      natural.push_back(x);
    }
    std::sort(gray.begin(), gray.end());
    std::sort(natural.begin(), natural.end());
    EXPECT_EQ(gray, natural) << m;
  }
}

TEST(SobolSequence, EachCoordinateOfTheFirstPowerOfTwoPointsIsEveryMultiple) {
  // The first 2^m points use only v_1..v_m, so each coordinate is a multiple of 2^-m, and the
  // (0, m, 1)-net property puts exactly one in each [k 2^-m, (k+1) 2^-m): all k 2^-m appear.
  for (const int m : {0, 1, 2, 5, 10, 14}) {
    const std::vector<std::vector<double>> points = first_points(kDims, m);
    for (int j = 0; j < kDims; ++j) {
      std::vector<bool> seen(std::size_t{1} << m, false);
      for (const std::vector<double>& x : points) {
        const double scaled = std::ldexp(x[j], m);
        ASSERT_EQ(scaled, std::floor(scaled)) << m << " " << j;
        ASSERT_FALSE(seen[std::size_t(scaled)]) << m << " " << j;
        seen[std::size_t(scaled)] = true;
      }
    }
  }
}

TEST(SobolSequence, FirstTwoDimensionsFormAZeroMTwoNet) {
  // Every elementary box of area 2^-m holds exactly one of the first 2^m points.
  for (int m = 0; m <= 12; ++m) EXPECT_TRUE(is_net(first_points(2, m), 0, 1, 0, m)) << m;
  // Without the origin (the first 2^m points returned) the property fails: x_(2^m) is not in the
  // box [0, 2^-m) x [0, 1) that the origin leaves empty.
  SobolSequence sobol(2);
  std::vector<std::vector<double>> returned;
  for (int n = 0; n < 256; ++n) returned.push_back(sobol.next());
  EXPECT_FALSE(is_net(returned, 0, 1, 0, 8));
}

TEST(SobolSequence, EveryPairIsANetWithSobolsT) {
  // Sobol's theorem: the 2D projection (i, j) is a (t, 2)-sequence with t = (e_i - 1) + (e_j - 1),
  // e the polynomial degrees, so its first 2^m points are a (t, m, 2)-net. Dimensions 1 and 2
  // have t = 0; the pair of degree-7 dimensions (20, 21) has t = 12 and is a net trivially.
  constexpr int kM = 12;
  const std::vector<std::vector<double>> points = first_points(kDims, kM);
  for (int i = 0; i < kDims; ++i)
    for (int j = i + 1; j < kDims; ++j) {
      const int t = (degree(i) - 1) + (degree(j) - 1);
      EXPECT_TRUE(is_net(points, i, j, t, kM)) << "dimensions " << i + 1 << ", " << j + 1;
      EXPECT_TRUE(is_net(points, i, j, t, 9)) << "dimensions " << i + 1 << ", " << j + 1;
    }
}

TEST(SobolSequence, MeanIsNearOneHalf) {
  // Split x_0..x_N into the aligned blocks of the binary digits of N + 1; each block of 2^m is a
  // (0, m, 1)-net per coordinate (one point in each [k 2^-m, (k+1) 2^-m)), whose sum is within
  // 1/2 of 2^m / 2. With B = popcount(N + 1) blocks and x_0 = 0 the mean of the N points returned
  // is within (B + 1) / (2 N) of 1/2.
  constexpr std::uint64_t kN = 10000;
  const double bound = double(std::popcount(kN + 1) + 1) / (2.0 * double(kN));
  SobolSequence sobol(kDims);
  std::vector<double> sum(kDims, 0.0), x(kDims);
  for (std::uint64_t n = 0; n < kN; ++n) {
    sobol.next(x.data());
    for (int j = 0; j < kDims; ++j) sum[j] += x[j];
  }
  for (int j = 0; j < kDims; ++j) EXPECT_NEAR(sum[j] / double(kN), 0.5, bound) << j;
  // Over the full net x_0..x_(2^m - 1) the mean is exactly (1 - 2^-m) / 2.
  const std::vector<std::vector<double>> net = first_points(kDims, 12);
  for (int j = 0; j < kDims; ++j) {
    double total = 0.0;
    for (const std::vector<double>& p : net) total += p[j];
    EXPECT_EQ(total / 4096.0, 0.5 * (1.0 - 1.0 / 4096.0)) << j;
  }
}

TEST(SobolSequence, PointsLieInTheHalfOpenCubeAndLowDimensionsArePrefixes) {
  SobolSequence full(kDims), low(5);
  for (int n = 0; n < 4096; ++n) {
    const std::vector<double> x = full.next();
    const std::vector<double> y = low.next();
    ASSERT_EQ(y.size(), 5u);
    for (int j = 0; j < kDims; ++j) {
      EXPECT_GE(x[j], 0.0);
      EXPECT_LT(x[j], 1.0);
    }
    for (int j = 0; j < 5; ++j) EXPECT_EQ(y[j], x[j]);
  }
}

TEST(SobolSequence, InvalidDimensionThrows) {
  for (const int dimension : {0, -3, kDims + 1, 1000})
    EXPECT_THROW(SobolSequence{dimension}, std::invalid_argument) << dimension;
  for (int dimension = 1; dimension <= kDims; ++dimension) {
    EXPECT_NO_THROW(SobolSequence{dimension}) << dimension;
    EXPECT_EQ(SobolSequence(dimension).dimension(), dimension);
  }
}

}  // namespace
}  // namespace hexapod::sobol_test
