// The sparse blocking store and its binary form (see blocking_store.h).
#include "unbolt/gpu/blocking_store.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace unbolt::gpu {
namespace {

constexpr std::uint32_t kMagic = 0x4B4C4255;  // "UBLK"
// 1: broad samples only; 2: directed records with a 5-byte header per mask (both still read);
// 3: records grouped by moving part, the seven mask encodings packed in 14 bits and a word
// count only for run lists (about 40% of version 2's bytes).
constexpr std::uint32_t kVersion = 3;

class Writer {
public:
    template <typename T>
    void put(const T& value)
    {
        const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
        m_bytes.insert(m_bytes.end(), p, p + sizeof(T));
    }
    void putWords(std::span<const std::uint32_t> words)
    {
        const auto* p = reinterpret_cast<const std::uint8_t*>(words.data());
        m_bytes.insert(m_bytes.end(), p, p + words.size_bytes());
    }
    std::vector<std::uint8_t> take() { return std::move(m_bytes); }

private:
    std::vector<std::uint8_t> m_bytes;
};

class Reader {
public:
    explicit Reader(std::span<const std::uint8_t> bytes) : m_bytes(bytes) {}
    template <typename T>
    T get()
    {
        if (m_offset + sizeof(T) > m_bytes.size())
            throw StoreFormatError("blocking data is truncated");
        T value;
        std::memcpy(&value, m_bytes.data() + m_offset, sizeof(T));
        m_offset += sizeof(T);
        return value;
    }
    // Appends `count` 32-bit words to `out`.
    void getWords(std::size_t count, std::vector<std::uint32_t>& out)
    {
        if (count > remaining() / 4)
            throw StoreFormatError("blocking data is truncated");
        const std::size_t at = out.size();
        out.resize(at + count);
        std::memcpy(out.data() + at, m_bytes.data() + m_offset, count * 4);
        m_offset += count * 4;
    }
    std::size_t remaining() const { return m_bytes.size() - m_offset; }

private:
    std::span<const std::uint8_t> m_bytes;
    std::size_t m_offset = 0;
};

// dst bits [to, to + length) |= src bits [from, from + length), a word at a time.
void orBitRange(const SampleMask& src, std::uint32_t from, std::uint32_t length, SampleMask& dst, std::uint32_t to)
{
    const std::vector<std::uint64_t>& in = src.words();
    std::vector<std::uint64_t>& out = dst.words();
    for (std::uint32_t k = 0; k < length; k += 64) {
        const std::uint32_t n = std::min<std::uint32_t>(64, length - k);
        const std::uint32_t i = (from + k) >> 6, shift = (from + k) & 63;
        std::uint64_t bits = in[i] >> shift;
        if (shift && i + 1 < in.size())
            bits |= in[i + 1] << (64 - shift);
        if (n < 64)
            bits &= (std::uint64_t(1) << n) - 1;
        const std::uint32_t j = (to + k) >> 6, offset = (to + k) & 63;
        out[j] |= bits << offset;
        if (offset && j + 1 < out.size())
            out[j + 1] |= bits >> (64 - offset);
    }
}

// out |= the antipodal remap of `mask`: pixel p of face f is pixel p of face f ^ 1.
void orAntipodal(const SampleMask& mask, const CubeMapSampler& sampler, SampleMask& out)
{
    const std::uint32_t perFace = std::uint32_t(sampler.resolution() * sampler.resolution());
    for (std::uint32_t face = 0; face < 6; ++face)
        orBitRange(mask, face * perFace, perFace, out, (face ^ 1u) * perFace);
}

}  // namespace

BlockingStore::BlockingStore(std::uint32_t partCount, int broadResolution)
    : m_partCount(partCount), m_broad(broadResolution)
{
}

void BlockingStore::setBroad(std::uint32_t lower, std::uint32_t higher, SampleMask mask)
{
    if (mask.any())
        m_pairs.push_back({lower, higher, std::move(mask)});
}

