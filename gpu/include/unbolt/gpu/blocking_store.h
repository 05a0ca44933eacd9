// The compact blocking store: per pair of parts, which sampled motions of one are blocked by
// the other. Only pairs that block something are kept. Broad samples are stored for the lower
// part index moving; the other order is the antipodal remap (C_BA = −C_AB).
#pragma once

#include "unbolt/gpu/direction_samplers.h"

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

namespace unbolt::gpu {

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
    bool operator==(const SampleMask&) const = default;
    const std::vector<std::uint64_t>& words() const { return m_words; }
    std::vector<std::uint64_t>& words() { return m_words; }

private:
    std::uint32_t m_size = 0;
    std::vector<std::uint64_t> m_words;
};

// Thrown when a serialized store is truncated, corrupt or of an unknown version.
class StoreFormatError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class BlockingStore {
public:
    BlockingStore() = default;
    BlockingStore(std::uint32_t partCount, int broadResolution);

    std::uint32_t partCount() const { return m_partCount; }
    const CubeMapSampler& broadSampler() const { return m_broad; }

    // Records the broad mask of `lower` moving against `higher` (lower < higher), if non-empty.
    void setBroad(std::uint32_t lower, std::uint32_t higher, SampleMask mask);
    // Call once after the last setBroad: builds the per-part index.
    void finish();

    bool broadBlocked(std::uint32_t moving, std::uint32_t blocker, std::uint32_t sample) const;
    // Parts blocking `moving` along broad `sample`, among those with present[p] (all if empty).
    std::vector<std::uint32_t> broadBlockers(std::uint32_t moving, std::uint32_t sample,
                                             const std::vector<char>& present = {}) const;
    // Samples along which `moving` is free of every present part.
    SampleMask freeBroadSamples(std::uint32_t moving, const std::vector<char>& present = {}) const;
    // The broad mask of `moving` against `blocker` (empty mask when nothing is blocked).
    SampleMask broadMask(std::uint32_t moving, std::uint32_t blocker) const;

    std::size_t storedPairs() const { return m_pairs.size(); }
    std::size_t byteSize() const;

    std::vector<std::uint8_t> serialize() const;
    static BlockingStore deserialize(std::span<const std::uint8_t> bytes);

    bool operator==(const BlockingStore& other) const;

private:
    struct PairEntry {
        std::uint32_t lower, higher;
        SampleMask broad;
    };
    struct Neighbour {
        std::uint32_t other;
        std::uint32_t pair;  // index into m_pairs
    };
    const PairEntry* findPair(std::uint32_t a, std::uint32_t b) const;

    std::uint32_t m_partCount = 0;
    CubeMapSampler m_broad{0};
    std::vector<PairEntry> m_pairs;  // sorted by (lower, higher) after finish()
    std::vector<std::vector<Neighbour>> m_neighbours;
};

}  // namespace unbolt::gpu
