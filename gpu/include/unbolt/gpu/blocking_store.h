// The compact blocking store: per pair of parts, which sampled motions of one are blocked by
// the other. Only pairs that block something are kept. Broad samples are stored for the lower
// part index moving, each pair's mask compact (empty, full, bits or runs) in one flat buffer;
// the other order is the antipodal remap (C_BA = −C_AB). Dense cones, depths
// and dual midpoints depend on the moving part's own principal frame, so they are stored per
// ordered pair (flat DirectedRecords, by moving part, then blocker) and answered through
// MotionQueries.
#pragma once

#include "unbolt/gpu/direction_samplers.h"
#include "unbolt/gpu/motion_queries.h"
#include "unbolt/gpu/sample_mask.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace unbolt::gpu {

// Bytes the store spends on each kind of sample (in memory).
struct StoreSizes {
    std::size_t broad = 0, dense = 0, depth = 0, dual = 0, total = 0;
};

// Samples on which two stores of the same scene and layout disagree (depths compared bit for
// bit): what the CUDA backend must never differ in from the CPU backend.
struct StoreDifferences {
    std::size_t broad = 0, dense = 0, depth = 0, dual = 0;
    std::size_t compared = 0;  // samples looked at (set in either store), depths included
    std::size_t total() const { return broad + dense + depth + dual; }
};

class BlockingStore {
public:
    BlockingStore() = default;
    BlockingStore(std::uint32_t partCount, int broadResolution);

    std::uint32_t partCount() const { return m_partCount; }
    const CubeMapSampler& broadSampler() const { return m_broad; }

    // Records the broad mask of `lower` moving against `higher` (lower < higher), if non-empty.
    void setBroad(std::uint32_t lower, std::uint32_t higher, SampleMask mask);
    // The layout of dense and dual samples and every part's principal axes (world frame).
    void setMotionLayout(MotionLayout layout, std::vector<MotionAxes> axes);
    // Records the dense, depth and dual blocking of `moving` against blocking.blocker, if any.
    void setDirected(std::uint32_t moving, DirectedBlocking blocking);
    // Call once after the last set*: sorts, lays the directed records out flat and builds the
    // per-part index.
    void finish();

    bool broadBlocked(std::uint32_t moving, std::uint32_t blocker, std::uint32_t sample) const;
    // Parts blocking `moving` along broad `sample`, among those with present[p] (all if empty).
    std::vector<std::uint32_t> broadBlockers(std::uint32_t moving, std::uint32_t sample,
                                             const std::vector<char>& present = {}) const;
    // Whether some present part blocks `moving` along broad `sample` (broadBlockers non-empty).
    bool anyBroadBlocker(std::uint32_t moving, std::uint32_t sample, const std::vector<char>& present = {}) const;
    // Samples along which `moving` is free of every present part.
    SampleMask freeBroadSamples(std::uint32_t moving, const std::vector<char>& present = {}) const;
    // The broad mask of `moving` against `blocker` (empty mask when nothing is blocked).
    SampleMask broadMask(std::uint32_t moving, std::uint32_t blocker) const;
    // The parts that share a stored broad pair with `part` (either order), ascending.
    std::vector<std::uint32_t> broadPartners(std::uint32_t part) const;
    // The same for a group of parts moving as one (a fused partition): the OR over members,
    // members never block each other.
    std::vector<std::uint32_t> broadBlockers(std::span<const std::uint32_t> members, std::uint32_t sample,
                                             const std::vector<char>& present = {}) const;
    SampleMask freeBroadSamples(std::span<const std::uint32_t> members, const std::vector<char>& present = {}) const;

    // Dense, depth and dual queries for one part (see motion_queries.h).
    const MotionLayout& motionLayout() const { return m_layout; }
    bool hasMotionSamples() const { return !m_axes.empty(); }
    const MotionAxes& axes(std::uint32_t part) const { return m_axes[part]; }
    MotionQueries motions(std::uint32_t moving) const;
    // The directed record of `moving` against `blocker`, or nullopt when it blocks nothing.
    std::optional<DirectedRecord> directed(std::uint32_t moving, std::uint32_t blocker) const;

    std::size_t storedPairs() const { return m_pairs.size(); }
    std::size_t storedDirectedPairs() const { return m_records.size(); }
    std::size_t byteSize() const { return sizes().total; }
    StoreSizes sizes() const;

    std::vector<std::uint8_t> serialize() const;
    static BlockingStore deserialize(std::span<const std::uint8_t> bytes);
    // The same bytes handed to `sink` a piece at a time (about a megabyte each), so that a
    // store of gigabytes is never held twice in memory.
    using ByteSink = std::function<void(std::span<const std::uint8_t>)>;
    void serialize(const ByteSink& sink) const;
    // Reads `totalBytes` bytes from `source`, which returns the next piece on each call (valid
    // until the next call; empty once there is no more). Pieces may split values anywhere.
    using ByteSource = std::function<std::span<const std::uint8_t>()>;
    static BlockingStore deserialize(std::uint64_t totalBytes, const ByteSource& source);

    bool operator==(const BlockingStore& other) const;
    // Equal up to depths within `depthTolerance` (relative to the assembly diameter): stores
    // built with and without the catalog sample each pair against differently rounded
    // primitives, so first-hit distances may differ in their last bits.
    bool equivalent(const BlockingStore& other, double depthTolerance = 1e-9) const;
    StoreDifferences differences(const BlockingStore& other) const;

private:
    struct PairEntry {
        std::uint32_t lower, higher;
        std::uint64_t words;  // first word of the compact mask in m_broadWords
        std::uint32_t wordCount;
        MaskEncoding encoding;
    };
    struct Neighbour {
        std::uint32_t other;
        std::uint32_t pair;  // index into m_pairs
    };
    const PairEntry* findPair(std::uint32_t a, std::uint32_t b) const;
    MaskView broadView(const PairEntry& pair) const
    {
        return {pair.encoding, m_broad.sampleCount(),
                std::span<const std::uint32_t>(m_broadWords.data() + pair.words, pair.wordCount)};
    }
    // Appends a pair as setBroad does, an empty mask included (old files may hold them).
    void appendBroad(std::uint32_t lower, std::uint32_t higher, MaskEncoding encoding,
                     std::span<const std::uint32_t> words);
    void layOutBroadInPairOrder();

    std::uint32_t m_partCount = 0;
    CubeMapSampler m_broad{0};
    std::vector<PairEntry> m_pairs;                    // sorted by (lower, higher) after finish()
    std::vector<std::uint32_t> m_broadWords;           // the pairs' mask words, in pair order after finish()
    std::vector<std::vector<Neighbour>> m_neighbours;  // per part, the pairs that block most first
    DirectedRecordRange partRecords(std::uint32_t moving) const;

    MotionLayout m_layout;
    std::vector<MotionAxes> m_axes;                           // per part; empty: no motion samples
    DirectedRecords m_records;                                // by moving part, then blocker
    std::vector<std::uint64_t> m_firstRecord;                 // per part, and the end: index into m_records
    std::vector<std::vector<DirectedBlocking>> m_unfinished;  // set by setDirected, until finish()
};

}  // namespace unbolt::gpu
