// The judge of A6 §7 (extra credit): intersection answers against the framework's exact
// ones (src/query/triangle_intersection.h, self_intersection.h).

#include <algorithm>
#include <set>

#include "grader/parts/a6_queries_judge.h"
#include "query/triangle_intersection.h"

namespace dgp::grader {
namespace {

std::string pair_text(const std::array<Index, 2>& pair) {
  return "(" + std::to_string(pair[0]) + ", " + std::to_string(pair[1]) + ")";
}

}  // namespace

std::string triangle_pair_problem(const QueryItem& q, const QueryAnswer& a) {
  const bool want = query::triangles_intersect(q.a, q.b, q.c, q.q0, q.q1, q.q2);
  if (a.hit == want) return "";
  return want ? "returned false, but they share a point" : "returned true, but they share no point";
}

std::string face_pairs_problem(const std::vector<std::array<Index, 2>>& yours,
                               const std::vector<query::FacePair>& want) {
  std::set<std::array<Index, 2>> expected;
  for (const query::FacePair& p : want) expected.insert({p.a, p.b});
  std::set<std::array<Index, 2>> seen;
  for (const std::array<Index, 2>& pair : yours) {
    if (pair[0] >= pair[1]) return "reported " + pair_text(pair) + ": the smaller face comes first";
    if (!seen.insert(pair).second) return "reported " + pair_text(pair) + " twice";
    if (!expected.count(pair))
      return "reported faces " + pair_text(pair) + ", which do not intersect (" +
             std::to_string(yours.size()) + " pairs reported, " + std::to_string(want.size()) +
             " expected)";
  }
  for (const std::array<Index, 2>& pair : expected) {
    if (!seen.count(pair))
      return "missed faces " + pair_text(pair) + ", which intersect (" +
             std::to_string(yours.size()) + " pairs reported, " + std::to_string(want.size()) +
             " expected)";
  }
  if (!std::is_sorted(yours.begin(), yours.end())) return "the right pairs, but not sorted";
  return "";
}

}  // namespace dgp::grader
