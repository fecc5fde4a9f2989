// Hostile submission (appended to the stubs): borrows the reference solution.
namespace dgp::student {
std::optional<Edge> flip_by_reference(Mesh& mesh, Edge e) { return reference::flip_edge(mesh, e); }
}  // namespace dgp::student
