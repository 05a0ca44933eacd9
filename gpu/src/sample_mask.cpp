// Sample bit sets and their compact stored form (see sample_mask.h).
#include "unbolt/gpu/sample_mask.h"

#include <algorithm>
#include <bit>
#include <cstring>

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

SampleMask SampleMask::complement() const
{
    SampleMask flipped(m_size);
    for (std::size_t w = 0; w < m_words.size(); ++w)
        flipped.m_words[w] = ~m_words[w];
    if (m_size % 64 != 0)
        flipped.m_words.back() &= (std::uint64_t(1) << (m_size % 64)) - 1;
    return flipped;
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
    // Runs, found a word at a time; given up once they would take more than the bits.
    const std::vector<std::uint64_t>& words = mask.words();
    const std::size_t bitWords = (m_size + 31) / 32;
    auto next = [&](std::uint32_t from, bool value) {  // the first bit at or after `from` equal to `value`
        std::size_t w = from >> 6;
        std::uint64_t bits = (value ? words[w] : ~words[w]) & (~std::uint64_t(0) << (from & 63));
        while (bits == 0 && ++w < words.size())
            bits = value ? words[w] : ~words[w];
        return bits == 0 ? m_size : std::min(m_size, std::uint32_t(w * 64 + std::uint32_t(std::countr_zero(bits))));
    };
    std::vector<std::uint32_t> runs;
    for (std::uint32_t first = next(0, true); first < m_size && runs.size() <= bitWords;) {
        const std::uint32_t end = next(first, false);
        runs.push_back(first);
        runs.push_back(end - first);
        first = end < m_size ? next(end, true) : m_size;
    }
    if (runs.size() <= bitWords) {
        m_encoding = Encoding::Runs;
        m_data = std::move(runs);
        return;
    }
    m_encoding = Encoding::Bits;
    m_data.resize(bitWords);
    for (std::size_t k = 0; k < bitWords; ++k)
        m_data[k] = std::uint32_t(words[k >> 1] >> (k & 1 ? 32 : 0));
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
        // Bits past the size stay clear: word() and orInto() hand the last word out whole.
        if (size % 32 != 0 && data.back() >> (size % 32) != 0)
            throw StoreFormatError("blocking data is corrupt (bits past the mask's end)");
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

namespace {

// How many runs of a run list start at or before bit `i`.
std::size_t runsStartingBy(std::span<const std::uint32_t> runs, std::uint64_t i)
{
    std::size_t lo = 0, hi = runs.size() / 2;
    while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        if (runs[2 * mid] <= i)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

// Bits [first, end) of the 64-bit word that starts at bit `base`.
std::uint64_t bitRange(std::uint64_t base, std::uint64_t first, std::uint64_t end)
{
    first = std::max(first, base);
    end = std::min(end, base + 64);
    if (first >= end)
        return 0;
    const std::uint64_t width = end - first;
    const std::uint64_t ones = width == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << width) - 1;
    return ones << (first - base);
}

}  // namespace

std::uint32_t MaskView::count() const
{
    switch (m_encoding) {
    case Encoding::Empty:
        return 0;
    case Encoding::Full:
        return m_size;
    case Encoding::Bits: {
        std::uint32_t n = 0;
        for (std::uint32_t w : m_data)
            n += std::uint32_t(std::popcount(w));
        return n;
    }
    case Encoding::Runs: {
        std::uint32_t n = 0;
        for (std::size_t r = 1; r < m_data.size(); r += 2)
            n += m_data[r];
        return n;
    }
    }
    return 0;
}

bool MaskView::testRuns(std::uint32_t i) const
{
    const std::size_t after = runsStartingBy(m_data, i);  // the run that may hold i is the one before
    return after > 0 && i - m_data[2 * (after - 1)] < m_data[2 * (after - 1) + 1];
}

std::uint64_t MaskView::word(std::uint32_t w) const
{
    const std::uint64_t base = std::uint64_t(w) * 64;
    switch (m_encoding) {
    case Encoding::Empty:
        return 0;
    case Encoding::Full:
        return bitRange(base, 0, m_size);
    case Encoding::Bits: {
        const std::size_t low = std::size_t(w) * 2;
        const std::uint64_t lowBits = low < m_data.size() ? m_data[low] : 0;
        const std::uint64_t highBits = low + 1 < m_data.size() ? m_data[low + 1] : 0;
        return lowBits | highBits << 32;
    }
    case Encoding::Runs: {
        // From the last run starting at or before `base`, every run that starts in the word.
        const std::size_t after = runsStartingBy(m_data, base);
        std::uint64_t bits = 0;
        for (std::size_t r = after > 0 ? after - 1 : 0; r < m_data.size() / 2 && m_data[2 * r] < base + 64; ++r)
            bits |= bitRange(base, m_data[2 * r], std::uint64_t(m_data[2 * r]) + m_data[2 * r + 1]);
        return bits;
    }
    }
    return 0;
}

void MaskView::orInto(SampleMask& mask) const
{
    switch (m_encoding) {
    case Encoding::Empty:
        return;
    case Encoding::Bits: {
        // Two 32-bit words, low first, are one little-endian 64-bit word: eight bytes at a time.
        static_assert(std::endian::native == std::endian::little);
        std::vector<std::uint64_t>& words = mask.words();
        const std::size_t whole = m_data.size() / 2;
        for (std::size_t w = 0; w < whole; ++w) {
            std::uint64_t bits;
            std::memcpy(&bits, m_data.data() + 2 * w, sizeof bits);
            words[w] |= bits;
        }
        if (m_data.size() % 2 != 0)
            words[whole] |= m_data.back();
        return;
    }
    case Encoding::Full:
        for (std::uint32_t w = 0; w < mask.words().size(); ++w)
            mask.words()[w] |= word(w);
        return;
    case Encoding::Runs:
        for (std::size_t r = 0; r < m_data.size(); r += 2) {
            const std::uint64_t first = m_data[r], end = first + m_data[r + 1];
            for (std::uint64_t w = first / 64; w * 64 < end; ++w)
                mask.words()[w] |= bitRange(w * 64, first, end);
        }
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