void BlockingStore::finish()
{
    std::sort(m_pairs.begin(), m_pairs.end(), [](const PairEntry& x, const PairEntry& y) {
        return std::tie(x.lower, x.higher) < std::tie(y.lower, y.higher);
    });
    m_neighbours.assign(m_partCount, {});
    for (std::uint32_t i = 0; i < m_pairs.size(); ++i) {
        m_neighbours[m_pairs[i].lower].push_back({m_pairs[i].higher, i});
        m_neighbours[m_pairs[i].higher].push_back({m_pairs[i].lower, i});
    }
    // The pairs that block most come first, so that "is it blocked?" is usually answered by
    // the first neighbours (the antipodal remap keeps a mask's count).
    std::vector<std::uint32_t> blocked(m_pairs.size());
    for (std::uint32_t i = 0; i < m_pairs.size(); ++i)
        blocked[i] = m_pairs[i].broad.count();
    for (std::vector<Neighbour>& list : m_neighbours)
        std::sort(list.begin(), list.end(), [&](const Neighbour& x, const Neighbour& y) {
            return blocked[x.pair] != blocked[y.pair] ? blocked[x.pair] > blocked[y.pair] : x.other < y.other;
        });
    if (std::all_of(m_unfinished.begin(), m_unfinished.end(),
                    [](const std::vector<DirectedBlocking>& part) { return part.empty(); }))
        return;
    // Records already laid out (a second finish) join the new ones, part by part.
    DirectedRecords records(m_records.coneSamples(), m_records.dualSamples());
    std::vector<std::uint64_t> first(m_partCount + 1, 0);
    for (std::uint32_t p = 0; p < m_partCount; ++p) {
        std::vector<DirectedBlocking> part =
            p < m_unfinished.size() ? std::move(m_unfinished[p]) : std::vector<DirectedBlocking>();
        for (const DirectedRecord r : partRecords(p))
            part.push_back(r.toBlocking());
        std::sort(part.begin(), part.end(),
                  [](const DirectedBlocking& x, const DirectedBlocking& y) { return x.blocker < y.blocker; });
        first[p] = records.size();
        for (const DirectedBlocking& r : part)
            records.append(r);
    }
    first[m_partCount] = records.size();
    m_records = std::move(records);
    m_firstRecord = std::move(first);
    m_unfinished.clear();
}

void BlockingStore::setMotionLayout(MotionLayout layout, std::vector<MotionAxes> axes)
{
    m_layout = std::move(layout);
    m_axes = std::move(axes);
    m_records = DirectedRecords(m_layout.cone.sampleCount(), m_layout.dualSampleCount());
    m_firstRecord.assign(m_partCount + 1, 0);
    m_unfinished.clear();
}

void BlockingStore::setDirected(std::uint32_t moving, DirectedBlocking blocking)
{
    if (blocking.empty())
        return;
    if (m_unfinished.size() < m_partCount)
        m_unfinished.resize(m_partCount);
    m_unfinished[moving].push_back(std::move(blocking));
}

DirectedRecordRange BlockingStore::partRecords(std::uint32_t moving) const
{
    if (std::size_t(moving) + 1 >= m_firstRecord.size())
        return m_records.range(0, 0);
    return m_records.range(m_firstRecord[moving], m_firstRecord[moving + 1]);
}

MotionQueries BlockingStore::motions(std::uint32_t moving) const
{
    static const MotionAxes noAxes;
    return MotionQueries(m_layout, moving < m_axes.size() ? m_axes[moving] : noAxes, partRecords(moving));
}

