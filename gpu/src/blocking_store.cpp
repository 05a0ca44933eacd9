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
// count only for run lists (about 40% of version 2's bytes); 4: broad masks compact too, each
// with its encoding and, for run lists, a word count (version 3 wrote 12,150 raw bits a pair).
constexpr std::uint32_t kVersion = 4;

// Collects bytes and hands them to the sink a piece at a time.
class Writer {
public:
    static constexpr std::size_t kPieceBytes = std::size_t(1) << 20;

    explicit Writer(const BlockingStore::ByteSink& sink) : m_sink(sink) { m_bytes.reserve(kPieceBytes); }
    template <typename T>
    void put(const T& value)
    {
        append(&value, sizeof(T));
    }
    void putWords(std::span<const std::uint32_t> words) { append(words.data(), words.size_bytes()); }
    void flush()
    {
        if (!m_bytes.empty())
            m_sink(m_bytes);
        m_bytes.clear();
    }

private:
    void append(const void* data, std::size_t size)
    {
        const auto* p = static_cast<const std::uint8_t*>(data);
        while (size > 0) {
            const std::size_t n = std::min(size, kPieceBytes - m_bytes.size());
            m_bytes.insert(m_bytes.end(), p, p + n);
            p += n;
            size -= n;
            if (m_bytes.size() == kPieceBytes)
                flush();
        }
    }

    const BlockingStore::ByteSink& m_sink;
    std::vector<std::uint8_t> m_bytes;
};

// Reads `total` bytes from the source's pieces; values may straddle two pieces.
class Reader {
public:
    Reader(std::uint64_t total, const BlockingStore::ByteSource& source) : m_source(source), m_remaining(total) {}
    template <typename T>
    T get()
    {
        T value;
        read(&value, sizeof(T));
        return value;
    }
    // Appends `count` 32-bit words to `out`.
    void getWords(std::size_t count, std::vector<std::uint32_t>& out)
    {
        if (count > remaining() / 4)
            throw StoreFormatError("blocking data is truncated");
        const std::size_t at = out.size();
        out.resize(at + count);
        read(out.data() + at, count * 4);
    }
    std::uint64_t remaining() const { return m_remaining; }
    // Throws unless every byte was read and the source holds no more.
    void expectEnd()
    {
        if (m_remaining != 0 || m_offset < m_piece.size() || !m_source().empty())
            throw StoreFormatError("blocking data has trailing bytes");
    }

private:
    void read(void* out, std::size_t size)
    {
        if (size > m_remaining)
            throw StoreFormatError("blocking data is truncated");
        m_remaining -= size;
        auto* p = static_cast<std::uint8_t*>(out);
        while (size > 0) {
            if (m_offset == m_piece.size()) {
                m_piece = m_source();
                m_offset = 0;
                if (m_piece.empty())
                    throw StoreFormatError("blocking data is truncated");
            }
            const std::size_t n = std::min(size, m_piece.size() - m_offset);
            std::memcpy(p, m_piece.data() + m_offset, n);
            p += n;
            size -= n;
            m_offset += n;
        }
    }

    const BlockingStore::ByteSource& m_source;
    std::span<const std::uint8_t> m_piece;
    std::size_t m_offset = 0;
    std::uint64_t m_remaining;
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
    if (!mask.any())
        return;
    const CompactMask compact(mask);
    appendBroad(lower, higher, compact.encoding(), compact.data());
}

void BlockingStore::appendBroad(std::uint32_t lower, std::uint32_t higher, MaskEncoding encoding,
                                std::span<const std::uint32_t> words)
{
    m_pairs.push_back({lower, higher, m_broadWords.size(), std::uint32_t(words.size()), encoding});
    m_broadWords.insert(m_broadWords.end(), words.begin(), words.end());
}

// Pairs set from several threads arrive in any order: their words follow the sorted pairs
// afterwards, so that the buffer (and every query's memory traffic) is the same on every run.
void BlockingStore::layOutBroadInPairOrder()
{
    std::uint64_t next = 0;
    bool inOrder = true;
    for (const PairEntry& p : m_pairs) {
        inOrder = inOrder && p.words == next;
        next += p.wordCount;
    }
    if (inOrder && next == m_broadWords.size())
        return;
    std::vector<std::uint32_t> words;
    words.reserve(next);
    for (PairEntry& p : m_pairs) {
        const auto first = m_broadWords.begin() + std::ptrdiff_t(p.words);
        p.words = words.size();
        words.insert(words.end(), first, first + p.wordCount);
    }
    m_broadWords = std::move(words);
}

