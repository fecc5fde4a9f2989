// Protects the two-thread use: a Reader seeking its own copy while the writer commits,
// touched() for incremental viewers, attaching as the only observer, and seek speed.
#include <atomic>
#include <chrono>
#include <random>
#include <thread>

#include <catch2/catch.hpp>

#include "journal/journal.h"
#include "journal_test_support.h"
#include "mesh/errors.h"

using namespace dgp;
using namespace dgp::test;

TEST_CASE("a reader seeks in another thread while the writer commits", "[journal][thread]") {
  // The writer records run A (300 steps), goes back to step 200 and records run B (150
  // steps), dropping A's last 100. The expected states are computed first, without a journal.
  const std::uint64_t seed = 21;
  INFO("seed " << seed);
  const Mesh start = grid_mesh(8, 8);
  Mesh scratch = start;
  std::vector<State> a{state_of(scratch)};
  for (State& s : run_random(scratch, nullptr, seed, 200, true)) a.push_back(std::move(s));
  Mesh fork = scratch;
  for (State& s : run_random(scratch, nullptr, seed + 1, 100, true)) a.push_back(std::move(s));
  const std::vector<State> b = run_random(fork, nullptr, seed + 2, 150, true);  // steps 201..350

  Mesh m = start;
  Journal journal(m);
  std::atomic<bool> done{false};
  std::size_t seeks = 0, mismatches = 0;
  bool final_ok = false;
  std::thread reader_thread([&] {  // no Catch2 assertions here: they are not thread-safe
    Journal::Reader reader(journal);
    std::mt19937_64 rng(seed);
    auto check = [&] {
      const std::size_t k = reader.cursor();
      const State s = state_of(reader.mesh());
      const bool ok = (k <= 300 && s == a[k]) || (k > 200 && k <= 350 && s == b[k - 201]);
      mismatches += !ok;
      ++seeks;
    };
    while (!done.load()) {
      const std::size_t n = reader.available(), r = rng() % 4;
      if (r == 0) reader.seek(n);
      if (r == 1) reader.seek(rng() % (n + 1));
      if (r == 2) reader.next(StepKind::Phase);
      if (r == 3) reader.previous(StepKind::Operation);
      mismatches += journal.bytes() == 0 && n > 0;
      check();
    }
    reader.seek(std::size_t(-1));
    check();
    final_ok = reader.cursor() == 350 && state_of(reader.mesh()) == b.back();
  });
  const auto pause = [] { std::this_thread::sleep_for(std::chrono::microseconds(40)); };
  run_random(m, &journal, seed, 200, true, pause);
  run_random(m, &journal, seed + 1, 100, true, pause);
  journal.seek(200);
  run_random(m, &journal, seed + 2, 150, true, pause);
  done = true;
  reader_thread.join();
  CHECK(state_of(m) == b.back());
  CHECK(journal.size() == 350);
  CHECK(seeks > 1);
  CHECK(mismatches == 0);
  CHECK(final_ok);
}

