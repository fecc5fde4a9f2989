#pragma once
// Part A6's judge (a6_queries_judge*.cpp): answers against the framework's own queries.

#include <filesystem>
#include <string>
#include <vector>

#include "grader/catalog.h"
#include "grader/judge.h"
#include "grader/parts/a6_queries.h"
#include "query/self_intersection.h"

namespace dgp::grader {

// A6: each answer against the framework's own queries (src/query), in order, stopping at the
// first wrong one: closest points by distance within 1e-9 of the relevant bounding-box
// diagonal and lying on the face returned; ray hits equal but where the framework flags a
// hit as near an edge; the BVH by bvh_problems() [O(items log F + F)].
Verdict judge_queries(const TestCase& test, const Mesh& input, const std::vector<QueryItem>& items,
                      const QueriesResult& yours);

// Every problem of `bvh` as a BVH of `mesh` (empty: valid in the sense of handout A6 §4):
// each node reached once from the root, boxes inside their parent's and holding their
// leaves' corners, leaves of 1 to 8 faces, every face in exactly one leaf [O(nodes + F)].
std::vector<std::string> bvh_problems(const Mesh& mesh, const ReportedBvh& bvh);

// §7 (parts/a6_queries_judge_intersect.cpp), "" when right: triangles_intersect's answer
// to a TrianglePair item against the framework's exact test; the face pairs reported
// against the framework's self_intersections (each once, smaller face first, sorted).
std::string triangle_pair_problem(const QueryItem& q, const QueryAnswer& a);
std::string face_pairs_problem(const std::vector<std::array<Index, 2>>& yours,
                               const std::vector<query::FacePair>& want);

// Speed-up (parts/a6_queries_speedup.cpp): `test`'s naive queries and as many BVH queries
// (the BVH built once per run) in separate runs of `runner` in subfolders of `folder`
// (which holds input.obj), each checked like any query test; then naive over BVH CPU time
// per query must be at least the test's min_speedup.
Verdict run_and_judge_speedup(const TestCase& test, const std::filesystem::path& runner,
                              const std::string& track, const std::filesystem::path& folder,
                              const Mesh& input);

}  // namespace dgp::grader
