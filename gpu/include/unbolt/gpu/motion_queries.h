// Dense-cone, depth and dual-translation blocking of one moving unit (a part, or a fused group
// sampled on demand) against the other parts, and the queries the planner asks of it given
// the parts that remain (DESIGN.md §4).
#pragma once

#include "unbolt/gpu/direction_samplers.h"
#include "unbolt/gpu/sample_mask.h"

#include <array>
#include <bit>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace unbolt::gpu {

// What one blocker does to one moving unit (the form the samplers build; stores hold it flat,
// see DirectedRecords).
struct DirectedBlocking {
    std::uint32_t blocker = 0;
    std::array<CompactMask, 6> dense;  // over the cone samples around principal direction K
    // Distance along principal direction K (the exact axis) to the first hit; infinity: none.
    std::array<double, 6> depth{infinity(), infinity(), infinity(), infinity(), infinity(), infinity()};
    CompactMask dual;  // secondary blocking over the dual samples j·N + i

    static constexpr double infinity() { return std::numeric_limits<double>::infinity(); }
    bool empty() const;
    bool operator==(const DirectedBlocking&) const = default;
};

// One record of DirectedRecords, read in place. Finite depths and mask words live in the
// container's shared buffers, so a record costs no allocation of its own.
struct DirectedEntry {
    std::uint32_t blocker = 0;
    std::uint8_t finite = 0;                 // bit K: depth K is finite (stored)
    std::array<MaskEncoding, 7> encoding{};  // the six cones, then the dual mask
    std::uint64_t depths = 0;                // first finite depth in the depth buffer
    std::uint64_t words = 0;                 // first mask word in the word buffer
    std::array<std::uint32_t, 7> ends{};     // end of mask k's words, relative to `words`
};

class DirectedRecord {
public:
    DirectedRecord(const DirectedEntry& entry, const double* depths, const std::uint32_t* words,
                   std::uint32_t coneSamples, std::uint32_t dualSamples)
        : m_entry(&entry), m_depths(depths), m_words(words), m_coneSamples(coneSamples), m_dualSamples(dualSamples)
    {
    }
    std::uint32_t blocker() const { return m_entry->blocker; }
    bool anyDepth() const { return m_entry->finite != 0; }
    double depth(int k) const
    {
        const unsigned finite = m_entry->finite;
        if (!(finite >> k & 1))
            return DirectedBlocking::infinity();
        return m_depths[m_entry->depths + unsigned(std::popcount(finite & ((1u << k) - 1)))];
    }
    std::array<double, 6> depths() const;
    MaskView dense(int k) const { return mask(k, m_coneSamples); }
    MaskView dual() const { return mask(6, m_dualSamples); }
    DirectedBlocking toBlocking() const;  // an owning copy

private:
    MaskView mask(int k, std::uint32_t size) const
    {
        const std::uint32_t first = k == 0 ? 0 : m_entry->ends[std::size_t(k - 1)];
        return {
            m_entry->encoding[std::size_t(k)], size,
            std::span<const std::uint32_t>(m_words + m_entry->words + first, m_entry->ends[std::size_t(k)] - first)};
    }

    const DirectedEntry* m_entry;
    const double* m_depths;
    const std::uint32_t* m_words;
    std::uint32_t m_coneSamples, m_dualSamples;
};

// A run of records (one unit's, by blocker) inside a DirectedRecords: iterates DirectedRecord.
class DirectedRecordRange {
public:
    class iterator {
    public:
        using value_type = DirectedRecord;
        using difference_type = std::ptrdiff_t;
        iterator() = default;
        iterator(const DirectedRecordRange* range, const DirectedEntry* at) : m_range(range), m_at(at) {}
        DirectedRecord operator*() const { return m_range->record(*m_at); }
        iterator& operator++()
        {
            ++m_at;
            return *this;
        }
        iterator operator++(int)
        {
            iterator before = *this;
            ++m_at;
            return before;
        }
        bool operator==(const iterator& other) const { return m_at == other.m_at; }

    private:
        const DirectedRecordRange* m_range = nullptr;
        const DirectedEntry* m_at = nullptr;
    };

    DirectedRecordRange() = default;
    DirectedRecordRange(std::span<const DirectedEntry> entries, const double* depths, const std::uint32_t* words,
                        std::uint32_t coneSamples, std::uint32_t dualSamples)
        : m_entries(entries), m_depths(depths), m_words(words), m_coneSamples(coneSamples), m_dualSamples(dualSamples)
    {
    }
    std::size_t size() const { return m_entries.size(); }
    bool empty() const { return m_entries.empty(); }
    DirectedRecord operator[](std::size_t i) const { return record(m_entries[i]); }
    iterator begin() const { return {this, m_entries.data()}; }
    iterator end() const { return {this, m_entries.data() + m_entries.size()}; }
    std::span<const DirectedEntry> entries() const { return m_entries; }

private:
    DirectedRecord record(const DirectedEntry& e) const { return {e, m_depths, m_words, m_coneSamples, m_dualSamples}; }

    std::span<const DirectedEntry> m_entries;
    const double* m_depths = nullptr;
    const std::uint32_t* m_words = nullptr;
    std::uint32_t m_coneSamples = 0, m_dualSamples = 0;
};

// Directed records held flat: one fixed-size entry per record and two shared buffers (finite
// depths, mask words), so a store of a million records is a few big arrays, not millions of
// small heap objects, and reading one is a bounded parse without allocations per record.
class DirectedRecords {
public:
    DirectedRecords() = default;
    DirectedRecords(std::uint32_t coneSamples, std::uint32_t dualSamples)
        : m_coneSamples(coneSamples), m_dualSamples(dualSamples)
    {
    }

