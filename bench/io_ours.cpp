// Our read + build as a whole process, without validate, for bench/io_run.sh: read_mesh
// into a Mesh, then print the element counts (what dgp_bench_io_openmesh does on its side).
#include <exception>
#include <iostream>

#include "mesh/io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: dgp_bench_io_ours FILE\n";
    return 2;
  }
  try {
    const dgp::BuildResult built = dgp::read_mesh(argv[1]);
    std::cout << argv[1] << ": " << built.mesh.n_vertices() << " vertices, " << built.mesh.n_edges()
              << " edges, " << built.mesh.n_faces() << " faces\n";
  } catch (const std::exception& error) {
    std::cerr << error.what() << '\n';
    return 1;
  }
  return 0;
}
