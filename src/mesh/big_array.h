#pragma once
// Large arrays filled once (a million-face read): asking for 2 MB pages before the first
// write costs one page fault per 2 MB instead of one per 4 KB. The faults were a quarter
// of the time of reading and building such a mesh. Only advice: the kernel may ignore it.

#include <cstddef>
#include <vector>

namespace dgp::detail {

// madvise(MADV_HUGEPAGE) on the whole pages inside [data, data + bytes), for 4 MB or more.
void advise_huge_pages(const void* data, std::size_t bytes);

// reserve(n), with the advice for the new storage; no-op when the capacity is enough.
template <class T>
void reserve_huge(std::vector<T>& array, std::size_t n) {
  if (n <= array.capacity()) return;
  array.reserve(n);
  advise_huge_pages(array.data(), n * sizeof(T));
}

// Frees the storage now (v = {} would only clear it, keeping the capacity).
template <class T>
void free_array(std::vector<T>& array) {
  std::vector<T>().swap(array);
}

}  // namespace dgp::detail
