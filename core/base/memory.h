#ifndef STITCHSIM_CORE_BASE_MEMORY_H_
#define STITCHSIM_CORE_BASE_MEMORY_H_

#include <cstddef>
#include <vector>

namespace stitchsim {

// Asks the kernel to back [data, data + bytes) with transparent huge pages. On Linux with THP
// in "madvise" mode (Debian's default) the first touch of a large array then costs one page
// fault per 2 MiB instead of one per 4 KiB: setting up a chain of 1e7 elements (about 2 GB of
// arrays) is dominated by those faults otherwise. A no-op for arrays below 4 MiB and on other
// systems; a refusal by the kernel is harmless (the memory stays in small pages).
void AdviseHugePages(const void* data, std::size_t bytes);

// v.reserve(n), with huge pages advised for a large array.
template <typename T>
void ReserveLarge(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  AdviseHugePages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace stitchsim

#endif  // STITCHSIM_CORE_BASE_MEMORY_H_
