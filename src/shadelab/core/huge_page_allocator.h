// An allocator for the large per-frame buffers (sample buffers, vertex and triangle arrays).
// The first touch of each fresh 4 KiB page is a page fault, dear on a virtual machine, and a
// large frame's buffers would spend more time faulting than being written. Allocations of 256
// KiB and more are aligned to 2 MiB and marked for transparent huge pages: one fault where there
// would be 512. The threshold is low because arrays of a few hundred KiB (the bunny's) are
// already dominated by their faults; the price is up to 2 MiB of memory per array.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <vector>

namespace shadelab {

template <class T>
struct HugePageAllocator {
    using value_type = T;

    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) {}

    T* allocate(std::size_t n) {
        if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
        std::size_t bytes = n * sizeof(T);
        if (bytes < kHugeThreshold) {
            void* p = std::malloc(bytes ? bytes : 1);
            if (!p) throw std::bad_alloc();
            return static_cast<T*>(p);
        }
        std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
        void* p = std::aligned_alloc(kHugePage, rounded);
        if (!p) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
        ::madvise(p, rounded, MADV_HUGEPAGE);
#endif
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t) noexcept { std::free(p); }

    template <class U>
    bool operator==(const HugePageAllocator<U>&) const {
        return true;
    }

private:
    static constexpr std::size_t kHugePage = 2u << 20;
    static constexpr std::size_t kHugeThreshold = 256u << 10;
};

template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

// The same allocator, but resize(n) default-initialises the new elements, which for plain bytes
// leaves them as they are: for a buffer the caller overwrites whole (the rendered image), the
// kernel's zeroed pages are not cleared a second time, in one thread, before the work that
// writes them in parallel. (A 1920x1080 image is 6 MB; a 16384x4096 one 201 MB.)
// (Construction with values, as Image(w, h)'s zeros, is std::allocator_traits' own.)
template <class T>
struct DefaultInitHugePageAllocator : HugePageAllocator<T> {
    DefaultInitHugePageAllocator() = default;
    template <class U>
    DefaultInitHugePageAllocator(const DefaultInitHugePageAllocator<U>&) {}

    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
};

}  // namespace shadelab
