// Large motion buffers (tens of MB of doubles) are written once, front to
// back, right after they are allocated: most of that time is page faults,
// one per 4 KiB. Asking for transparent huge pages (2 MiB) first makes them
// 512 times fewer. A hint only: without it (another kernel, THP off) the
// values and behaviour are the same.
#pragma once

#include <cstddef>
#include <vector>

namespace hal::runtime {

// Advises huge pages for the 2 MiB-aligned part of [data, data + bytes);
// does nothing below 4 MiB or where the kernel does not offer it.
void advise_huge_pages(const void* data, std::size_t bytes);

// values.reserve(count) with the advice, before anything is written.
inline void reserve_large(std::vector<double>& values, std::size_t count) {
    values.reserve(count);
    advise_huge_pages(values.data(), values.capacity() * sizeof(double));
}

}  // namespace hal::runtime
