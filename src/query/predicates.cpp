// The stages after the filter (predicates.h), in order of cost:
//   1. A zero permanent with no possible underflow proves a zero determinant (flat grids).
//   2. When every coordinate difference is exact and of moderate magnitude (exactly
//      coplanar mesh faces, the common case the filter cannot decide), the determinant is a
//      sum of products of three doubles, each split without error into four doubles (fma)
//      and summed without error into an expansion (Shewchuk's grow_expansion) whose largest
//      component has the determinant's sign. No allocation.
//   3. Otherwise GMP: every coordinate scaled to an integer by the smallest exponent among
//      them (the determinants are homogeneous, so the sign is kept), then integer
//      arithmetic: no rounding and no gcd work, in per-thread scratch integers (orient3d).
#include "query/predicates.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <gmpxx.h>
#include <iterator>
#include <limits>

namespace dgp::query {
namespace {

std::atomic<unsigned long long> exact_calls{0};

int sign_of(double v) { return (v > 0) - (v < 0); }

// A zero permanent proves a zero determinant when no product can have underflowed: every
// nonzero difference (exact or not, never rounded to zero) is at least `smallest`.
template <std::size_t N>
bool zero_is_exact(const double (&differences)[N], double smallest) {
  return std::all_of(std::begin(differences), std::end(differences),
                     [&](double v) { return v == 0 || std::fabs(v) >= smallest; });
}

// Exact integers m * 2^(e - min_exponent) for doubles m * 2^e (53-bit integer m).
class ScaledIntegers {
 public:
  template <std::size_t N>
  explicit ScaledIntegers(const double (&values)[N]) {
    for (double v : values)
      if (v != 0) min_exponent_ = std::min(min_exponent_, exponent_of(v));
  }
  mpz_class operator()(double v) const {
    mpz_class scaled;
    set(scaled, v);
    return scaled;
  }
  // out = the integer for v, reusing out's storage.
  void set(mpz_class& out, double v) const {
    if (v == 0) {
      out = 0;
      return;
    }
    const int e = exponent_of(v);
    mpz_set_d(out.get_mpz_t(), std::ldexp(v, -e));  // |m| < 2^53: exact
    mpz_mul_2exp(out.get_mpz_t(), out.get_mpz_t(), static_cast<mp_bitcnt_t>(e - min_exponent_));
  }
  // out = the integer for x minus the one for y; `scratch` is overwritten.
  void difference(mpz_class& out, double x, double y, mpz_class& scratch) const {
    set(out, x);
    set(scratch, y);
    mpz_sub(out.get_mpz_t(), out.get_mpz_t(), scratch.get_mpz_t());
  }

 private:
  static int exponent_of(double v) {
    int e = 0;
    std::frexp(v, &e);
    return e - 53;  // v = m * 2^(e - 53) with m an integer
  }
  int min_exponent_ = std::numeric_limits<int>::max();
};

// x + y == a - b exactly; y == 0 when the subtraction was exact.
double difference_error(double a, double b, double x) {
  const double b_virtual = a - x, a_virtual = x + b_virtual;
  return (a - a_virtual) + (b_virtual - b);
}

// A nonoverlapping expansion (increasing magnitude) grown one double at a time, exactly.
class Expansion {
 public:
  void add(double b) {
    double q = b;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < size_; ++i) {
      const double sum = q + terms_[i];
      const double b_virtual = sum - q, a_virtual = sum - b_virtual;
      const double error = (q - a_virtual) + (terms_[i] - b_virtual);
      q = sum;
      if (error != 0) terms_[kept++] = error;
    }
    if (q != 0) terms_[kept++] = q;
    size_ = kept;
  }
  // Adds the product x * y * z exactly (four doubles).
  void add_product(double x, double y, double z) {
    const double xy = x * y, xy_error = std::fma(x, y, -xy);
    const double high = xy * z, high_error = std::fma(xy, z, -high);
    const double low = xy_error * z, low_error = std::fma(xy_error, z, -low);
    add(low_error), add(high_error), add(low), add(high);
  }
  void add_product(double x, double y) {
    const double xy = x * y;
    add(std::fma(x, y, -xy)), add(xy);
  }
  int sign() const { return size_ == 0 ? 0 : sign_of(terms_[size_ - 1]); }

