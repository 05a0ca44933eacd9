// Big blocks kept for reuse (see large_buffer.h).
#include "unbolt/gpu/large_buffer.h"

#include <cstdlib>
#include <map>
#include <mutex>
#include <unordered_map>

#ifdef __linux__
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace unbolt::gpu {
namespace {

constexpr std::size_t kBlockAlignment = std::size_t(2) << 20;

std::size_t physicalMemory()
{
#ifdef __linux__
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long pageBytes = sysconf(_SC_PAGESIZE);
    if (pages > 0 && pageBytes > 0)
        return std::size_t(pages) * std::size_t(pageBytes);
#endif
    return std::size_t(4) << 30;
}

void* freshBlock(std::size_t bytes)
{
    void* block = std::aligned_alloc(kBlockAlignment, bytes);
#ifdef __linux__
    if (block)
        madvise(block, bytes, MADV_HUGEPAGE);  // advice only: without it, ordinary pages
#endif
    return block;
}

// The kept blocks by size, and the true size of every block handed out (a kept block may be up
// to twice what its taker asked for, and goes back whole).
class KeptBlocks {
public:
    void* take(std::size_t bytes)
    {
        {
            std::lock_guard lock(m_mutex);
            const auto kept = m_kept.lower_bound(bytes);
            if (kept != m_kept.end() && kept->first <= 2 * bytes) {
                void* block = kept->second;
                m_handedOut.emplace(block, kept->first);
                m_keptBytes -= kept->first;
                m_kept.erase(kept);
                ++m_reuses;
                return block;
            }
        }
        void* block = freshBlock(bytes);
        if (block) {
            std::lock_guard lock(m_mutex);
            m_handedOut.emplace(block, bytes);
        }
        return block;
    }

    void give(void* block, std::size_t bytes)
    {
        {
            std::lock_guard lock(m_mutex);
            const auto handedOut = m_handedOut.find(block);
            if (handedOut != m_handedOut.end()) {
                bytes = handedOut->second;
                m_handedOut.erase(handedOut);
            }
            if (m_keptBytes + bytes <= m_capBytes) {
                m_kept.emplace(bytes, block);
                m_keptBytes += bytes;
                return;
            }
        }
        std::free(block);
    }

    ReusedBlocks state()
    {
        std::lock_guard lock(m_mutex);
        return {m_keptBytes, m_capBytes, m_reuses};
    }

    void release()
    {
        std::multimap<std::size_t, void*> kept;
        {
            std::lock_guard lock(m_mutex);
            kept.swap(m_kept);
            m_keptBytes = 0;
        }
        for (const auto& [bytes, block] : kept)
            std::free(block);
    }

private:
    std::mutex m_mutex;
    std::multimap<std::size_t, void*> m_kept;
    std::unordered_map<void*, std::size_t> m_handedOut;
    std::size_t m_keptBytes = 0;
    const std::size_t m_capBytes = physicalMemory() / 8;
    std::size_t m_reuses = 0;
};

// Never destroyed: vectors in static objects may give their blocks back after main returns.
KeptBlocks& keptBlocks()
{
    static KeptBlocks* const blocks = new KeptBlocks;
    return *blocks;
}

}  // namespace

void* detail::takeHugeBlock(std::size_t bytes)
{
    return keptBlocks().take(bytes);
}

void detail::giveHugeBlock(void* block, std::size_t bytes)
{
    keptBlocks().give(block, bytes);
}

ReusedBlocks reusedBlocks()
{
    return keptBlocks().state();
}

void releaseReusedBlocks()
{
    keptBlocks().release();
}

}  // namespace unbolt::gpu