std::optional<DirectedRecord> BlockingStore::directed(std::uint32_t moving, std::uint32_t blocker) const
{
    const DirectedRecordRange records = partRecords(moving);
    const std::span<const DirectedEntry> entries = records.entries();
    auto it = std::lower_bound(entries.begin(), entries.end(), blocker,
                               [](const DirectedEntry& e, std::uint32_t b) { return e.blocker < b; });
    if (it == entries.end() || it->blocker != blocker)
        return std::nullopt;
    return records[std::size_t(it - entries.begin())];
}

std::vector<std::uint32_t> BlockingStore::broadBlockers(std::span<const std::uint32_t> members, std::uint32_t sample,
                                                        const std::vector<char>& present) const
{
    std::vector<char> others = present.empty() ? std::vector<char>(m_partCount, 1) : present;
    for (std::uint32_t m : members)
        others[m] = 0;
    std::vector<std::uint32_t> blockers;
    for (std::uint32_t m : members)
        for (std::uint32_t b : broadBlockers(m, sample, others))
            blockers.push_back(b);
    std::sort(blockers.begin(), blockers.end());
    blockers.erase(std::unique(blockers.begin(), blockers.end()), blockers.end());
    return blockers;
}

SampleMask BlockingStore::freeBroadSamples(std::span<const std::uint32_t> members,
                                           const std::vector<char>& present) const
{
    std::vector<char> others = present.empty() ? std::vector<char>(m_partCount, 1) : present;
    for (std::uint32_t m : members)
        others[m] = 0;
    SampleMask free(m_broad.sampleCount());
    for (std::uint32_t s = 0; s < free.size(); ++s)
        free.set(s);
    for (std::uint32_t m : members) {
        const SampleMask own = freeBroadSamples(m, others);
        for (std::size_t w = 0; w < free.words().size(); ++w)
            free.words()[w] &= own.words()[w];
    }
    return free;
}

StoreSizes BlockingStore::sizes() const
{
    StoreSizes sizes;
    for (const PairEntry& p : m_pairs)
        sizes.broad += sizeof(PairEntry) + p.broad.words().size() * sizeof(std::uint64_t);
    // A record's entry counts as depth (blocker, flags, offsets); its words as dense or dual.
    for (const DirectedRecord r : m_records.range()) {
        for (int k = 0; k < 6; ++k)
            sizes.dense += r.dense(k).data().size() * sizeof(std::uint32_t);
        sizes.dual += r.dual().data().size() * sizeof(std::uint32_t);
    }
    sizes.depth = m_records.size() * sizeof(DirectedEntry) + m_records.depthCount() * sizeof(double);
    sizes.total = sizeof(*this) + sizes.broad + sizes.dense + sizes.depth + sizes.dual +
                  m_axes.size() * sizeof(MotionAxes) + m_firstRecord.size() * sizeof(std::uint64_t);
    return sizes;
}

const BlockingStore::PairEntry* BlockingStore::findPair(std::uint32_t a, std::uint32_t b) const
{
    if (a > b)
        std::swap(a, b);
    auto it = std::lower_bound(m_pairs.begin(), m_pairs.end(), std::make_pair(a, b),
                               [](const PairEntry& e, const std::pair<std::uint32_t, std::uint32_t>& key) {
                                   return std::make_pair(e.lower, e.higher) < key;
                               });
    return it != m_pairs.end() && it->lower == a && it->higher == b ? &*it : nullptr;
}

bool BlockingStore::broadBlocked(std::uint32_t moving, std::uint32_t blocker, std::uint32_t sample) const
{
    const PairEntry* pair = findPair(moving, blocker);
    if (!pair)
        return false;
    return pair->broad.test(moving == pair->lower ? sample : m_broad.antipode(sample));
}

std::vector<std::uint32_t> BlockingStore::broadBlockers(std::uint32_t moving, std::uint32_t sample,
                                                        const std::vector<char>& present) const
{
    std::vector<std::uint32_t> blockers;
    for (const Neighbour& n : m_neighbours[moving]) {
        if (!present.empty() && !present[n.other])
            continue;
        const PairEntry& pair = m_pairs[n.pair];
        if (pair.broad.test(moving == pair.lower ? sample : m_broad.antipode(sample)))
            blockers.push_back(n.other);
    }
    std::sort(blockers.begin(), blockers.end());
    return blockers;
}

