#pragma once
// Transparent huge pages for large fresh matrices (Linux): one page fault per 2 MiB instead of per
// 4 KiB. Faulting in the fresh matrices 4 KiB at a time took ~15% of a 4000-panel frequency on the
// development machine (perf; a virtual machine, where each fault is costly). Only a hint: where
// huge pages are off or unsupported, nothing changes. Call before the first touch.
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>

namespace hydrobem::panel {

inline void advise_huge_pages(void* data, std::size_t bytes) {
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t kHugePage = std::uintptr_t{1} << 21;
  const auto first = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (first + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t end = (first + bytes) & ~(kHugePage - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

// The same for an Eigen matrix (any scalar type).
template <class Matrix>
void advise_huge_pages(Matrix& matrix) {
  advise_huge_pages(matrix.data(), static_cast<std::size_t>(matrix.size()) * sizeof(typename Matrix::Scalar));
}

}  // namespace hydrobem::panel
