// The registry of linked tracks. Each side's object library carries a registrar
// (track_side.cpp) that adds its table here during static initialisation, so a program
// sees exactly the sides it links, without any list to keep in sync by hand.
#include "assignment/track.h"

#include <deque>

namespace dgp {
namespace {

// A function-local static, so registrars in other translation units may run first; a
// deque, so references handed out stay valid when the other side registers later.
std::deque<Track>& registry() {
  static std::deque<Track> tracks;
  return tracks;
}

bool is_side_name(std::string_view name) { return name == "student" || name == "reference"; }

std::string linked_list() {
  std::string list;
  for (const Track& track : registry())
    list += (list.empty() ? "" : ", ") + std::string(track.name);
  return list.empty() ? "none" : list;
}

}  // namespace

void register_track(const Track& track) {
  for (const Track& known : registry())
    if (known.name == track.name) return;
  registry().push_back(track);
}

const Track& track_named(std::string_view name) {
  if (!is_side_name(name))
    throw InvalidInput("track_named: unknown track '" + std::string(name) +
                       "' (expected student or reference)");
  for (const Track& track : registry())
    if (track.name == name) return track;
  throw InvalidInput("track_named: track '" + std::string(name) +
                     "' is not linked into this program (linked: " + linked_list() + ")");
}

const Track& student_track() { return track_named("student"); }
const Track& reference_track() { return track_named("reference"); }
const Track& default_track() { return track_named(DGP_DEFAULT_TRACK); }

std::vector<std::string_view> linked_tracks() {
  std::vector<std::string_view> names;
  for (const Track& track : registry()) names.push_back(track.name);
  return names;
}

}  // namespace dgp
