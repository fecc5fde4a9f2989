// Reading a student's relocatable object (ELF64, as the submission compiler writes it) for
// the symbol check: every symbol with its binding, kind and COMDAT membership, and the
// section names. The bytes are untrusted, so every offset is checked before it is used.
#include <cstdlib>
#include <cstring>
#include <cxxabi.h>
#include <elf.h>
#include <memory>
#include <string_view>

#include "grader/submission_internal.h"
#include "mesh/errors.h"

namespace dgp::grader::detail {
namespace {

constexpr std::size_t kMaxDemangled = 4096;

struct Bytes {
  const std::string& data;

  // A T at `offset`, or a throw when it does not fit in the file.
  template <typename T>
  T at(std::uint64_t offset) const {
    if (offset > data.size() || data.size() - offset < sizeof(T))
      throw InvalidInput("not a readable object file (truncated)");
    T value;
    std::memcpy(&value, data.data() + offset, sizeof(T));
    return value;
  }

  // The NUL-terminated string at `offset` within [begin, begin + size).
  std::string string(std::uint64_t begin, std::uint64_t size, std::uint64_t offset) const {
    if (begin > data.size() || size > data.size() - begin || offset >= size)
      throw InvalidInput("not a readable object file (bad string offset)");
    const char* first = data.data() + begin + offset;
    const auto* end = static_cast<const char*>(std::memchr(first, '\0', size - offset));
    if (end == nullptr) throw InvalidInput("not a readable object file (unterminated string)");
    return std::string(first, end);
  }
};

// ASan's "__odr_asan.<mangled global>" keeps its prefix, with the global demangled.
constexpr std::string_view kOdrPrefix = "__odr_asan.";

std::string demangled(const std::string& name) {
  if (name.rfind(kOdrPrefix, 0) == 0)
    return std::string(kOdrPrefix) + demangled(name.substr(kOdrPrefix.size()));
  if (name.rfind("_Z", 0) != 0 || name.size() > kMaxDemangled) return name;
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> text(
      abi::__cxa_demangle(name.c_str(), nullptr, nullptr, &status), std::free);
  return status == 0 && text ? std::string(text.get()) : name;
}

}  // namespace

ObjectFile read_object(const std::string& data) {
  const Bytes bytes{data};
  const auto header = bytes.at<Elf64_Ehdr>(0);
  if (std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0 || header.e_ident[EI_CLASS] != ELFCLASS64 ||
      header.e_ident[EI_DATA] != ELFDATA2LSB || header.e_type != ET_REL ||
      header.e_shentsize != sizeof(Elf64_Shdr))
    throw InvalidInput("not a 64-bit relocatable ELF object");
  std::vector<Elf64_Shdr> sections;
  for (std::uint64_t k = 0; k < header.e_shnum; ++k)
    sections.push_back(bytes.at<Elf64_Shdr>(header.e_shoff + k * sizeof(Elf64_Shdr)));
  if (header.e_shstrndx >= sections.size()) throw InvalidInput("not a readable object file");
  const Elf64_Shdr& names = sections[header.e_shstrndx];

  ObjectFile object;
  std::vector<bool> in_comdat(sections.size(), false);
  for (const Elf64_Shdr& section : sections) {
    object.sections.push_back(bytes.string(names.sh_offset, names.sh_size, section.sh_name));
    if (section.sh_type != SHT_GROUP || section.sh_size < 4) continue;
    if ((bytes.at<std::uint32_t>(section.sh_offset) & GRP_COMDAT) == 0) continue;
    for (std::uint64_t k = 4; k + 4 <= section.sh_size; k += 4) {
      const auto member = bytes.at<std::uint32_t>(section.sh_offset + k);
      if (member < in_comdat.size()) in_comdat[member] = true;
    }
  }
  for (const Elf64_Shdr& table : sections) {
    if (table.sh_type != SHT_SYMTAB) continue;
    if (table.sh_link >= sections.size() || table.sh_entsize != sizeof(Elf64_Sym))
      throw InvalidInput("not a readable object file (bad symbol table)");
    const Elf64_Shdr& strings = sections[table.sh_link];
    for (std::uint64_t k = 1; k < table.sh_size / sizeof(Elf64_Sym); ++k) {
      const auto symbol = bytes.at<Elf64_Sym>(table.sh_offset + k * sizeof(Elf64_Sym));
      const unsigned type = ELF64_ST_TYPE(symbol.st_info);
      if (type == STT_SECTION || type == STT_FILE) continue;
      ObjectSymbol entry;
      entry.name = demangled(bytes.string(strings.sh_offset, strings.sh_size, symbol.st_name));
      entry.defined = symbol.st_shndx != SHN_UNDEF;
      const unsigned binding = ELF64_ST_BIND(symbol.st_info);
      entry.local = binding == STB_LOCAL;
      // A template's static data member (std::to_string's digit table) is a unique
      // global: deduplicated like a weak COMDAT instance.
      entry.weak = binding == STB_WEAK || binding == STB_GNU_UNIQUE;
      entry.ifunc = type == STT_GNU_IFUNC;
      entry.comdat = symbol.st_shndx < in_comdat.size() && in_comdat[symbol.st_shndx];
      if (!entry.name.empty()) object.symbols.push_back(std::move(entry));
    }
  }
  return object;
}

}  // namespace dgp::grader::detail
