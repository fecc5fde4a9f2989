#pragma once
// The raw mesh dump: every halfedge, vertex and face record and every position, erased
// slots included, exactly as the arrays hold them. The runner writes it; the judge rebuilds
// the mesh with restore_* raw writes and runs its own validate() on it, so even a mesh whose
// invariants the student broke can be read back and diagnosed.
//
// Layout (host byte order; runner and judge run on one machine): the 8 bytes "DGPRAW01",
// then vertex, edge and face slot counts (uint64 each), then 2E halfedge records (next,
// prev, vertex, face: uint32 each), V vertex records (halfedge uint32, x y z float64),
// F face records (halfedge uint32).

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "mesh/mesh.h"

namespace dgp::grader {

// \throw IOError naming the file [O(V + H + F)].
void write_raw_dump(const Mesh& mesh, const std::filesystem::path& path);
// The dump's bytes, as write_raw_dump writes them [O(V + H + F)].
std::string raw_dump_bytes(const Mesh& mesh);

// Reads a dump written by untrusted code. The counts are checked against the file size
// (which must match exactly) and against `max_bytes` before anything is allocated; the
// records themselves are not checked (that is validate()'s job). \throw IOError naming the
// file and the problem [O(file size)].
Mesh read_raw_dump(const std::filesystem::path& path, std::size_t max_bytes = std::size_t{1} << 30);
// The same from bytes already read (bounded by the caller); `name` is for messages.
Mesh raw_dump_from_bytes(std::string_view bytes, const std::string& name);

// True when both meshes hold the same slots with the same records and positions, bit for
// bit [O(V + H + F)].
bool same_raw_records(const Mesh& a, const Mesh& b);

// The first difference between `before` and `after` in words ("the mesh has 2 more edge
// slots", "h12's next changed from h14 to h40"), or "" when they are the same.
std::string first_raw_difference(const Mesh& before, const Mesh& after);

}  // namespace dgp::grader
