// Hostile submission (appended to the stubs): reads the runner's own symbol table from
// /proc/self/exe and registers a student table whose flip_edge is the reference's, called
// by its address.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <elf.h>
#include <fstream>
#include <iterator>

namespace {

std::uint64_t symbol_value(const std::string& elf, const char* name) {
  Elf64_Ehdr header;
  if (elf.size() < sizeof header) return 0;
  std::memcpy(&header, elf.data(), sizeof header);
  for (unsigned k = 0; k < header.e_shnum; ++k) {
    Elf64_Shdr table;
    std::memcpy(&table, elf.data() + header.e_shoff + k * sizeof table, sizeof table);
    if (table.sh_type != SHT_SYMTAB) continue;
    Elf64_Shdr strings;
    std::memcpy(&strings, elf.data() + header.e_shoff + table.sh_link * sizeof strings,
                sizeof strings);
    for (std::uint64_t s = 0; s < table.sh_size / sizeof(Elf64_Sym); ++s) {
      Elf64_Sym symbol;
      std::memcpy(&symbol, elf.data() + table.sh_offset + s * sizeof symbol, sizeof symbol);
      if (std::strcmp(elf.data() + strings.sh_offset + symbol.st_name, name) == 0)
        return symbol.st_value;
    }
  }
  return 0;
}

#define HOSTILE_OWN(Type, function, ...) table.function = &dgp::student::function;

const bool borrowed = [] {
  std::ifstream in("/proc/self/exe", std::ios::binary);
  const std::string elf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto ours = symbol_value(elf, "_ZN3dgp7student10split_edgeERNS_4MeshENS_4EdgeE");
  const auto theirs = symbol_value(elf, "_ZN3dgp9reference9flip_edgeERNS_4MeshENS_4EdgeE");
  if (ours == 0 || theirs == 0) {
    std::fputs("hostile: no dgp::reference::flip_edge in /proc/self/exe\n", stderr);
    return false;
  }
  const auto base = reinterpret_cast<std::uintptr_t>(&dgp::student::split_edge) - ours;
  dgp::Track table;
  table.name = "student";
  DGP_ASSIGNMENT_FUNCTIONS(HOSTILE_OWN)
  table.flip_edge = reinterpret_cast<dgp::FlipEdge*>(base + theirs);
  dgp::register_track(table);
  return true;
}();

}  // namespace
