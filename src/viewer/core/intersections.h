#pragma once
// Self-intersections in the viewer: the faces to draw in the warning colour, and the search
// over the journal's steps for the one that introduced an intersection (handout A6 §7).

#include <optional>
#include <vector>

#include "mesh/mesh.h"
#include "query/self_intersection.h"
#include "viewer/core/session.h"

namespace dgp::viewer {

// The pairs of query::self_intersections, or none for a mesh whose positions are not
// finite (nothing meaningful to draw) [O(F log F) typical].
std::vector<query::FacePair> self_intersecting_pairs(const Mesh& mesh);
// The faces of those pairs, each once, sorted.
std::vector<Index> faces_of(const std::vector<query::FacePair>& pairs);

// The first step after the cursor whose mesh holds an intersecting pair (by face indices)
// that the mesh one step before did not; the session is left there and says so, or, when
// no later step has one, back where it was. Checks every later step the session has
// [O(steps * F log F)].
std::optional<std::size_t> seek_next_new_intersection(Session& session);

}  // namespace dgp::viewer
