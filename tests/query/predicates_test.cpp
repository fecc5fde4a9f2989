// Protects the exact predicates (src/query/predicates.h): their signs equal an independent
// exact evaluation in GMP rationals on inputs that defeat plain doubles (near-collinear and
// near-coplanar points, huge and tiny magnitudes), and the filter decides generic inputs
// without the exact path.
#include "query/predicates.h"

#include <cmath>
#include <gmpxx.h>
#include <random>

#include <catch2/catch.hpp>

using namespace dgp::query;

namespace {

int rational_orient2d(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  const mpq_class det = (mpq_class(b.x) - a.x) * (mpq_class(c.y) - a.y) -
                        (mpq_class(b.y) - a.y) * (mpq_class(c.x) - a.x);
  return sgn(det);
}

int rational_orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                      const glm::dvec3& d) {
  const mpq_class bx = mpq_class(b.x) - a.x, by = mpq_class(b.y) - a.y, bz = mpq_class(b.z) - a.z;
  const mpq_class cx = mpq_class(c.x) - a.x, cy = mpq_class(c.y) - a.y, cz = mpq_class(c.z) - a.z;
  const mpq_class dx = mpq_class(d.x) - a.x, dy = mpq_class(d.y) - a.y, dz = mpq_class(d.z) - a.z;
  return sgn(dx * (by * cz - bz * cy) + dy * (bz * cx - bx * cz) + dz * (bx * cy - by * cx));
}

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * (double(rng() >> 11) * 0x1.0p-53);
}

}  // namespace

TEST_CASE("orient3d and orient2d: signs of plain configurations", "[predicates]") {
  const glm::dvec3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0};
  CHECK(orient3d(o, x, y, {0, 0, 1}) == 1);  // the side (b - a) x (c - a) points to
  CHECK(orient3d(o, x, y, {0, 0, -1}) == -1);
  CHECK(orient3d(o, x, y, {5, -3, 0}) == 0);
  CHECK(orient3d(o, o, y, {1, 2, 3}) == 0);
  CHECK(orient2d({0, 0}, {1, 0}, {0, 1}) == 1);
  CHECK(orient2d({0, 0}, {0, 1}, {1, 0}) == -1);
  CHECK(orient2d({0, 0}, {1, 1}, {3, 3}) == 0);
}

TEST_CASE("orient2d: exact near a line where doubles get it wrong", "[predicates]") {
  // Shewchuk's example: points within a few ulps of the line y = x through (12, 12), (24, 24).
  int disagreements_with_doubles = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const glm::dvec2 p{0.5 + i * 0x1p-53, 0.5 + j * 0x1p-53}, q{12, 12}, r{24, 24};
      INFO("i " << i << " j " << j);
      const int exact = rational_orient2d(p, q, r);
      REQUIRE(orient2d(p, q, r) == exact);
      const double naive = (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
      disagreements_with_doubles += ((naive > 0) - (naive < 0)) != exact;
    }
  CHECK(disagreements_with_doubles > 0);  // the inputs do defeat the plain formula
}

TEST_CASE("orient3d: exact near a plane, with huge and tiny magnitudes", "[predicates]") {
  const std::uint64_t seed = GENERATE(1u, 2u, 3u);
  const double scale = GENERATE(1.0, 1e-300, 1e300, 0x1p-1060);
  std::mt19937_64 rng(seed);
  INFO("seed " << seed << " scale " << scale);
  for (int k = 0; k < 300; ++k) {
    const glm::dvec3 a{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
    const glm::dvec3 b{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
    const glm::dvec3 c{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
    // d on the plane up to rounding, then nudged by a few ulps.
    const double s = uniform(rng, -2, 2), t = uniform(rng, -2, 2);
    glm::dvec3 d = a + s * (b - a) + t * (c - a);
    d.z = std::nextafter(d.z, (k % 3 == 0) ? 2.0 : (k % 3 == 1) ? -2.0 : d.z);
    const glm::dvec3 sa = a * scale, sb = b * scale, sc = c * scale, sd = d * scale;
    INFO("case " << k);
    REQUIRE(orient3d(sa, sb, sc, sd) == rational_orient3d(sa, sb, sc, sd));
    REQUIRE(orient3d(sb, sa, sc, sd) == -rational_orient3d(sa, sb, sc, sd));
  }
}

TEST_CASE("orient3d: a flat grid is zero without the exact path", "[predicates]") {
  const unsigned long long before = exact_fallback_count();
  CHECK(orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {3, 7, 0}) == 0);
  CHECK(orient3d({0, 0, 2}, {1, 0, 2}, {1, 1, 2}, {0.25, 0.5, 2}) == 0);
  CHECK(orient3d({0.1, 0.2, 0.3}, {1.7, -0.2, 0.9}, {0.4, 1.1, -0.6}, {2, 2, 2}) != 0);
  CHECK(exact_fallback_count() == before);
}

TEST_CASE("orient3d and orient2d: exact on coplanar points whose differences are exact",
          "[predicates]") {
  // Coordinates in [1, 2): every difference is exact (Sterbenz), the expansion path's case.
  const std::uint64_t seed = GENERATE(4u, 5u);
  std::mt19937_64 rng(seed);
  INFO("seed " << seed);
  int zeros = 0;
  for (int k = 0; k < 2000; ++k) {
    const glm::dvec3 a{uniform(rng, 1, 2), uniform(rng, 1, 2), uniform(rng, 1, 2)};
    const glm::dvec3 b{uniform(rng, 1, 2), uniform(rng, 1, 2), uniform(rng, 1, 2)};
    const glm::dvec3 c{uniform(rng, 1, 2), uniform(rng, 1, 2), uniform(rng, 1, 2)};
    const double s = uniform(rng, 0, 0.3), t = uniform(rng, 0, 0.3);
    glm::dvec3 d = a + s * (b - a) + t * (c - a);
    if (k % 2) d.y = std::nextafter(d.y, 0.0);
    if (k % 5 == 0) d = k % 3 ? a : b;  // exactly coplanar (a repeated corner)
    INFO("case " << k);
    const int exact = rational_orient3d(a, b, c, d);
    REQUIRE(orient3d(a, b, c, d) == exact);
    REQUIRE(orient3d(c, a, b, d) == exact);
    zeros += exact == 0;
    const glm::dvec2 p{a.x, a.y}, q{b.x, b.y}, r{d.x, d.x + (d.y - d.x) * 0x1p-40};
    REQUIRE(orient2d(p, q, r) == rational_orient2d(p, q, r));
    REQUIRE(orient2d(p, q, p + 0.5 * (q - p)) == rational_orient2d(p, q, p + 0.5 * (q - p)));
  }
  CHECK(zeros >= 400);
}
