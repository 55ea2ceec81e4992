// The command's allocation functions: every allocation of 1 MB or more (the OBJ text and
// its parsed arrays, meshes, records, images) is 2 MB aligned and advised onto
// transparent huge pages, as engine/core/huge_pages.h does for the library's own large
// buffers. First touches of 4 KB pages cost about 3 ms per MB under this project's
// hypervisor; on the conference room they were half of the process (docs/performance.md,
// "Start-up and image writing"). Small allocations are malloc's; both kinds are freed by
// free(). Left out under the sanitizers, which bring their own.

#if !defined(__SANITIZE_ADDRESS__)

#include <cstdlib>
#include <new>

#include "engine/core/huge_pages.h"

namespace {

void* allocate(std::size_t bytes) {
    constexpr std::size_t kLarge = std::size_t(1) << 20;
    if (bytes < kLarge) {
        if (void* memory = std::malloc(bytes ? bytes : 1)) return memory;
        throw std::bad_alloc();
    }
    return illum::allocateHugePages(bytes);
}

}  // namespace

void* operator new(std::size_t bytes) { return allocate(bytes); }
void* operator new[](std::size_t bytes) { return allocate(bytes); }
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept {
    try {
        return allocate(bytes);
    } catch (const std::bad_alloc&) {
        return nullptr;
    }
}
void* operator new[](std::size_t bytes, const std::nothrow_t& tag) noexcept {
    return operator new(bytes, tag);
}
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete[](void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }
void operator delete[](void* memory, std::size_t) noexcept { std::free(memory); }
void operator delete(void* memory, const std::nothrow_t&) noexcept { std::free(memory); }
void operator delete[](void* memory, const std::nothrow_t&) noexcept {
    std::free(memory);
}

#endif
