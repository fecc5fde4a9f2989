# Deliberately broken reference variants (issue 4, "done means"): each row is one textual
# mutation of one reference/ file. build.cmake copies the reference into the student
# namespace, applies the row's mutation, links a runner, and the test "variants: ID loses
# points" grades it and lists the tests that caught it. A FIND text that is no longer
# (exactly once) in the reference stops configuration, so a refactor of the reference
# cannot silently turn a variant into a copy of the reference.
#
# dgp_variant(ID FILE reference/FILE ONLY glob FIND text REPLACE text WHAT description)

dgp_variant(flip_skips_set_next FILE flip.cpp ONLY "A1.flip.*"
  FIND [[  tn.set_next(h);
]] REPLACE ""
  WHAT "flip that skips one set_next (tn keeps its old next)")

dgp_variant(flip_keeps_face_halfedge FILE flip.cpp ONLY "A1.flip.*"
  FIND [[  if (f.halfedge() == hn) f.set_halfedge(h);
]] REPLACE ""
  WHAT "flip that leaves a face pointing at a halfedge it gave away")

dgp_variant(flip_refuses_nothing FILE flip.cpp ONLY "A1.flip.*"
  FIND [[if (is_flip_refused(h)) return std::nullopt;]]
  REPLACE [[if (false && is_flip_refused(h)) return std::nullopt;]]
  WHAT "flip that refuses nothing but boundary edges (rules 2-4 skipped)")

dgp_variant(flip_boundary FILE flip.cpp ONLY "A1.flip.*"
  FIND [[if (e.is_boundary()) return std::nullopt;  // (1)]]
  REPLACE [[if (false) return std::nullopt;  // (1) forgotten]]
  WHAT "flip that does not refuse a boundary edge")

dgp_variant(split_forgets_boundary FILE split.cpp ONLY "A1.split.*"
  FIND [[m.set_halfedge(t.is_boundary() ? ma : h);]]
  REPLACE [[m.set_halfedge(h);]]
  WHAT "split that forgets the boundary case (new vertex does not store its boundary halfedge)")

dgp_variant(split_not_midpoint FILE split.cpp ONLY "A1.split.*"
  FIND [[mesh.new_vertex(0.5 * (a.position() + b.position()))]]
  REPLACE [[mesh.new_vertex(0.4 * a.position() + 0.6 * b.position())]]
  WHAT "split that puts the new vertex at 60% of the edge, not the midpoint")

dgp_variant(split_one_side FILE split.cpp ONLY "A1.split.*"
  FIND [[if (cut_t) cut_quad(mesh, ma, false);]]
  REPLACE [[if (false && cut_t) cut_quad(mesh, ma, false);]]
  WHAT "split that cuts only one of the two triangles (leaves a quad)")

dgp_variant(collapse_no_link_condition FILE collapse.cpp ONLY "A1.collapse.*"
  FIND [[if (!link_condition_holds(a, b, hs.apex, ts.apex)) return true;]]
  REPLACE [[if (false && !link_condition_holds(a, b, hs.apex, ts.apex)) return true;]]
  WHAT "collapse without the link condition")

dgp_variant(collapse_keeps_endpoint FILE collapse.cpp ONLY "A1.collapse.*"
  FIND [[  b.set_position(0.5 * (a.position() + b.position()));
]] REPLACE ""
  WHAT "collapse that keeps the wrong position (b's, not the midpoint)")

dgp_variant(collapse_pinches FILE collapse.cpp ONLY "A1.collapse.*"
  FIND [[if (pinches) return true;]]
  REPLACE [[if (false && pinches) return true;]]
  WHAT "collapse that joins two boundary vertices across the interior")

dgp_variant(triangulate_off_by_one FILE faces.cpp ONLY "A1.triangulate.*"
  FIND [[while (hk.next() != last) {]]
  REPLACE [[while (hk.next().next() != last) {]]
  WHAT "triangulate off by one (the last piece stays a quad)")

dgp_variant(triangulate_no_refusal FILE faces.cpp ONLY "A1.triangulate.*"
  FIND [[if (fan_duplicates_an_edge(h0)) return std::nullopt;]]
  REPLACE [[if (false && fan_duplicates_an_edge(h0)) return std::nullopt;]]
  WHAT "triangulate that duplicates an edge instead of refusing")

dgp_variant(dissolve_boundary FILE extra.cpp ONLY "A1x.dissolve.*"
  FIND [[  if (e.is_boundary()) return std::nullopt;
  const Halfedge h = e.halfedge(), t = h.twin();
  const Face f = h.face(), g = t.face();]]
  REPLACE [[  const Halfedge h = e.halfedge(), t = h.twin();
  const Face f = h.face(), g = t.face();]]
  WHAT "dissolve that ignores the boundary rule")

dgp_variant(extrude_forgets_quad FILE extra.cpp ONLY "A1x.extrude.*"
  FIND [[  for (std::size_t i = 0; i < n; ++i) {
    // Quad i]]
  REPLACE [[  for (std::size_t i = 0; i + 1 < n; ++i) {
    // Quad i]]
  WHAT "extrude that forgets one side quad")

dgp_variant(collapse_face_boundary FILE collapse_face.cpp ONLY "A1x.collapse_face.*"
  FIND [[    if (ring.corners[i].is_boundary()) return false;
]] REPLACE ""
  WHAT "collapse_face that accepts a corner on the boundary")

# Handle choice: each "fix the halfedge of" statement, caught by the hand-made tests'
# handle-choice rounds (catalog_rounds.cpp), not only by the random ones.
dgp_variant(flip_keeps_a_halfedge FILE flip.cpp ONLY "A1.flip.*"
  FIND [[  if (a.halfedge() == h) a.set_halfedge(tn);
]] REPLACE [[  (void)a;
]]
  WHAT "flip that never updates a.halfedge()")

dgp_variant(flip_keeps_b_halfedge FILE flip.cpp ONLY "A1.flip.*"
  FIND [[  if (b.halfedge() == t) b.set_halfedge(hn);
]] REPLACE [[  (void)b;
]]
  WHAT "flip that never updates b.halfedge()")

dgp_variant(split_keeps_a_halfedge FILE split.cpp ONLY "A1.split.*"
  FIND [[  if (a.halfedge() == h) a.set_halfedge(am);  // am lies where h was, in the same face
]] REPLACE ""
  WHAT "split that forgot a.set_halfedge(...)")
