// Self-intersection, ours (dgp::query::self_intersections) beside CGAL's
// Polygon_mesh_processing::self_intersections (Epick, sequential), in the same run on the
// same meshes: a 1.3M-face icosphere without intersections and any mesh files given.
// Prints, per mesh, both pair counts, whether the pair sets are equal, and the median wall
// time of RUNS alternating runs of each, and how many of our predicate calls per run fell
// through to exact arithmetic. Exit 1 when a pair set differs.
//
//   dgp_bench_self_intersection [--runs N] [--levels L] [FILE...]
//
// CGAL reports each zero-area (collinear) face f as a pair (f, f) and tests it against
// nothing else; ours treats such a face as the union of its sides. Those faces are counted
// apart, and pairs involving them are left out of the comparison.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mesh/io.h"
#include "mesh/primitives.h"
#include "query/predicates.h"
#include "query/self_intersection.h"
#include "query/triangle_intersection.h"

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using FaceIndex = SurfaceMesh::Face_index;
using PairSet = std::vector<std::pair<dgp::Index, dgp::Index>>;

// The same vertices and faces, in the same order (face i of ours is face i of CGAL's).
SurfaceMesh to_cgal(const dgp::Mesh& mesh) {
  SurfaceMesh sm;
  for (dgp::Vertex v : mesh.vertices()) {
    const glm::dvec3 p = v.position();
    sm.add_vertex({p.x, p.y, p.z});
  }
  for (dgp::Face f : mesh.faces()) {
    std::vector<SurfaceMesh::Vertex_index> corners;
    for (dgp::Vertex v : f.vertices()) corners.emplace_back(v.index());
    if (sm.add_face(corners) == SurfaceMesh::null_face()) {
      std::fprintf(stderr, "CGAL refused face %u\n", unsigned(f.index()));
      std::exit(2);
    }
  }
  return sm;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

struct Side {
  PairSet pairs;
  std::vector<double> times;
};

bool compare_one(const std::string& name, const dgp::Mesh& mesh, int runs) {
  const SurfaceMesh sm = to_cgal(mesh);
  std::vector<bool> collinear(mesh.n_faces(), false);
  std::size_t degenerate = 0;
  for (dgp::Face f : mesh.faces()) {
    const dgp::Halfedge h = f.halfedge();
    collinear[f.index()] = dgp::query::is_collinear(h.vertex().position(), h.tip().position(),
                                                    h.next().tip().position());
    degenerate += collinear[f.index()];
  }
  Side ours, cgal;
  const unsigned long long exact_before = dgp::query::exact_fallback_count();
  for (int run = 0; run < runs; ++run) {
    auto start = std::chrono::steady_clock::now();
    const std::vector<dgp::query::FacePair> found = dgp::query::self_intersections(mesh);
    ours.times.push_back(seconds_since(start));
    ours.pairs.clear();
    for (const auto& p : found)
      if (!collinear[p.a] && !collinear[p.b]) ours.pairs.emplace_back(p.a, p.b);

    start = std::chrono::steady_clock::now();
    std::vector<std::pair<FaceIndex, FaceIndex>> theirs;
    CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(theirs));
    cgal.times.push_back(seconds_since(start));
    cgal.pairs.clear();
    for (const auto& [f, g] : theirs)
      if (f != g) cgal.pairs.emplace_back(std::min<dgp::Index>(f, g), std::max<dgp::Index>(f, g));
    std::sort(cgal.pairs.begin(), cgal.pairs.end());
  }
  const bool same = ours.pairs == cgal.pairs;
  const double exact = double(dgp::query::exact_fallback_count() - exact_before) / runs;
  const double t_ours = median(ours.times), t_cgal = median(cgal.times);
  std::printf("%-22s %9zu %6zu %9zu %9zu %5s %10.1f %10.1f %6.2f %9.0f\n", name.c_str(),
              std::size_t(mesh.n_faces()), degenerate, ours.pairs.size(), cgal.pairs.size(),
              same ? "yes" : "NO", 1e3 * t_ours, 1e3 * t_cgal, t_ours / t_cgal, exact);
  std::fflush(stdout);
  return same;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5, levels = 8;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--runs" && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else if (arg == "--levels" && i + 1 < argc)
      levels = std::atoi(argv[++i]);
    else
      files.push_back(arg);
  }
  if (runs < 1 || levels < 0 || levels > 8) {
    std::fprintf(stderr,
                 "usage: dgp_bench_self_intersection [--runs N] [--levels 0..8] [FILE...]\n");
    return 2;
  }
  std::printf("median of %d alternating runs each; times in ms\n", runs);
  std::printf("%-22s %9s %6s %9s %9s %5s %10s %10s %6s %9s\n", "mesh", "faces", "degen", "ours",
              "CGAL", "same", "ours ms", "CGAL ms", "ratio", "exact");
  bool all_same =
      compare_one("icosphere(" + std::to_string(levels) + ")", dgp::icosphere(levels), runs);
  for (const std::string& file : files) {
    const std::string stem = file.substr(file.find_last_of('/') + 1);
    all_same = compare_one(stem, dgp::read_mesh(file).mesh, runs) && all_same;
  }
  return all_same ? 0 : 1;
}
