#include "mesh/big_array.h"

#include <cstdint>

#include <sys/mman.h>

namespace dgp::detail {

void advise_huge_pages(const void* data, std::size_t bytes) {
  constexpr std::size_t kMin = std::size_t(4) << 20, kPage = 4096;
  if (data == nullptr || bytes < kMin) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kPage - 1) / kPage * kPage;
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / kPage * kPage;
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

void release_pages(const void* data, std::size_t bytes) {
  constexpr std::size_t kPage = 4096;
  if (data == nullptr) return;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kPage - 1) / kPage * kPage;
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / kPage * kPage;
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_DONTNEED);
}

}  // namespace dgp::detail
