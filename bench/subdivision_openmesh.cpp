// OpenMesh's side of the subdivision benchmark (bench/subdivision_run.sh):
//   dgp_bench_subdivision_openmesh loop|catmull_clark FILE
// reads FILE with OpenMesh::IO::read_mesh (double points and normals: TriMesh for LoopT, PolyMesh
// for CatmullClarkT), runs one level and prints the same JSON line as dgp_bench_subdivision_ours.
//   dgp_bench_subdivision_openmesh make IN OUT
// writes one level of LoopT on IN to OUT (how the benchmark makes its 200k-face input).
// Exit 1 when OpenMesh fails.
#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>
#include <sys/resource.h>
#include <type_traits>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>

namespace {

// Double points and normals: LoopT sums positions through vector_cast<Normal>, so float
// normals would make it convert every point to float and back (ours computes in double).
struct Traits : OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<Traits>;

long peak_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // KiB on Linux
}

double cpu_seconds() {  // user + system time of this process
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

template <class Mesh, class Subdivider>
int run(const char* file) {
  Mesh mesh;
  if (!OpenMesh::IO::read_mesh(mesh, file)) {
    std::cerr << file << ": OpenMesh could not read it\n";
    return 1;
  }
  const std::size_t faces_in = mesh.n_faces();
  Subdivider subdivider;
  if constexpr (std::is_same_v<Mesh, TriMesh>) {
    // LoopT's table of weights covers valences below 50 and is indexed unchecked.
    std::size_t valence = 0;
    for (auto v : mesh.vertices()) valence = std::max<std::size_t>(valence, mesh.valence(v));
    subdivider.init_weights(std::max<std::size_t>(valence + 1, 50));
  }
  const long baseline = peak_kib();
  const double cpu_start = cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  {
    if (!subdivider(mesh, 1)) {
      std::cerr << file << ": the OpenMesh subdivider failed\n";
      return 1;
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "{\"seconds\": " << seconds << ", \"cpu_seconds\": " << cpu_seconds() - cpu_start
            << ", \"baseline_kib\": " << baseline << ", \"peak_kib\": " << peak_kib()
            << ", \"faces_in\": " << faces_in << ", \"faces_out\": " << mesh.n_faces() << "}\n";
  return 0;
}

int make(const char* in, const char* out) {
  TriMesh mesh;
  if (!OpenMesh::IO::read_mesh(mesh, in)) return std::cerr << in << ": unreadable\n", 1;
  OpenMesh::Subdivider::Uniform::LoopT<TriMesh, double> loop;
  if (!loop(mesh, 1)) return std::cerr << in << ": LoopT failed\n", 1;
  OpenMesh::IO::Options options;
  options += OpenMesh::IO::Options::Binary;  // float coordinates: both sides read the same values
  if (!OpenMesh::IO::write_mesh(mesh, out, options, 17))
    return std::cerr << out << ": OpenMesh could not write it\n", 1;
  std::cout << out << ": " << mesh.n_vertices() << " vertices, " << mesh.n_faces() << " faces\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  using namespace OpenMesh::Subdivider::Uniform;
  if (mode == "make" && argc == 4) return make(argv[2], argv[3]);
  if (mode == "loop" && argc == 3) return run<TriMesh, LoopT<TriMesh, double>>(argv[2]);
  if (mode == "catmull_clark" && argc == 3)
    return run<PolyMesh, CatmullClarkT<PolyMesh, double>>(argv[2]);
  std::cerr << "usage: dgp_bench_subdivision_openmesh loop|catmull_clark FILE\n"
               "       dgp_bench_subdivision_openmesh make IN OUT\n";
  return 2;
}
