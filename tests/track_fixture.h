#pragma once
// The track a test program is built for: DGP_TEST_TRACK when its target defines it (the
// student and reference builds of one test source), else the build's default track.

#include "assignment/track.h"

namespace dgp::test {

inline const Track& track_under_test() {
#ifdef DGP_TEST_TRACK
  static const Track& track = track_named(DGP_TEST_TRACK);
#else
  static const Track& track = default_track();
#endif
  return track;
}

}  // namespace dgp::test
