#pragma once
// A minimal zip writer for the intake tests (stored entries, no compression): it can write
// what a hostile zip holds — "../" names, absolute names, symbolic links — which zip(1)
// refuses to produce.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace dgp::grader::testing {

struct ZipEntry {
  std::string name;
  std::string content;  // a link's target when is_symlink
  bool is_symlink = false;
};

inline std::uint32_t crc32(const std::string& data) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char byte : data) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

inline void put16(std::string& out, unsigned value) {
  out += static_cast<char>(value & 0xFF);
  out += static_cast<char>((value >> 8) & 0xFF);
}

inline void put32(std::string& out, std::uint32_t value) {
  put16(out, value & 0xFFFF);
  put16(out, value >> 16);
}

inline void write_zip(const std::filesystem::path& path, const std::vector<ZipEntry>& entries) {
  std::string local;
  std::string central;
  for (const auto& entry : entries) {
    const auto offset = static_cast<std::uint32_t>(local.size());
    const auto crc = crc32(entry.content);
    const auto size = static_cast<std::uint32_t>(entry.content.size());
    std::string common;  // version needed .. name length, shared by both headers
    put16(common, 10);
    put16(common, 0);     // flags
    put16(common, 0);     // stored
    put16(common, 0);     // time
    put16(common, 0x21);  // date: 1980-01-01
    put32(common, crc);
    put32(common, size);
    put32(common, size);
    put16(common, static_cast<unsigned>(entry.name.size()));
    put16(common, 0);  // extra length
    put32(local, 0x04034b50);
    local += common + entry.name + entry.content;
    put32(central, 0x02014b50);
    put16(central, 0x0314);  // made by Unix, so the mode below counts
    central += common;
    put16(central, 0);  // comment length
    put16(central, 0);  // disk
    put16(central, 0);  // internal attributes
    put32(central, (entry.is_symlink ? 0120777u : 0100644u) << 16);
    put32(central, offset);
    central += entry.name;
  }
  std::string end;
  put32(end, 0x06054b50);
  put16(end, 0);
  put16(end, 0);
  put16(end, static_cast<unsigned>(entries.size()));
  put16(end, static_cast<unsigned>(entries.size()));
  put32(end, static_cast<std::uint32_t>(central.size()));
  put32(end, static_cast<std::uint32_t>(local.size()));
  put16(end, 0);
  std::ofstream(path, std::ios::binary) << local << central << end;
}

}  // namespace dgp::grader::testing