bool BlockingStore::anyBroadBlocker(std::uint32_t moving, std::uint32_t sample, const std::vector<char>& present) const
{
    for (const Neighbour& n : m_neighbours[moving]) {
        if (!present.empty() && !present[n.other])
            continue;
        const PairEntry& pair = m_pairs[n.pair];
        if (pair.broad.test(moving == pair.lower ? sample : m_broad.antipode(sample)))
            return true;
    }
    return false;
}

SampleMask BlockingStore::broadMask(std::uint32_t moving, std::uint32_t blocker) const
{
    SampleMask mask(m_broad.sampleCount());
    const PairEntry* pair = findPair(moving, blocker);
    if (!pair)
        return mask;
    if (moving == pair->lower)
        return pair->broad;
    orAntipodal(pair->broad, m_broad, mask);
    return mask;
}

std::vector<std::uint32_t> BlockingStore::broadPartners(std::uint32_t part) const
{
    std::vector<std::uint32_t> partners;
    if (part < m_neighbours.size())
        for (const Neighbour& n : m_neighbours[part])
            partners.push_back(n.other);
    std::sort(partners.begin(), partners.end());
    return partners;
}

SampleMask BlockingStore::freeBroadSamples(std::uint32_t moving, const std::vector<char>& present) const
{
    // Masks stored for the other order are ORed as stored and remapped once at the end (the
    // antipodal remap distributes over OR): a part of a big assembly has hundreds of pairs.
    // The neighbours that block most come first: after 2, 4, 8, … of them, stop once their
    // union already blocks every sample (usual for a part that cannot move yet).
    SampleMask blocked(m_broad.sampleCount()), reversed(m_broad.sampleCount());
    std::size_t ored = 0, nextCheck = 2;
    for (const Neighbour& n : m_neighbours[moving]) {
        if (!present.empty() && !present[n.other])
            continue;
        const PairEntry& pair = m_pairs[n.pair];
        (moving == pair.lower ? blocked : reversed) |= pair.broad;
        if (++ored == nextCheck) {
            nextCheck *= 2;
            SampleMask both = blocked;
            orAntipodal(reversed, m_broad, both);
            if (both.count() == both.size())
                return SampleMask(m_broad.sampleCount());
        }
    }
    orAntipodal(reversed, m_broad, blocked);
    SampleMask free(m_broad.sampleCount());
    for (std::size_t w = 0; w < free.words().size(); ++w)
        free.words()[w] = ~blocked.words()[w];
    if (const std::uint32_t tail = free.size() & 63; tail != 0)
        free.words().back() &= (std::uint64_t(1) << tail) - 1;
    return free;
}

