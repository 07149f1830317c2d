#include "core/build_identity.hpp"

#include <elf.h>
#include <link.h>

#include <cstdint>
#include <cstdio>
#include <cstring>

namespace hydrobem {
namespace {

struct Search {
  std::uintptr_t address = 0;  // an address inside the object we look for
  std::string id;              // its build ID in hexadecimal, once found
};

// The loaded object holding search->address: its PT_NOTE segments' NT_GNU_BUILD_ID note
// (ELF gABI, "Note Section": namesz, descsz, type, then the name and the descriptor, each padded
// to 4 bytes).
int find_build_id(dl_phdr_info* info, std::size_t, void* data) {
  auto* search = static_cast<Search*>(data);
  bool inside = false;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& segment = info->dlpi_phdr[i];
    const std::uintptr_t start = info->dlpi_addr + segment.p_vaddr;
    if (segment.p_type == PT_LOAD && search->address >= start &&
        search->address < start + segment.p_memsz) {
      inside = true;
    }
  }
  if (!inside) return 0;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& segment = info->dlpi_phdr[i];
    if (segment.p_type != PT_NOTE) continue;
    const char* note = reinterpret_cast<const char*>(info->dlpi_addr + segment.p_vaddr);
    const char* end = note + segment.p_memsz;
    while (note + sizeof(ElfW(Nhdr)) <= end) {
      ElfW(Nhdr) header;
      std::memcpy(&header, note, sizeof header);
      const char* name = note + sizeof header;
      const char* desc = name + ((header.n_namesz + 3) & ~3u);
      if (header.n_type == NT_GNU_BUILD_ID && header.n_namesz == 4 &&
          std::memcmp(name, "GNU", 4) == 0 && desc + header.n_descsz <= end) {
        for (std::uint32_t k = 0; k < header.n_descsz; ++k) {
          char hex[3];
          std::snprintf(hex, sizeof hex, "%02x", static_cast<unsigned char>(desc[k]));
          search->id += hex;
        }
        return 1;
      }
      note = desc + ((header.n_descsz + 3) & ~3u);
    }
  }
  return 1;  // the object, without a build ID
}

}  // namespace

std::string build_identity() {
  Search search;
  search.address = reinterpret_cast<std::uintptr_t>(&find_build_id);
  dl_iterate_phdr(find_build_id, &search);
  return std::string("hydrobem ") + HYDROBEM_VERSION + ", build " +
         (search.id.empty() ? std::string("unknown") : search.id);
}

}  // namespace hydrobem
