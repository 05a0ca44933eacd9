// Bit sets over the samples of one sampler: SampleMask (plain words, for queries that OR many
// masks), CompactMask (the stored form: empty, full, raw bits or runs, whichever is smallest;
// dense cones and dual midpoints are mostly all-free or all-blocked) and MaskView (a compact
// mask whose words live in a store's flat buffer).
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

namespace unbolt::gpu {

// Thrown when a serialized store is truncated, corrupt or of an unknown version.
class StoreFormatError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A fixed-size bit set over the samples of one sampler.
class SampleMask {
public:
    SampleMask() = default;
    explicit SampleMask(std::uint32_t size) : m_size(size), m_words((size + 63) / 64, 0) {}
    std::uint32_t size() const { return m_size; }
    bool test(std::uint32_t i) const { return (m_words[i >> 6] >> (i & 63)) & 1u; }
    void set(std::uint32_t i) { m_words[i >> 6] |= std::uint64_t(1) << (i & 63); }
    bool any() const;
    std::uint32_t count() const;
    SampleMask& operator|=(const SampleMask& other);
    // Every bit flipped (bits past size() stay clear).
    SampleMask complement() const;
    bool operator==(const SampleMask&) const = default;
    const std::vector<std::uint64_t>& words() const { return m_words; }
    std::vector<std::uint64_t>& words() { return m_words; }

private:
    std::uint32_t m_size = 0;
    std::vector<std::uint64_t> m_words;
};

// Runs: the data holds (first, length) of each run of set bits, ascending. Bits: 32-bit words.
enum class MaskEncoding : std::uint8_t { Empty, Full, Bits, Runs };

// A compact mask read in place: its encoding, size and words (held by someone else).
class MaskView {
public:
    using Encoding = MaskEncoding;

    MaskView() = default;
    MaskView(Encoding encoding, std::uint32_t size, std::span<const std::uint32_t> data)
        : m_encoding(encoding), m_size(size), m_data(data)
    {
    }
    // Throws StoreFormatError unless `data` is what `encoding` needs for `size` samples.
    static void validate(Encoding encoding, std::uint32_t size, std::span<const std::uint32_t> data);

    Encoding encoding() const { return m_encoding; }
    std::uint32_t size() const { return m_size; }
    std::span<const std::uint32_t> data() const { return m_data; }
    bool any() const { return m_encoding != Encoding::Empty; }
    std::uint32_t count() const;  // set bits
    // Inline but for run lists: the planner asks it of every neighbour of a part.
    bool test(std::uint32_t i) const
    {
        switch (m_encoding) {
        case Encoding::Empty:
            return false;
        case Encoding::Full:
            return i < m_size;
        case Encoding::Bits:
            return (m_data[i >> 5] >> (i & 31)) & 1u;
        case Encoding::Runs:
            break;
        }
        return testRuns(i);
    }
    // Bits 64·w … 64·w + 63 (those past size() clear), as SampleMask::words() holds them.
    std::uint64_t word(std::uint32_t w) const;
    // mask |= this (mask.size() == size()).
    void orInto(SampleMask& mask) const;
    SampleMask expand() const;

private:
    bool testRuns(std::uint32_t i) const;

    Encoding m_encoding = Encoding::Empty;
    std::uint32_t m_size = 0;
    std::span<const std::uint32_t> m_data;
};

class CompactMask {
public:
    using Encoding = MaskEncoding;

    CompactMask() = default;
    explicit CompactMask(const SampleMask& mask);
    // Validates what a reader found; throws StoreFormatError when it is inconsistent.
    static CompactMask fromParts(Encoding encoding, std::uint32_t size, std::vector<std::uint32_t> data);

    Encoding encoding() const { return m_encoding; }
    std::uint32_t size() const { return m_size; }
    const std::vector<std::uint32_t>& data() const { return m_data; }
    bool any() const { return m_encoding != Encoding::Empty; }
    MaskView view() const { return {m_encoding, m_size, m_data}; }
    bool test(std::uint32_t i) const { return view().test(i); }
    void orInto(SampleMask& mask) const { view().orInto(mask); }
    SampleMask expand() const { return view().expand(); }
    std::size_t byteSize() const { return sizeof(*this) + m_data.size() * sizeof(std::uint32_t); }
    bool operator==(const CompactMask&) const = default;

private:
    Encoding m_encoding = Encoding::Empty;
    std::uint32_t m_size = 0;
    std::vector<std::uint32_t> m_data;
};

}  // namespace unbolt::gpu