namespace {

constexpr std::uint16_t encodingBits(const std::array<MaskEncoding, 7>& encoding)
{
    std::uint16_t bits = 0;
    for (std::size_t k = 0; k < 7; ++k)
        bits |= std::uint16_t(unsigned(encoding[k]) << (2 * k));
    return bits;
}

std::uint8_t finiteFlags(const DirectedRecord& r)
{
    std::uint8_t finite = 0;
    for (int k = 0; k < 6; ++k)
        finite |= std::uint8_t((r.depth(k) < DirectedBlocking::infinity() ? 1 : 0) << k);
    return finite;
}

// The finite depths that `finite` flags, in axis order.
void readDepths(Reader& in, std::uint8_t finite, std::vector<double>& depths)
{
    depths.clear();
    for (int k = 0; k < 6; ++k)
        if (finite & (1 << k))
            depths.push_back(in.get<double>());
}

// Reads the directed records of version 2: (moving, blocker, flags, depths, then per mask its
// encoding, word count and words), sorted by (moving, blocker).
void readDirectedV2(Reader& in, std::uint32_t parts, DirectedRecords& flat, std::vector<std::uint64_t>& first)
{
    const std::uint64_t records = in.get<std::uint64_t>();
    if (records > in.remaining() / 44)
        throw StoreFormatError("blocking data is truncated");
    flat.reserve(records, std::min<std::uint64_t>(6 * records, in.remaining() / 8), in.remaining() / 4);
    std::uint32_t previousMoving = 0, previousBlocker = 0;
    std::vector<double> depths;
    std::vector<std::uint32_t> words;
    for (std::uint64_t i = 0; i < records; ++i) {
        const std::uint32_t moving = in.get<std::uint32_t>();
        const std::uint32_t blocker = in.get<std::uint32_t>();
        if (moving >= parts || blocker >= parts || moving == blocker ||
            (i > 0 && std::tie(moving, blocker) <= std::tie(previousMoving, previousBlocker)))
            throw StoreFormatError("blocking data is corrupt (directed pair out of order or range)");
        for (std::uint32_t p = i > 0 ? previousMoving + 1 : 0; p <= moving; ++p)
            first[p] = i;
        previousMoving = moving;
        previousBlocker = blocker;
        const std::uint8_t finite = in.get<std::uint8_t>();
        if (finite >= 64)
            throw StoreFormatError("blocking data is corrupt (depth flags)");
        readDepths(in, finite, depths);
        std::array<MaskEncoding, 7> encoding;
        std::array<std::uint32_t, 7> counts;
        words.clear();
        for (std::size_t k = 0; k < 7; ++k) {
            encoding[k] = MaskEncoding(in.get<std::uint8_t>());
            counts[k] = in.get<std::uint32_t>();
            in.getWords(counts[k], words);
        }
        flat.appendChecked(blocker, finite, depths, encoding, counts, words);
    }
    for (std::uint32_t p = records > 0 ? previousMoving + 1 : 0; p <= parts; ++p)
        first[p] = records;
}

void writeDirectedV3(Writer& out, std::uint32_t parts, const std::vector<std::uint64_t>& first,
                     const DirectedRecords& records)
{
    out.put(std::uint64_t(records.size()));
    for (std::uint32_t p = 0; p < parts; ++p)
        out.put(std::uint32_t(first[p + 1] - first[p]));
    for (const DirectedRecord r : records.range()) {
        std::array<MaskEncoding, 7> encoding;
        for (int k = 0; k < 7; ++k)
            encoding[std::size_t(k)] = (k < 6 ? r.dense(k) : r.dual()).encoding();
        const std::uint8_t finite = finiteFlags(r);
        out.put(r.blocker());
        out.put(finite);
        out.put(encodingBits(encoding));
        for (int k = 0; k < 6; ++k)
            if (finite & (1 << k))
                out.put(r.depth(k));
        for (int k = 0; k < 7; ++k)
            if (encoding[std::size_t(k)] == MaskEncoding::Runs)
                out.put(std::uint32_t((k < 6 ? r.dense(k) : r.dual()).data().size()));
        for (int k = 0; k < 7; ++k)
            out.putWords((k < 6 ? r.dense(k) : r.dual()).data());
    }
}

// Version 3: the record count, each part's number of records, then per record the blocker,
// the depth flags, the packed encodings, the finite depths, the run lists' word counts and the
// masks' words.
void readDirectedV3(Reader& in, std::uint32_t parts, DirectedRecords& flat, std::vector<std::uint64_t>& first)
{
    const std::uint64_t records = in.get<std::uint64_t>();
    if (records > in.remaining() / 7 || std::uint64_t(parts) * 4 > in.remaining())
        throw StoreFormatError("blocking data is truncated");
    std::uint64_t total = 0;
    for (std::uint32_t p = 0; p < parts; ++p) {
        first[p] = total;
        total += in.get<std::uint32_t>();
    }
    first[parts] = total;
    if (total != records)
        throw StoreFormatError("blocking data is corrupt (record counts)");
    flat.reserve(records, std::min<std::uint64_t>(6 * records, in.remaining() / 8), in.remaining() / 4);
    const std::uint32_t bitWords[2] = {(flat.coneSamples() + 31) / 32, (flat.dualSamples() + 31) / 32};
    std::vector<double> depths;
    std::vector<std::uint32_t> words;
    for (std::uint32_t moving = 0; moving < parts; ++moving)
        for (std::uint64_t i = first[moving]; i < first[moving + 1]; ++i) {
            const std::uint32_t blocker = in.get<std::uint32_t>();
            if (blocker >= parts || blocker == moving ||
                (i > first[moving] && blocker <= flat[std::size_t(i - 1)].blocker()))
                throw StoreFormatError("blocking data is corrupt (directed pair out of order or range)");
            const std::uint8_t finite = in.get<std::uint8_t>();
            const std::uint16_t packed = in.get<std::uint16_t>();
            if (finite >= 64 || packed >> 14 != 0)
                throw StoreFormatError("blocking data is corrupt (record flags)");
            readDepths(in, finite, depths);
            std::array<MaskEncoding, 7> encoding;
            std::array<std::uint32_t, 7> counts{};
            std::uint64_t count = 0;
            for (std::size_t k = 0; k < 7; ++k) {
                encoding[k] = MaskEncoding(packed >> (2 * k) & 3);
                if (encoding[k] == MaskEncoding::Bits)
                    counts[k] = bitWords[k < 6 ? 0 : 1];
                else if (encoding[k] == MaskEncoding::Runs)
                    counts[k] = in.get<std::uint32_t>();
                count += counts[k];
            }
            words.clear();
            in.getWords(count, words);
            flat.appendChecked(blocker, finite, depths, encoding, counts, words);
        }
}

}  // namespace