 private:
  double terms_[64] = {};  // 6 products of 4 doubles grow to at most 24 terms
  std::size_t size_ = 0;
};

// The differences are exact and no product of up to three of them can overflow or lose
// bits to underflow.
template <std::size_t N>
bool expansion_path_applies(const double (&values)[N], const double (&differences)[N],
                            const double (&minuends)[N], double lo, double hi) {
  for (std::size_t i = 0; i < N; ++i) {
    const double v = std::fabs(differences[i]);
    if (v != 0 && (v < lo || v > hi)) return false;
    if (difference_error(minuends[i], values[i], differences[i]) != 0) return false;
  }
  return true;
}

int exact_orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                   const glm::dvec3& d) {
  exact_calls.fetch_add(1, std::memory_order_relaxed);
  const double all[] = {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, d.x, d.y, d.z};
  const ScaledIntegers z(all);
  // Per-thread scratch integers: after the first calls, no allocation (GMP's cost here was
  // mostly initialising and freeing temporaries).
  struct Scratch {
    mpz_class b[3], c[3], d[3], minor, det, tmp;
  };
  thread_local Scratch s;
  const glm::dvec3* const points[] = {&b, &c, &d};
  mpz_class* const rows[] = {s.b, s.c, s.d};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) z.difference(rows[r][k], (*points[r])[k], a[k], s.tmp);
  // det = dx (by cz - bz cy) + dy (bz cx - bx cz) + dz (bx cy - by cx)
  s.det = 0;
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    mpz_mul(s.minor.get_mpz_t(), s.b[k1].get_mpz_t(), s.c[k2].get_mpz_t());
    mpz_submul(s.minor.get_mpz_t(), s.b[k2].get_mpz_t(), s.c[k1].get_mpz_t());
    mpz_addmul(s.det.get_mpz_t(), s.d[k].get_mpz_t(), s.minor.get_mpz_t());
  }
  return sgn(s.det);
}

int exact_orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  exact_calls.fetch_add(1, std::memory_order_relaxed);
  const double all[] = {a.x, a.y, b.x, b.y, c.x, c.y};
  const ScaledIntegers z(all);
  const mpz_class det =
      (z(b.x) - z(a.x)) * (z(c.y) - z(a.y)) - (z(b.y) - z(a.y)) * (z(c.x) - z(a.x));
  return sgn(det);
}

}  // namespace

namespace predicates_detail {

int orient3d_beyond_filter(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                           const glm::dvec3& d, double permanent) {
  const double adx = a.x - d.x, bdx = b.x - d.x, cdx = c.x - d.x;
  const double ady = a.y - d.y, bdy = b.y - d.y, cdy = c.y - d.y;
  const double adz = a.z - d.z, bdz = b.z - d.z, cdz = c.z - d.z;
  const double differences[] = {adx, bdx, cdx, ady, bdy, cdy, adz, bdz, cdz};
  if (permanent == 0 && zero_is_exact(differences, 0x1p-340)) return 0;  // flat grids
  const double minuends[] = {a.x, b.x, c.x, a.y, b.y, c.y, a.z, b.z, c.z};
  const double subtrahends[] = {d.x, d.x, d.x, d.y, d.y, d.y, d.z, d.z, d.z};
  if (expansion_path_applies(subtrahends, differences, minuends, 0x1p-300, 0x1p300)) {
    exact_calls.fetch_add(1, std::memory_order_relaxed);
    Expansion e;  // Shewchuk's det[a - d, b - d, c - d] term by term, negated for ours
    e.add_product(-adz, bdx, cdy), e.add_product(adz, cdx, bdy);
    e.add_product(-bdz, cdx, ady), e.add_product(bdz, adx, cdy);
    e.add_product(-cdz, adx, bdy), e.add_product(cdz, bdx, ady);
    return e.sign();
  }
  return exact_orient3d(a, b, c, d);
}

int orient2d_beyond_filter(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c,
                           double permanent) {
  const double differences[] = {a.x - c.x, b.y - c.y, a.y - c.y, b.x - c.x};
  if (permanent == 0 && zero_is_exact(differences, 0x1p-500)) return 0;
  const double minuends[] = {a.x, b.y, a.y, b.x};
  const double subtrahends[] = {c.x, c.y, c.y, c.x};
  if (expansion_path_applies(subtrahends, differences, minuends, 0x1p-450, 0x1p450)) {
    exact_calls.fetch_add(1, std::memory_order_relaxed);
    Expansion e;
    e.add_product(differences[0], differences[1]);
    e.add_product(-differences[2], differences[3]);
    return e.sign();
  }
  return exact_orient2d(a, b, c);
}

}  // namespace predicates_detail

unsigned long long exact_fallback_count() { return exact_calls.load(std::memory_order_relaxed); }

}  // namespace dgp::query
