// A Sobol' low-discrepancy sequence in [0, 1)^d, d = 1..21, with the Joe-Kuo direction numbers
// (new-joe-kuo-6.21201; docs/math.md, "Sobol sequence").
//
// clang-format off
//   dimension 1        m_k = 1 (van der Corput, base 2)
//   dimension j >= 2   m_k = 2 a_1 m_(k-1) ^ 2^2 a_2 m_(k-2) ^ ... ^ 2^s m_(k-s) ^ m_(k-s), k > s
//                      (^ is XOR; a_i, s and m_1..m_s from the Joe-Kuo row of dimension j)
//   point n            x_n = x_(n-1) ^ v_c,  v_k = m_k / 2^k,  c = 1 + trailing zeros of n (Gray)
// clang-format on
//
// Coordinates are exact multiples of 2^-52; the sequence has 2^52 points. Point 0, the origin, is
// skipped: the first point returned is x_1 = (1/2, ..., 1/2), so the (t, m, d)-net of the first
// 2^m points is the first 2^m - 1 returned plus the origin.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace hexapod {

namespace detail {

// One row of the Joe-Kuo table: the degree s, the inner coefficients a and m_1..m_s.
struct SobolDirectionRow {
  int degree;
  unsigned coefficients;
  std::array<unsigned, 7> initial_m;
};

// new-joe-kuo-6.21201, d = 2..21.
inline constexpr std::array<SobolDirectionRow, 20> kJoeKuoRows = {{
    {1, 0, {1}},                         // d = 2
    {2, 1, {1, 3}},                      // d = 3
    {3, 1, {1, 3, 1}},                   // d = 4
    {3, 2, {1, 1, 1}},                   // d = 5
    {4, 1, {1, 1, 3, 3}},                // d = 6
    {4, 4, {1, 3, 5, 13}},               // d = 7
    {5, 2, {1, 1, 5, 5, 17}},            // d = 8
    {5, 4, {1, 1, 5, 5, 5}},             // d = 9
    {5, 7, {1, 1, 7, 11, 19}},           // d = 10
    {5, 11, {1, 1, 5, 1, 1}},            // d = 11
    {5, 13, {1, 1, 1, 3, 11}},           // d = 12
    {5, 14, {1, 3, 5, 5, 31}},           // d = 13
    {6, 1, {1, 3, 3, 9, 7, 49}},         // d = 14
    {6, 13, {1, 1, 1, 15, 21, 21}},      // d = 15
    {6, 16, {1, 3, 1, 13, 27, 49}},      // d = 16
    {6, 19, {1, 1, 1, 15, 7, 5}},        // d = 17
    {6, 22, {1, 3, 1, 15, 13, 25}},      // d = 18
    {6, 25, {1, 1, 5, 5, 19, 61}},       // d = 19
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},  // d = 20
    {7, 4, {1, 3, 7, 13, 13, 15, 69}},   // d = 21
}};

}  // namespace detail

class SobolSequence {
 public:
  static constexpr int kMaxDimension = 21;
  static constexpr int kBits = 52;  // integer resolution: coordinates are multiples of 2^-52

  // Throws std::invalid_argument unless 1 <= dimension <= kMaxDimension.
  explicit SobolSequence(int dimension);

  int dimension() const { return dimension_; }
  // The index n of the point the next call returns (1 for the first call: the origin is skipped).
  std::uint64_t next_index() const { return index_ + 1; }
  // The integer direction numbers V_1..V_kBits of dimension j (0-based), V_k = v_k 2^52.
  const std::array<std::uint64_t, kBits>& directions(int j) const { return directions_[j]; }

  // Writes the next point, dimension() values in [0, 1), to out[0..dimension()-1]. Throws
  // std::out_of_range after the 2^52 - 1 points of the sequence.
  void next(double* out);
  std::vector<double> next();

 private:
  int dimension_;
  std::uint64_t index_ = 0;  // the index of the last point returned (0: none yet)
  std::vector<std::array<std::uint64_t, kBits>> directions_;
  std::vector<std::uint64_t> state_;  // X of point index_, one per dimension
};

inline SobolSequence::SobolSequence(int dimension) : dimension_(dimension) {
  if (dimension < 1 || dimension > kMaxDimension)
    throw std::invalid_argument("SobolSequence: dimension " + std::to_string(dimension) +
                                " outside 1.." + std::to_string(kMaxDimension));
  directions_.resize(dimension);
  state_.assign(dimension, 0);
  for (int k = 1; k <= kBits; ++k) directions_[0][k - 1] = std::uint64_t{1} << (kBits - k);
  for (int j = 1; j < dimension; ++j) {
    const detail::SobolDirectionRow& row = detail::kJoeKuoRows[j - 1];
    const int s = row.degree;
    std::array<std::uint64_t, kBits>& v = directions_[j];  // v[k - 1] is V_k
    for (int k = 1; k <= s; ++k) v[k - 1] = std::uint64_t{row.initial_m[k - 1]} << (kBits - k);
    // V_k = V_(k-s) ^ (V_(k-s) >> s) ^ XOR_i a_i V_(k-i), the m recurrence scaled by 2^(52-k).
    for (int k = s + 1; k <= kBits; ++k) {
      std::uint64_t value = v[k - s - 1] ^ (v[k - s - 1] >> s);
      for (int i = 1; i <= s - 1; ++i)
        if ((row.coefficients >> (s - 1 - i)) & 1u) value ^= v[k - i - 1];
      v[k - 1] = value;
    }
  }
}

inline void SobolSequence::next(double* out) {
  constexpr std::uint64_t kEnd = std::uint64_t{1} << kBits;
  if (index_ + 1 >= kEnd) throw std::out_of_range("SobolSequence: the 2^52 points are used up");
  ++index_;
  const int c = std::countr_zero(index_);  // 0-based: flips V_(c+1)
  constexpr double kScale = 1.0 / double(kEnd);
  for (int j = 0; j < dimension_; ++j) {
    state_[j] ^= directions_[j][c];
    out[j] = double(state_[j]) * kScale;
  }
}

inline std::vector<double> SobolSequence::next() {
  std::vector<double> point(dimension_);
  next(point.data());
  return point;
}

}  // namespace hexapod