void BlockingStore::finish()
{
    std::sort(m_pairs.begin(), m_pairs.end(), [](const PairEntry& x, const PairEntry& y) {
        return std::tie(x.lower, x.higher) < std::tie(y.lower, y.higher);
    });
    layOutBroadInPairOrder();
    m_neighbours.assign(m_partCount, {});
    for (std::uint32_t i = 0; i < m_pairs.size(); ++i) {
        m_neighbours[m_pairs[i].lower].push_back({m_pairs[i].higher, i});
        m_neighbours[m_pairs[i].higher].push_back({m_pairs[i].lower, i});
    }
    // The pairs that block most come first, so that "is it blocked?" is usually answered by
    // the first neighbours (the antipodal remap keeps a mask's count).
    std::vector<std::uint32_t> blocked(m_pairs.size());
    for (std::uint32_t i = 0; i < m_pairs.size(); ++i)
        blocked[i] = broadView(m_pairs[i]).count();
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
    sizes.broad = m_pairs.size() * sizeof(PairEntry) + m_broadWords.size() * sizeof(std::uint32_t);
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
    return broadView(*pair).test(moving == pair->lower ? sample : m_broad.antipode(sample));
}

std::vector<std::uint32_t> BlockingStore::broadBlockers(std::uint32_t moving, std::uint32_t sample,
                                                        const std::vector<char>& present) const
{
    std::vector<std::uint32_t> blockers;
    for (const Neighbour& n : m_neighbours[moving]) {
        if (!present.empty() && !present[n.other])
            continue;
        const PairEntry& pair = m_pairs[n.pair];
        if (broadView(pair).test(moving == pair.lower ? sample : m_broad.antipode(sample)))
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
        if (broadView(pair).test(moving == pair.lower ? sample : m_broad.antipode(sample)))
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
    const MaskView stored = broadView(*pair);
    if (moving == pair->lower)
        return stored.expand();
    orAntipodal(stored.expand(), m_broad, mask);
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
        broadView(pair).orInto(moving == pair.lower ? blocked : reversed);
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

// Broad pairs as versions 1 to 3 wrote them: the pair, then its mask's raw 64-bit words.
template <typename Append>
void readBroadRaw(Reader& in, std::uint32_t samples, Append append)
{
    const std::uint64_t pairs = in.get<std::uint64_t>();
    const std::size_t words = (samples + 63) / 64;
    if (pairs > in.remaining() / (8 + 8 * words))
        throw StoreFormatError("blocking data is truncated");
    SampleMask mask(samples);
    for (std::uint64_t i = 0; i < pairs; ++i) {
        const std::uint32_t lower = in.get<std::uint32_t>(), higher = in.get<std::uint32_t>();
        for (std::size_t w = 0; w < words; ++w)
            mask.words()[w] = in.get<std::uint64_t>();
        if (const std::uint32_t tail = samples & 63; tail != 0 && mask.words().back() >> tail != 0)
            throw StoreFormatError("blocking data is corrupt (bits past the mask's end)");
        const CompactMask compact(mask);
        append(lower, higher, compact.encoding(), compact.data());
    }
}

// Version 4: the pair, its mask's encoding, a word count for a run list, then the words.
template <typename Append>
void readBroadCompact(Reader& in, std::uint32_t samples, Append append)
{
    const std::uint64_t pairs = in.get<std::uint64_t>();
    if (pairs > in.remaining() / 9)
        throw StoreFormatError("blocking data is truncated");
    const std::uint32_t bitWords = (samples + 31) / 32;
    std::vector<std::uint32_t> words;
    for (std::uint64_t i = 0; i < pairs; ++i) {
        const std::uint32_t lower = in.get<std::uint32_t>(), higher = in.get<std::uint32_t>();
        const std::uint8_t encoding = in.get<std::uint8_t>();
        if (encoding > std::uint8_t(MaskEncoding::Runs))
            throw StoreFormatError("blocking data is corrupt (unknown mask encoding)");
        const MaskEncoding e = MaskEncoding(encoding);
        const std::uint32_t count = e == MaskEncoding::Bits   ? bitWords
                                    : e == MaskEncoding::Runs ? in.get<std::uint32_t>()
                                                              : 0;
        words.clear();
        in.getWords(count, words);
        MaskView::validate(e, samples, words);
        append(lower, higher, e, words);
    }
}

}  // namespace

std::vector<std::uint8_t> BlockingStore::serialize() const
{
    std::vector<std::uint8_t> bytes;
    serialize([&bytes](std::span<const std::uint8_t> piece) { bytes.insert(bytes.end(), piece.begin(), piece.end()); });
    return bytes;
}

void BlockingStore::serialize(const ByteSink& sink) const
{
    Writer out(sink);
    out.put(kMagic);
    out.put(kVersion);
    out.put(m_partCount);
    out.put(std::int32_t(m_broad.resolution()));
    out.put(std::uint64_t(m_pairs.size()));
    for (const PairEntry& p : m_pairs) {
        const MaskView mask = broadView(p);
        out.put(p.lower);
        out.put(p.higher);
        out.put(std::uint8_t(mask.encoding()));
        if (mask.encoding() == MaskEncoding::Runs)
            out.put(std::uint32_t(mask.data().size()));
        out.putWords(mask.data());
    }
    // Motion samples: the layout, the parts' axes, then the directed records.
    out.put(std::uint8_t(hasMotionSamples() ? 1 : 0));
    if (hasMotionSamples()) {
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
    }
    out.flush();
}

BlockingStore BlockingStore::deserialize(std::span<const std::uint8_t> bytes)
{
    bool handedOut = false;
    return deserialize(bytes.size(), [&]() {
        const bool first = !handedOut;
        handedOut = true;
        return first ? bytes : std::span<const std::uint8_t>();
    });
}

BlockingStore BlockingStore::deserialize(std::uint64_t totalBytes, const ByteSource& source)
{
    Reader in(totalBytes, source);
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
    // Compact words take at most what is left to read (older versions' raw words far more):
    // untouched capacity costs address space only, and finish() then need not copy the words.
    if (version >= 4)
        store.m_broadWords.reserve(in.remaining() / 4);
    std::uint32_t previousLower = 0, previousHigher = 0;
    const auto append = [&](std::uint32_t lower, std::uint32_t higher, MaskEncoding encoding,
                            std::span<const std::uint32_t> words) {
        if (lower >= higher || higher >= parts ||
            (!store.m_pairs.empty() && std::tie(lower, higher) <= std::tie(previousLower, previousHigher)))
            throw StoreFormatError("blocking data is corrupt (pair out of order or range)");
        previousLower = lower;
        previousHigher = higher;
        store.appendBroad(lower, higher, encoding, words);
    };
    (version < 4 ? readBroadRaw<decltype(append)> : readBroadCompact<decltype(append)>)(in, store.m_broad.sampleCount(),
                                                                                        append);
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
    in.expectEnd();
    store.finish();
    return store;
}

namespace {

// One encoding reads one way only (runs are disjoint and apart, bits past the end clear); masks
// of a hand-built file may still choose another encoding for the same bits.
bool sameBits(const MaskView& x, const MaskView& y)
{
    if (x.size() != y.size())
        return false;
    if (x.encoding() == y.encoding())
        return std::equal(x.data().begin(), x.data().end(), y.data().begin(), y.data().end());
    for (std::uint32_t w = 0; w < (x.size() + 63) / 64; ++w)
        if (x.word(w) != y.word(w))
            return false;
    return true;
}

}  // namespace

bool BlockingStore::operator==(const BlockingStore& other) const
{
    if (m_partCount != other.m_partCount || m_broad.resolution() != other.m_broad.resolution() ||
        m_pairs.size() != other.m_pairs.size())
        return false;
    for (std::size_t i = 0; i < m_pairs.size(); ++i)
        if (m_pairs[i].lower != other.m_pairs[i].lower || m_pairs[i].higher != other.m_pairs[i].higher ||
            !sameBits(broadView(m_pairs[i]), other.broadView(other.m_pairs[i])))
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
template <typename List, typename Key, typename Both, typename Left, typename Right>
void mergeWalk(const List& xs, const List& ys, Key key, Both both, Left left, Right right)
{
    std::size_t i = 0, j = 0;
    while (i < xs.size() || j < ys.size()) {
        if (j == ys.size() || (i < xs.size() && key(xs[i]) < key(ys[j])))
            left(xs[i++]);
        else if (i == xs.size() || key(ys[j]) < key(xs[i]))
            right(ys[j++]);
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
        [&](const PairEntry& x, const PairEntry& y) {
            compareMasks(broadView(x).expand(), other.broadView(y).expand(), d.compared, d.broad);
        },
        [&](const PairEntry& x) { compareMasks(broadView(x).expand(), noBroad, d.compared, d.broad); },
        [&](const PairEntry& y) { compareMasks(other.broadView(y).expand(), noBroad, d.compared, d.broad); });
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
            [&](const DirectedRecord& x) { compareRecords(&x, nullptr); },
            [&](const DirectedRecord& y) { compareRecords(nullptr, &y); });
    return d;
}

}  // namespace unbolt::gpu