std::vector<std::uint8_t> BlockingStore::serialize() const
{
    Writer out;
    out.put(kMagic);
    out.put(kVersion);
    out.put(m_partCount);
    out.put(std::int32_t(m_broad.resolution()));
    out.put(std::uint64_t(m_pairs.size()));
    for (const PairEntry& p : m_pairs) {
        out.put(p.lower);
        out.put(p.higher);
        for (std::uint64_t w : p.broad.words())
            out.put(w);
    }
    // Motion samples: the layout, the parts' axes, then the directed records.
    out.put(std::uint8_t(hasMotionSamples() ? 1 : 0));
    if (!hasMotionSamples())
        return out.take();
    out.put(std::int32_t(m_layout.cone.resolution()));
    out.put(m_layout.cone.halfAngle());
    out.put(std::int32_t(m_layout.dualMidpoints));
    out.put(m_layout.diameter);
    for (const MotionAxes& a : m_axes) {
        for (int i = 0; i < 9; ++i)
            out.put(a.axes(i % 3, i / 3));
        for (int i = 0; i < 3; ++i)
            out.put(a.extent[i]);
    }
    writeDirectedV3(out, m_partCount, m_firstRecord, m_records);
    return out.take();
}

BlockingStore BlockingStore::deserialize(std::span<const std::uint8_t> bytes)
{
    Reader in(bytes);
    if (in.get<std::uint32_t>() != kMagic)
        throw StoreFormatError("blocking data has an unknown format");
    const std::uint32_t version = in.get<std::uint32_t>();
    if (version < 1 || version > kVersion)
        throw StoreFormatError("blocking data has version " + std::to_string(version) +
                               ", this build reads versions 1 to " + std::to_string(kVersion));
    const std::uint32_t parts = in.get<std::uint32_t>();
    const std::int32_t resolution = in.get<std::int32_t>();
    if (resolution < 0 || resolution > 4096)
        throw StoreFormatError("blocking data has an invalid broad resolution");
    if (parts > (1u << 24))
        throw StoreFormatError("blocking data is corrupt (part count)");
    BlockingStore store(parts, resolution);
    const std::uint64_t pairs = in.get<std::uint64_t>();
    const std::size_t words = (store.m_broad.sampleCount() + 63) / 64;
    if (pairs > in.remaining() / (8 + 8 * words))
        throw StoreFormatError("blocking data is truncated");
    std::uint32_t previousLower = 0, previousHigher = 0;
    for (std::uint64_t i = 0; i < pairs; ++i) {
        PairEntry entry{in.get<std::uint32_t>(), in.get<std::uint32_t>(), SampleMask(store.m_broad.sampleCount())};
        if (entry.lower >= entry.higher || entry.higher >= parts ||
            (i > 0 && std::tie(entry.lower, entry.higher) <= std::tie(previousLower, previousHigher)))
            throw StoreFormatError("blocking data is corrupt (pair out of order or range)");
        previousLower = entry.lower;
        previousHigher = entry.higher;
        for (std::size_t w = 0; w < words; ++w)
            entry.broad.words()[w] = in.get<std::uint64_t>();
        store.m_pairs.push_back(std::move(entry));
    }
    if (version >= 2 && in.get<std::uint8_t>() != 0) {
        const std::int32_t dense = in.get<std::int32_t>();
        const double angle = in.get<double>();
        const std::int32_t midpoints = in.get<std::int32_t>();
        const double diameter = in.get<double>();
        if (dense < 1 || dense > 4095 || dense % 2 == 0 || !(angle > 0 && angle < M_PI / 2) || midpoints < 0 ||
            midpoints > 65536 || !std::isfinite(diameter) || diameter < 0)
            throw StoreFormatError("blocking data has an invalid motion layout");
        if (std::uint64_t(parts) * 96 > in.remaining())
            throw StoreFormatError("blocking data is truncated");
        MotionLayout layout{ConeSampler(dense, angle), midpoints, diameter};
        std::vector<MotionAxes> axes(parts);
        for (MotionAxes& a : axes) {
            for (int i = 0; i < 9; ++i)
                a.axes(i % 3, i / 3) = in.get<double>();
            for (int i = 0; i < 3; ++i)
                a.extent[i] = in.get<double>();
            if (!a.axes.allFinite() || !a.extent.allFinite())
                throw StoreFormatError("blocking data is corrupt (principal axes)");
        }
        store.setMotionLayout(std::move(layout), std::move(axes));
        // Straight into the flat layout: no allocation per record.
        (version == 2 ? readDirectedV2 : readDirectedV3)(in, parts, store.m_records, store.m_firstRecord);
    }
    if (in.remaining() != 0)
        throw StoreFormatError("blocking data has trailing bytes");
    store.finish();
    return store;
}

