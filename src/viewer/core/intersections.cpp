// Self-intersections in the viewer (intersections.h).

#include "viewer/core/intersections.h"

#include <algorithm>
#include <set>
#include <string>
#include <utility>

#include "mesh/errors.h"

namespace dgp::viewer {
namespace {

using PairSet = std::set<std::pair<Index, Index>>;

PairSet pair_set(const Mesh& mesh) {
  PairSet pairs;
  for (const query::FacePair& p : self_intersecting_pairs(mesh)) pairs.insert({p.a, p.b});
  return pairs;
}

}  // namespace

std::vector<query::FacePair> self_intersecting_pairs(const Mesh& mesh) {
  try {
    return query::self_intersections(mesh);
  } catch (const InvalidInput&) {
    return {};  // non-finite positions
  }
}

std::vector<Index> faces_of(const std::vector<query::FacePair>& pairs) {
  std::vector<Index> faces;
  for (const query::FacePair& p : pairs) faces.insert(faces.end(), {p.a, p.b});
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

std::optional<std::size_t> seek_next_new_intersection(Session& session) {
  const std::size_t start = session.cursor();
  PairSet before = pair_set(session.mesh());
  for (std::size_t k = start + 1; k <= session.steps(); ++k) {
    session.seek(k);
    PairSet now = pair_set(session.mesh());
    const auto fresh =
        std::find_if(now.begin(), now.end(), [&](const auto& pair) { return !before.count(pair); });
    if (fresh != now.end()) {
      session.say(MessageLevel::Warning,
                  "step " + std::to_string(k) + " introduces an intersection: faces f" +
                      std::to_string(fresh->first) + " and f" + std::to_string(fresh->second) +
                      " (" + std::to_string(now.size()) + " intersecting pairs)");
      return k;
    }
    before = std::move(now);
  }
  session.seek(start);
  session.say(MessageLevel::Info,
              "no step after " + std::to_string(start) + " introduces an intersection");
  return std::nullopt;
}

}  // namespace dgp::viewer
