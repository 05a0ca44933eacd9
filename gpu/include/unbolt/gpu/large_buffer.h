// Vectors of tens of millions of primitives: on Linux their storage asks for transparent huge
// pages, so that filling a fresh buffer takes one page fault per 2 MiB instead of one per 4 KiB
// (on a VM the faults of an entry's primitives and tree cost a quarter of its generation time).
// Freed big buffers are kept for the next entry up to a cap (reusedBlocks()), so that its
// buffers need no faults at all: the kernel zeroes every fresh page, and with sixteen threads
// filling fresh buffers at once that zeroing competes for the memory bandwidth the work needs.
// Small buffers come from the ordinary allocator.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace unbolt::gpu {

namespace detail {
// A block of at least `bytes` (a multiple of 2 MiB), aligned to 2 MiB: a kept one if one fits
// (at most twice as big), else a fresh one; nullptr if none can be had.
void* takeHugeBlock(std::size_t bytes);
// Keeps the block of `bytes` for reuse, or frees it when the kept blocks would exceed the cap.
void giveHugeBlock(void* block, std::size_t bytes);
}  // namespace detail

// What the kept blocks hold now and may hold at most (an eighth of the physical memory).
struct ReusedBlocks {
    std::size_t keptBytes = 0;
    std::size_t capBytes = 0;
    std::size_t reuses = 0;  // blocks handed out again since the start
};
ReusedBlocks reusedBlocks();
// Frees every kept block (the engine calls it when preprocessing ends).
void releaseReusedBlocks();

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
        void* p = detail::takeHugeBlock(roundedUp(bytes));
        if (!p)
            throw std::bad_alloc();
        return static_cast<T*>(p);
    }

    void deallocate(T* p, std::size_t n)
    {
        if (n * sizeof(T) < kHugeBytes)
            ::operator delete(p);
        else
            detail::giveHugeBlock(p, roundedUp(n * sizeof(T)));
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
    static std::size_t roundedUp(std::size_t bytes) { return (bytes + kPageBytes - 1) / kPageBytes * kPageBytes; }
};

template <typename T>
using LargeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace unbolt::gpu