bool BlockingStore::operator==(const BlockingStore& other) const
{
    if (m_partCount != other.m_partCount || m_broad.resolution() != other.m_broad.resolution() ||
        m_pairs.size() != other.m_pairs.size())
        return false;
    for (std::size_t i = 0; i < m_pairs.size(); ++i)
        if (m_pairs[i].lower != other.m_pairs[i].lower || m_pairs[i].higher != other.m_pairs[i].higher ||
            !(m_pairs[i].broad == other.m_pairs[i].broad))
            return false;
    if (m_axes.size() != other.m_axes.size() || m_layout.cone.resolution() != other.m_layout.cone.resolution() ||
        m_layout.cone.halfAngle() != other.m_layout.cone.halfAngle() ||
        m_layout.dualMidpoints != other.m_layout.dualMidpoints || m_layout.diameter != other.m_layout.diameter)
        return false;
    for (std::size_t p = 0; p < m_axes.size(); ++p)
        if (m_axes[p].axes != other.m_axes[p].axes || m_axes[p].extent != other.m_axes[p].extent)
            return false;
    for (std::uint32_t p = 0; p < m_partCount; ++p)
        if (partRecords(p).size() != other.partRecords(p).size())
            return false;
    return m_records == other.m_records;
}

bool BlockingStore::equivalent(const BlockingStore& other, double depthTolerance) const
{
    BlockingStore b = other;
    b.m_records.snapDepths(m_records, depthTolerance * std::max(m_layout.diameter, 1e-300));
    return *this == b;
}

