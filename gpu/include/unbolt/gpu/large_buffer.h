// Vectors of tens of millions of primitives: on Linux their storage asks for transparent huge
// pages, so that filling a fresh buffer takes one page fault per 2 MiB instead of one per 4 KiB
// (on a VM the faults of an entry's primitives and tree cost a quarter of its generation time).
// Small buffers come from the ordinary allocator.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace unbolt::gpu {

template <typename T>
class HugePageAllocator {
public:
    using value_type = T;

    HugePageAllocator() = default;
    template <typename U>
    HugePageAllocator(const HugePageAllocator<U>&)
    {
    }

    T* allocate(std::size_t n)
    {
        if (n > std::size_t(-1) / sizeof(T))
            throw std::bad_array_new_length();
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHugeBytes)
            return static_cast<T*>(::operator new(bytes));
        void* p = std::aligned_alloc(kPageBytes, roundedUp(bytes));
        if (!p)
            throw std::bad_alloc();
#ifdef __linux__
        madvise(p, roundedUp(bytes), MADV_HUGEPAGE);  // advice only: without it, ordinary pages
#endif
        return static_cast<T*>(p);
    }

    void deallocate(T* p, std::size_t n)
    {
        if (n * sizeof(T) < kHugeBytes)
            ::operator delete(p);
        else
            std::free(p);
    }

    // resize() default-initialises the new elements instead of value-initialising them: the big
    // buffers are written element by element right after, in parallel, and zeroing them first on
    // one thread would fault in and write every page twice.
    template <typename U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>)
    {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args)
    {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }

    template <typename U>
    bool operator==(const HugePageAllocator<U>&) const
    {
        return true;
    }

private:
    static constexpr std::size_t kPageBytes = std::size_t(2) << 20;
    static constexpr std::size_t kHugeBytes = 4 * kPageBytes;
    static std::size_t roundedUp(std::size_t bytes)
    {
        return (bytes + kPageBytes - 1) / kPageBytes * kPageBytes;
    }
};

template <typename T>
using LargeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace unbolt::gpu
