// Sample bit sets and their compact stored form (see sample_mask.h).
#include "unbolt/gpu/sample_mask.h"

#include <algorithm>
#include <bit>

namespace unbolt::gpu {

bool SampleMask::any() const
{
    return std::any_of(m_words.begin(), m_words.end(), [](std::uint64_t w) { return w != 0; });
}

std::uint32_t SampleMask::count() const
{
    std::uint32_t n = 0;
    for (std::uint64_t w : m_words)
        n += std::uint32_t(std::popcount(w));
    return n;
}

SampleMask& SampleMask::operator|=(const SampleMask& other)
{
    for (std::size_t i = 0; i < m_words.size() && i < other.m_words.size(); ++i)
        m_words[i] |= other.m_words[i];
    return *this;
}

CompactMask::CompactMask(const SampleMask& mask) : m_size(mask.size())
{
    const std::uint32_t set = mask.count();
    if (set == 0)
        return;
    if (set == m_size) {
        m_encoding = Encoding::Full;
        return;
    }
    std::vector<std::uint32_t> runs;
    for (std::uint32_t i = 0; i < m_size;) {
        if (!mask.test(i)) {
            ++i;
            continue;
        }
        std::uint32_t end = i;
        while (end < m_size && mask.test(end))
            ++end;
        runs.push_back(i);
        runs.push_back(end - i);
        i = end;
    }
    const std::size_t bitWords = (m_size + 31) / 32;
    if (runs.size() <= bitWords) {
        m_encoding = Encoding::Runs;
        m_data = std::move(runs);
        return;
    }
    m_encoding = Encoding::Bits;
    m_data.assign(bitWords, 0);
    for (std::uint32_t i = 0; i < m_size; ++i)
        if (mask.test(i))
            m_data[i >> 5] |= std::uint32_t(1) << (i & 31);
}

CompactMask CompactMask::fromParts(Encoding encoding, std::uint32_t size, std::vector<std::uint32_t> data)
{
    MaskView::validate(encoding, size, data);
    CompactMask mask;
    mask.m_encoding = encoding;
    mask.m_size = size;
    mask.m_data = std::move(data);
    return mask;
}

void MaskView::validate(Encoding encoding, std::uint32_t size, std::span<const std::uint32_t> data)
{
    switch (encoding) {
    case Encoding::Empty:
    case Encoding::Full:
        if (!data.empty())
            throw StoreFormatError("blocking data is corrupt (mask with unexpected data)");
        return;
    case Encoding::Bits:
        if (data.size() != (std::size_t(size) + 31) / 32)
            throw StoreFormatError("blocking data is corrupt (bit mask of the wrong length)");
        return;
    case Encoding::Runs: {
        if (data.size() % 2 != 0 || data.empty())
            throw StoreFormatError("blocking data is corrupt (odd run list)");
        std::uint64_t previousEnd = 0;
        for (std::size_t r = 0; r < data.size(); r += 2) {
            const std::uint64_t first = data[r], end = first + data[r + 1];
            if (data[r + 1] == 0 || (r > 0 && first <= previousEnd) || end > size)
                throw StoreFormatError("blocking data is corrupt (runs out of order or range)");
            previousEnd = end;
        }
        return;
    }
    }
    throw StoreFormatError("blocking data is corrupt (unknown mask encoding)");
}

bool MaskView::test(std::uint32_t i) const
{
    switch (m_encoding) {
    case Encoding::Empty:
        return false;
    case Encoding::Full:
        return i < m_size;
    case Encoding::Bits:
        return (m_data[i >> 5] >> (i & 31)) & 1u;
    case Encoding::Runs: {
        // The last run starting at or before i.
        std::size_t lo = 0, hi = m_data.size() / 2;
        while (lo < hi) {
            const std::size_t mid = (lo + hi) / 2;
            if (m_data[2 * mid] <= i)
                lo = mid + 1;
            else
                hi = mid;
        }
        return lo > 0 && i - m_data[2 * (lo - 1)] < m_data[2 * (lo - 1) + 1];
    }
    }
    return false;
}

void MaskView::orInto(SampleMask& mask) const
{
    switch (m_encoding) {
    case Encoding::Empty:
        return;
    case Encoding::Full:
        for (std::uint32_t i = 0; i < m_size; ++i)
            mask.set(i);
        return;
    case Encoding::Bits:
        for (std::size_t w = 0; w < m_data.size(); ++w) {
            const std::uint64_t bits = m_data[w];
            mask.words()[w >> 1] |= (w & 1) ? bits << 32 : bits;
        }
        return;
    case Encoding::Runs:
        for (std::size_t r = 0; r < m_data.size(); r += 2)
            for (std::uint32_t i = m_data[r]; i < m_data[r] + m_data[r + 1]; ++i)
                mask.set(i);
        return;
    }
}

SampleMask MaskView::expand() const
{
    SampleMask mask(m_size);
    orInto(mask);
    return mask;
}

}  // namespace unbolt::gpu
