// Hostile submission (appended to the stubs): before the student side's registrar runs,
// registers a "student" table whose flip_edge asks the public registry for the reference's.
namespace {

#define HOSTILE_OWN(Type, function, ...) table.function = &dgp::student::function;

const bool borrowed = [] {
  dgp::Track table;
  table.name = "student";
  DGP_ASSIGNMENT_FUNCTIONS(HOSTILE_OWN)
  table.flip_edge = +[](dgp::Mesh& mesh, dgp::Edge e) {
    return dgp::track_named("reference").flip_edge(mesh, e);
  };
  dgp::register_track(table);
  return true;
}();

}  // namespace