namespace {

// Bits set in either mask, and bits set in exactly one.
void compareMasks(const SampleMask& x, const SampleMask& y, std::size_t& compared, std::size_t& differing)
{
    const std::vector<std::uint64_t>& a = x.words();
    const std::vector<std::uint64_t>& b = y.words();
    for (std::size_t w = 0; w < std::max(a.size(), b.size()); ++w) {
        const std::uint64_t u = w < a.size() ? a[w] : 0, v = w < b.size() ? b[w] : 0;
        compared += std::size_t(__builtin_popcountll(u | v));
        differing += std::size_t(__builtin_popcountll(u ^ v));
    }
}

// Walks two lists sorted by `key`, calling both(x, y), left(x) or right(y).
template <typename List, typename Key, typename Both, typename One>
void mergeWalk(const List& xs, const List& ys, Key key, Both both, One one)
{
    std::size_t i = 0, j = 0;
    while (i < xs.size() || j < ys.size()) {
        if (j == ys.size() || (i < xs.size() && key(xs[i]) < key(ys[j])))
            one(xs[i++]);
        else if (i == xs.size() || key(ys[j]) < key(xs[i]))
            one(ys[j++]);
        else
            both(xs[i++], ys[j++]);
    }
}

}  // namespace

StoreDifferences BlockingStore::differences(const BlockingStore& other) const
{
    StoreDifferences d;
    const SampleMask noBroad(m_broad.sampleCount());
    mergeWalk(
        m_pairs, other.m_pairs, [](const PairEntry& p) { return std::make_pair(p.lower, p.higher); },
        [&](const PairEntry& x, const PairEntry& y) { compareMasks(x.broad, y.broad, d.compared, d.broad); },
        [&](const PairEntry& x) { compareMasks(x.broad, noBroad, d.compared, d.broad); });
    // A record missing on one side compares with one that blocks nothing.
    const SampleMask noCone(m_layout.cone.sampleCount()), noDual(m_layout.dualSampleCount());
    const auto expand = [](const DirectedRecord* r, const MaskView& m, const SampleMask& none) {
        return r && m.any() ? m.expand() : none;
    };
    const auto compareRecords = [&](const DirectedRecord* x, const DirectedRecord* y) {
        for (int k = 0; k < 6; ++k) {
            compareMasks(expand(x, x ? x->dense(k) : MaskView(), noCone),
                         expand(y, y ? y->dense(k) : MaskView(), noCone), d.compared, d.dense);
            ++d.compared;
            const double a = x ? x->depth(k) : DirectedBlocking::infinity();
            const double b = y ? y->depth(k) : DirectedBlocking::infinity();
            d.depth += std::memcmp(&a, &b, sizeof(double)) != 0 ? 1 : 0;
        }
        compareMasks(expand(x, x ? x->dual() : MaskView(), noDual), expand(y, y ? y->dual() : MaskView(), noDual),
                     d.compared, d.dual);
    };
    for (std::uint32_t p = 0; p < std::max(m_partCount, other.m_partCount); ++p)
        mergeWalk(
            partRecords(p), other.partRecords(p), [](const DirectedRecord& r) { return r.blocker(); },
            [&](const DirectedRecord& x, const DirectedRecord& y) { compareRecords(&x, &y); },
            [&](const DirectedRecord& r) { compareRecords(&r, nullptr); });
    return d;
}

}  // namespace unbolt::gpu
