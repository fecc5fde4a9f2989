// Protects the large-array helpers the readers and the builder size their arrays with:
// the capacity they reserve is never less than asked for, and rounds malloc's mapping up
// to whole 2 MB pages only from 1 MB up; the arrays hold what was put in them.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "mesh/big_array.h"
#include "mesh/handles.h"

using namespace dgp;

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::size_t kMallocOverhead = 32;  // what big_array.cpp leaves for malloc's header
}  // namespace

TEST_CASE("huge capacities are never smaller than asked and end on a 2 MB page",
          "[io][big_array]") {
  for (const std::size_t bytes :
       {std::size_t(0), std::size_t(1), std::size_t(4096), kHugePage / 2 - 1}) {
    CAPTURE(bytes);
    CHECK(detail::huge_capacity_bytes(bytes) == bytes);
    CHECK(detail::huge_mapping_bytes(bytes) == bytes);
  }
  for (const std::size_t bytes : {kHugePage / 2, kHugePage - kMallocOverhead, kHugePage,
                                  kHugePage + 1, std::size_t(48170000), std::size_t(3) << 30}) {
    CAPTURE(bytes);
    const std::size_t capacity = detail::huge_capacity_bytes(bytes);
    CHECK(capacity >= bytes);
    CHECK(capacity - bytes < kHugePage);
    CHECK((capacity + kMallocOverhead) % kHugePage == 0);
    const std::size_t mapping = detail::huge_mapping_bytes(bytes);
    CHECK(mapping >= bytes);
    CHECK(mapping - bytes < kHugePage);
    CHECK(mapping % kHugePage == 0);
  }
}

TEST_CASE("huge capacities leave sizes near the address space alone", "[io][big_array]") {
  CHECK(detail::huge_capacity_bytes(SIZE_MAX - 1) == SIZE_MAX - 1);
  CHECK(detail::huge_mapping_bytes(SIZE_MAX - 1) == SIZE_MAX - 1);
  std::vector<std::uint64_t> array;
  CHECK_THROWS_AS(detail::reserve_huge(array, array.max_size() + 1), std::length_error);
}

TEST_CASE("reserve_huge and assign_huge keep and set the elements", "[io][big_array]") {
  std::vector<std::uint32_t> array = {7, 8, 9};
  const std::size_t n = 3 << 20;  // 12 MB of indices
  detail::reserve_huge(array, n);
  CHECK(array.capacity() >= n);
  CHECK(array == std::vector<std::uint32_t>{7, 8, 9});
  detail::assign_huge(array, n, kNoIndex);
  REQUIRE(array.size() == n);
  std::size_t unset = 0;
  for (const std::uint32_t v : array) unset += v != kNoIndex;
  CHECK(unset == 0);
  detail::assign_huge(array, 5, std::uint32_t(1));
  CHECK(array == std::vector<std::uint32_t>(5, 1));
}