TEST_CASE("a reader's touched() lists each rewritten element once", "[journal][touched]") {
  Mesh m = grid_mesh(3, 3);
  Journal journal(m);
  m.vertex(5).set_position({1, 1, 1});
  m.vertex(5).set_position({2, 1, 1});
  journal.commit("move", StepKind::Operation);
  REQUIRE(flip(m.edge(8)));
  journal.commit("flip", StepKind::Operation);
  const Index ear = add_ear(m, m.boundary_loops().at(0)).index();
  journal.commit("ear", StepKind::Operation);

  using Refs = std::vector<ElementRef>;
  const auto less = [](ElementRef x, ElementRef y) {
    return std::pair(int(x.kind), x.index) < std::pair(int(y.kind), y.index);
  };
  const auto sorted = [&](Refs refs) { return std::sort(refs.begin(), refs.end(), less), refs; };
  // The distinct elements of the given steps' images that exist in `mesh`.
  const auto expected = [&](std::initializer_list<std::size_t> steps, const Mesh& mesh) {
    Refs refs;
    auto add = [&](ElementKind kind, Index i) {
      if (i < mesh.slots(kind)) refs.push_back({kind, i});
    };
    for (std::size_t k : steps) {
      const StepDelta& d = journal.step(k)->delta;
      for (const auto& image : d.halfedges()) add(ElementKind::Halfedge, image.index);
      for (const auto& image : d.vertices()) add(ElementKind::Vertex, image.index);
      for (const auto& image : d.faces()) add(ElementKind::Face, image.index);
    }
    refs = sorted(refs);
    refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
    return refs;
  };
  Journal::Reader reader(journal);
  reader.seek(1);
  CHECK(reader.touched() == Refs{{ElementKind::Vertex, 5}});
  reader.seek(3);
  CHECK(sorted(reader.touched()) == expected({2, 3}, reader.mesh()));
  CHECK(std::count(reader.touched().begin(), reader.touched().end(),
                   ElementRef{ElementKind::Vertex, ear}) == 1);
  reader.seek(0);
  CHECK(sorted(reader.touched()) == expected({1, 2, 3}, reader.mesh()));
  for (ElementRef e : reader.touched()) CHECK(e.index < reader.mesh().slots(e.kind));
  reader.seek(0);
  CHECK(reader.touched().empty());
}

TEST_CASE("a journal attaches as the mesh's only observer and detaches", "[journal][attach]") {
  Mesh m = grid_mesh(1, 1);
  {
    Journal journal(m);
    CHECK(m.observer() == &journal);
    CHECK_THROWS_AS(Journal(m), InvalidInput);
    CHECK(m.observer() == &journal);
  }
  CHECK(m.observer() == nullptr);
  Journal again(m);
  CHECK(m.observer() == &again);
}

// Hidden: run with `journal_test "[.slow]"`, ideally in a release build.

TEST_CASE("seeking 10,000 steps back and forth on a 100k-face mesh", "[journal][.slow]") {
  using Clock = std::chrono::steady_clock;
  const auto ms_since = [](Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  const Mesh start = grid_mesh(224, 224);
  constexpr int kSteps = 10'000;
  // The same seeded random flips without and with a journal: the recording overhead.
  const auto run = [&](Mesh& m, Journal* journal) {
    std::mt19937_64 rng(5);
    const auto t0 = Clock::now();
    for (int k = 0; k < kSteps;) {
      const Index e = Index(rng() % m.edge_slots());
      if (!flip(m.edge(e))) continue;
      ++k;
      if (journal) journal->commit("flip", StepKind::Operation, {{ElementKind::Edge, e}});
    }
    return ms_since(t0);
  };
  Mesh plain = start, m = start;
  const double plain_ms = run(plain, nullptr);
  Journal journal(m);
  const double recorded_ms = run(m, &journal);
  const State end = state_of(m), initial = state_of(start);
  REQUIRE(end == state_of(plain));

  auto t0 = Clock::now();
  journal.seek(0);
  const double writer_back = ms_since(t0);
  t0 = Clock::now();
  journal.seek(kSteps);
  const double writer_forth = ms_since(t0);
  CHECK(state_of(m) == end);
  Journal::Reader reader(journal);
  reader.seek(kSteps);  // first seek also copies the step list
  t0 = Clock::now();
  reader.seek(0);
  const double reader_back = ms_since(t0);
  CHECK(state_of(reader.mesh()) == initial);
  t0 = Clock::now();
  reader.seek(kSteps);
  const double reader_forth = ms_since(t0);
  CHECK(state_of(reader.mesh()) == end);
  WARN("flips: " << plain_ms << " ms plain, " << recorded_ms << " ms recorded; journal "
                 << journal.bytes() / 1024 << " KiB; writer seek back " << writer_back
                 << " ms, forth " << writer_forth << " ms; reader back " << reader_back
                 << " ms, forth " << reader_forth << " ms (" << reader.touched().size()
                 << " touched)");
#if defined(NDEBUG) && !defined(DGP_CHECKED) && !defined(__SANITIZE_ADDRESS__)
  CHECK(writer_back + writer_forth < 50.0);
  CHECK(reader_back + reader_forth < 50.0);
#endif
}
