// OpenMesh's side of the I/O benchmark (bench/io_run.sh), as a whole process like
// `dgp validate` and `dgp convert`:
//   dgp_bench_io_openmesh FILE        OpenMesh::IO::read_mesh into a TriMesh_ArrayKernelT
//   dgp_bench_io_openmesh IN OUT      read_mesh, then write_mesh (binary for .ply)
// It prints the element counts; exit 1 when OpenMesh fails.
#include <iostream>
#include <string>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::cerr << "usage: dgp_bench_io_openmesh FILE [OUT]\n";
    return 2;
  }
  OpenMesh::TriMesh_ArrayKernelT<> mesh;
  if (!OpenMesh::IO::read_mesh(mesh, argv[1])) {
    std::cerr << argv[1] << ": OpenMesh could not read it\n";
    return 1;
  }
  std::cout << argv[1] << ": " << mesh.n_vertices() << " vertices, " << mesh.n_edges() << " edges, "
            << mesh.n_faces() << " faces\n";
  if (argc == 3) {
    const std::string out = argv[2];
    OpenMesh::IO::Options options;
    if (out.ends_with(".ply")) options += OpenMesh::IO::Options::Binary;
    if (!OpenMesh::IO::write_mesh(mesh, out, options)) {
      std::cerr << out << ": OpenMesh could not write it\n";
      return 1;
    }
  }
  return 0;
}