    std::uint32_t coneSamples() const { return m_coneSamples; }
    std::uint32_t dualSamples() const { return m_dualSamples; }
    std::size_t size() const { return m_entries.size(); }
    bool empty() const { return m_entries.empty(); }
    DirectedRecord operator[](std::size_t i) const { return range()[i]; }
    DirectedRecordRange range(std::size_t first, std::size_t last) const
    {
        return {std::span<const DirectedEntry>(m_entries).subspan(first, last - first), m_depths.data(), m_words.data(),
                m_coneSamples, m_dualSamples};
    }
    DirectedRecordRange range() const { return range(0, m_entries.size()); }

    // Appends `r` (its masks over coneSamples() and dualSamples() samples).
    void append(const DirectedBlocking& r);
    // Appends a record from its parts, validated: throws StoreFormatError when the depths or
    // masks are inconsistent. `masks` holds the seven masks' words back to back.
    void appendChecked(std::uint32_t blocker, std::uint8_t finite, std::span<const double> depths,
                       const std::array<MaskEncoding, 7>& encoding, const std::array<std::uint32_t, 7>& counts,
                       std::span<const std::uint32_t> masks);
    void reserve(std::size_t records, std::size_t depths, std::size_t words);

    std::size_t depthCount() const { return m_depths.size(); }
    std::size_t wordCount() const { return m_words.size(); }
    std::size_t byteSize() const
    {
        return m_entries.size() * sizeof(DirectedEntry) + m_depths.size() * sizeof(double) +
               m_words.size() * sizeof(std::uint32_t);
    }
    bool operator==(const DirectedRecords&) const;
    // Sets each depth within `tolerance` of the same depth in `reference` to that value (when
    // the two hold the same number of depths): equal up to rounding then compares equal.
    void snapDepths(const DirectedRecords& reference, double tolerance);

private:
    std::uint32_t m_coneSamples = 0, m_dualSamples = 0;
    std::vector<DirectedEntry> m_entries;
    std::vector<double> m_depths;
    std::vector<std::uint32_t> m_words;
};

// A straight motion from a dense cone.
struct ConeMotion {
    int axis = 0;
    std::uint32_t sample = 0;
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
};

// A dual translation: `length` along `first` (to midpoint i), then along `second` to infinity.
struct DualMotion {
    int axisA = 0, axisB = 0, midpoint = 0;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    double length = 0;
    Eigen::Vector3d second = Eigen::Vector3d::Zero();
};

// Queries over one unit's directed records. `present[p]` says which parts remain (all when
// empty); the unit's own members never appear among the records. Holds references: keep the
// layout, axes and records alive while it is used.
class MotionQueries {
public:
    MotionQueries(const MotionLayout& layout, const MotionAxes& axes, DirectedRecordRange records)
        : m_layout(&layout), m_axes(&axes), m_records(records)
    {
    }

    const MotionAxes& axes() const { return *m_axes; }
    const MotionLayout& layout() const { return *m_layout; }
    // The unit's records, by blocker: what a caller that keeps its own present-state needs.
    // By value, so that `for (auto r : store.motions(p).records())` does not dangle.
    DirectedRecordRange records() const { return m_records; }
    ConeMotion coneSample(int axis, std::uint32_t sample) const;
    DualMotion dualSample(int axisA, int axisB, int midpoint) const;

    // Cone samples around direction K that no present part blocks.
    SampleMask freeConeSamples(int axis, const std::vector<char>& present = {}) const;
    // The first cone sample around direction K, nearest the axis first (ties by id), that no
    // present part blocks and `accept` takes; what freeConeSamples gives, without expanding
    // every mask (planning asks this for every unit it peels).
    std::optional<std::uint32_t> firstFreeConeSample(int axis, const std::vector<char>& present,
                                                     const std::function<bool(std::uint32_t)>& accept) const;
    // Along K the unit is free iff some cone sample is free of all present blockers; the motion
    // is the centre sample if free, else the free sample nearest to the axis (ties by id).
    std::optional<ConeMotion> coneMotion(int axis, const std::vector<char>& present = {}) const;
    // The nearest present primary hit along direction K (infinity: none).
    double primaryDepth(int axis, const std::vector<char>& present = {}) const;
    // Midpoints i of pair (Kα, Kβ) with s_i below the nearest present primary hit along Kα
    // and no present secondary blocker at i.
    SampleMask feasibleDualMidpoints(int axisA, int axisB, const std::vector<char>& present = {}) const;
    // Every feasible dual motion, by pair index, then midpoint.
    std::vector<DualMotion> feasibleDualMotions(const std::vector<char>& present = {}) const;

    // Present parts that block cone sample `sample` around K.
    std::vector<std::uint32_t> coneBlockers(int axis, std::uint32_t sample,
                                            const std::vector<char>& present = {}) const;
    // Present parts that make dual midpoint i infeasible: a primary hit along Kα at or before
    // s_i, or a secondary block at i.
    std::vector<std::uint32_t> dualBlockers(int axisA, int axisB, int midpoint,
                                            const std::vector<char>& present = {}) const;

private:
    bool counts(const DirectedRecord& r, const std::vector<char>& present) const
    {
        return present.empty() || present[r.blocker()];
    }

    const MotionLayout* m_layout;
    const MotionAxes* m_axes;
    DirectedRecordRange m_records;
};

}  // namespace unbolt::gpu
