#include "mesh/big_array.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <malloc.h>
#include <sys/mman.h>

namespace dgp::detail {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
// MADV_COLLAPSE (Linux 6.1), which glibc's headers do not name yet; older kernels refuse it.
constexpr int kCollapse = 25;

// glibc maps a block of n bytes as n + 24 rounded up to whole pages, 16 of them before it.
constexpr std::size_t kMallocOverhead = 32;

// The largest block asked for inside a MappedLargeBlocks scope, and the scopes open.
std::atomic<std::size_t> largest_block{0};
std::atomic<int> open_scopes{0};
}  // namespace

std::size_t huge_mapping_bytes(std::size_t bytes) {
  if (bytes < kHugePage / 2 || bytes > SIZE_MAX / 2) return bytes;
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

std::size_t huge_capacity_bytes(std::size_t bytes) {
  if (bytes < kHugePage / 2 || bytes > SIZE_MAX / 2) return bytes;
  std::size_t seen = largest_block.load();
  while (seen < bytes && !largest_block.compare_exchange_weak(seen, bytes)) {
  }
  return (bytes + kMallocOverhead + kHugePage - 1) / kHugePage * kHugePage - kMallocOverhead;
}

void advise_huge_pages(const void* data, std::size_t bytes) {
  constexpr std::size_t kMin = kHugePage / 2, kPage = 4096;
  if (data == nullptr || bytes < kMin) return;
  // From the page holding data (a mapped block's first page is its own: it holds malloc's
  // header; on the heap the advice covers a neighbour's page, which it does not change but
  // for the page size) to the end of the last 2 MB the array uses mostly: a huge page for a
  // tail it uses little of would be resident in full, which the peak cannot afford.
  const auto begin = reinterpret_cast<std::uintptr_t>(data) / kPage * kPage;
  const auto last = reinterpret_cast<std::uintptr_t>(data) + bytes;
  auto end = last / kHugePage * kHugePage;
  if (last - end >= kHugePage / 4 * 3) end += kHugePage;
  if (end <= begin) return;
  ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  // malloc wrote its header before the advice, so the first 2 MB already has a small page
  // and would fault the rest in 4 KB at a time: make it one huge page now.
  if (begin % kHugePage == 0 && end - begin >= kHugePage)
    ::madvise(reinterpret_cast<void*>(begin), kHugePage, kCollapse);
}

MappedLargeBlocks::MappedLargeBlocks() {
  if (open_scopes++ == 0) ::mallopt(M_MMAP_THRESHOLD, int(kHugePage / 2));
}

MappedLargeBlocks::~MappedLargeBlocks() {
  if (--open_scopes != 0) return;
  // Where glibc's dynamic threshold would be had these blocks been freed: between its
  // default (128 KB) and its maximum (32 MB), with the trim threshold twice that.
  constexpr std::size_t kDefault = std::size_t(128) << 10, kMax = std::size_t(32) << 20;
  const std::size_t threshold = std::clamp(largest_block.exchange(0), kDefault, kMax);
  ::mallopt(M_MMAP_THRESHOLD, int(threshold));
  ::mallopt(M_TRIM_THRESHOLD, int(2 * threshold));
}

void release_pages(const void* data, std::size_t bytes) {
  constexpr std::size_t kPage = 4096;
  if (data == nullptr) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kPage - 1) / kPage * kPage;
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / kPage * kPage;
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_DONTNEED);
}

}  // namespace dgp::detail
