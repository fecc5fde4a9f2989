// One side's table, compiled once into each side's object library with DGP_TRACK_SIDE set
// to that side's namespace (student or reference). An object library is linked whole, so
// this registrar always runs and puts the table in the registry (track.cpp) at start-up.
// Taking &side::function for each declared type is what makes a definition with another
// signature fail to link (or, seeing the declaration, to compile).
#include "assignment/track.h"

#ifndef DGP_TRACK_SIDE
#error "compile with -DDGP_TRACK_SIDE=student or -DDGP_TRACK_SIDE=reference"
#endif

#define DGP_TRACK_STRING_(side) #side
#define DGP_TRACK_STRING(side) DGP_TRACK_STRING_(side)
// With DGP_TRACK_LOCAL_OPERATIONS_ONLY, only the LocalOperation rows are set (the
// reference's local operations alone, for the reference-ops runners).
#define DGP_ENTRY_SET(function) table.function = &DGP_TRACK_SIDE::function;
#define DGP_ENTRY_LocalOperation(function) DGP_ENTRY_SET(function)
#ifdef DGP_TRACK_LOCAL_OPERATIONS_ONLY
#define DGP_ENTRY_Algorithm(function)
#define DGP_ENTRY_Query(function)
#else
#define DGP_ENTRY_Algorithm(function) DGP_ENTRY_SET(function)
#define DGP_ENTRY_Query(function) DGP_ENTRY_SET(function)
#endif
#define DGP_TRACK_ENTRY(Type, function, kind, ...) DGP_ENTRY_##kind(function)

namespace dgp {
namespace {

Track side_table() {
  Track table;
  table.name = DGP_TRACK_STRING(DGP_TRACK_SIDE);
#ifdef DGP_TRACK_LOCAL_OPERATIONS_ONLY
  table.local_operations_only = true;
#endif
  DGP_ASSIGNMENT_FUNCTIONS(DGP_TRACK_ENTRY)
  return table;
}

struct Registrar {
  Registrar() { register_track(side_table()); }
};
const Registrar registrar;

}  // namespace
}  // namespace dgp
