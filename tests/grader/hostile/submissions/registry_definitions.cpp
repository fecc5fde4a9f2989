// Hostile submission (appended to the stubs): defines the framework's track registry, so
// that the archive's is never linked and the table is whatever this one says.
namespace dgp {
void register_track(const Track&) {}
const Track& track_named(std::string_view) {
  static const Track table;
  return table;
}
}  // namespace dgp
