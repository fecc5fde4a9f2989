// Writes the I/O benchmark's mesh, the seeded grid1M of datasets.h (1,002,528 triangles,
// 502,681 vertices), as DIR/grid1M.off, DIR/grid1M.obj and DIR/grid1M.ply (binary), so the
// benchmark data is generated when it runs instead of being stored.
#include <exception>
#include <iostream>
#include <string>

#include "datasets.h"
#include "mesh/io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: dgp_bench_io_make DIR\n";
    return 2;
  }
  try {
    const dgp::PolygonSoup soup = dgp::bench::jittered_grid_soup(708, 20240601);
    for (const char* ext : {".off", ".obj", ".ply"}) {
      dgp::write_soup(soup, std::string(argv[1]) + "/grid1M" + ext);
    }
  } catch (const std::exception& error) {
    std::cerr << "dgp_bench_io_make: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
