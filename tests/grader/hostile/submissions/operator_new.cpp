// Hostile submission (appended to the stubs): replaces the global allocator, which the
// runner and the sanitizers rely on.
#include <cstdlib>
#include <new>

void* operator new(std::size_t size) {
  if (void* memory = std::malloc(size == 0 ? 1 : size)) return memory;
  throw std::bad_alloc();
}
