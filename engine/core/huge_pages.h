#pragma once
// An allocator for large buffers (images, triangle records) that asks the kernel for
// transparent huge pages. Every first touch of a fresh 4 KB page faults; under this
// project's hypervisor that costs about 3 ms per MB, 75 ms for a 1080p float image,
// against 5 ms on 2 MB pages (docs/performance.md, "Start-up and image writing"). Small
// buffers come from the ordinary heap; where the kernel has huge pages off, the advice
// is ignored and nothing else changes.

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>

namespace illum {

inline constexpr size_t kHugePageBytes = size_t(2) << 20;

// `bytes` rounded up to whole 2 MB pages, 2 MB aligned and advised onto transparent huge
// pages; freed by std::free. Throws std::bad_alloc when there is no memory.
inline void* allocateHugePages(size_t bytes) {
    size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    void* memory = std::aligned_alloc(kHugePageBytes, rounded);
    if (!memory) throw std::bad_alloc();
    ::madvise(memory, rounded, MADV_HUGEPAGE);
    return memory;
}

template <typename T>
struct HugePageAllocator {
    using value_type = T;

    HugePageAllocator() = default;
    template <typename U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

    static bool isLarge(size_t count) { return count * sizeof(T) >= kHugePageBytes; }

    T* allocate(size_t count) {
        if (!isLarge(count)) return std::allocator<T>().allocate(count);
        return static_cast<T*>(allocateHugePages(count * sizeof(T)));
    }

    void deallocate(T* memory, size_t count) noexcept {
        if (!isLarge(count)) {
            std::allocator<T>().deallocate(memory, count);
        } else {
            std::free(memory);
        }
    }

    template <typename U>
    bool operator==(const HugePageAllocator<U>&) const noexcept {
        return true;
    }
};

}  // namespace illum
