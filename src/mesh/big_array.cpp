#include "mesh/big_array.h"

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

// malloc serves blocks below its mmap threshold from the heap, at no 2 MB alignment, and
// raises the threshold (up to 32 MB) each time a mapped block is freed: a builder that
// frees a soup array would get its later arrays from the heap. A fixed threshold keeps
// every large array in a mapping of its own.
void map_large_blocks() {
  static const bool is_set = ::mallopt(M_MMAP_THRESHOLD, int(kHugePage / 2)) != 0;
  (void)is_set;
}
}  // namespace

std::size_t huge_mapping_bytes(std::size_t bytes) {
  if (bytes < kHugePage / 2) return bytes;
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

std::size_t huge_capacity_bytes(std::size_t bytes) {
  if (bytes < kHugePage / 2) return bytes;
  map_large_blocks();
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

void release_pages(const void* data, std::size_t bytes) {
  constexpr std::size_t kPage = 4096;
  if (data == nullptr) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kPage - 1) / kPage * kPage;
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / kPage * kPage;
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_DONTNEED);
}

}  // namespace dgp::detail
