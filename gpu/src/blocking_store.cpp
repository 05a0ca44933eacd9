// The sparse blocking store and its binary form (see blocking_store.h).
#include "unbolt/gpu/blocking_store.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace unbolt::gpu {
namespace {

constexpr std::uint32_t kMagic = 0x4B4C4255;  // "UBLK"
constexpr std::uint32_t kVersion = 2;         // 1: broad samples only (still read)

class Writer {
public:
    template <typename T>
    void put(const T& value)
    {
        const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
        m_bytes.insert(m_bytes.end(), p, p + sizeof(T));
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
    m_directed.resize(m_partCount);
    for (std::vector<DirectedBlocking>& records : m_directed)
        std::sort(records.begin(), records.end(),
                  [](const DirectedBlocking& x, const DirectedBlocking& y) { return x.blocker < y.blocker; });
}

void BlockingStore::setMotionLayout(MotionLayout layout, std::vector<MotionAxes> axes)
{
    m_layout = std::move(layout);
    m_axes = std::move(axes);
    m_directed.assign(m_partCount, {});
}

void BlockingStore::setDirected(std::uint32_t moving, DirectedBlocking blocking)
{
    if (blocking.empty())
        return;
    if (m_directed.size() < m_partCount)
        m_directed.resize(m_partCount);
    m_directed[moving].push_back(std::move(blocking));
}

MotionQueries BlockingStore::motions(std::uint32_t moving) const
{
    static const MotionAxes noAxes;
    return MotionQueries(m_layout, m_axes.empty() ? noAxes : m_axes[moving],
                         moving < m_directed.size() ? std::span<const DirectedBlocking>(m_directed[moving])
                                                    : std::span<const DirectedBlocking>());
}

const DirectedBlocking* BlockingStore::directed(std::uint32_t moving, std::uint32_t blocker) const
{
    if (moving >= m_directed.size())
        return nullptr;
    const std::vector<DirectedBlocking>& records = m_directed[moving];
    auto it = std::lower_bound(records.begin(), records.end(), blocker,
                               [](const DirectedBlocking& r, std::uint32_t b) { return r.blocker < b; });
    return it != records.end() && it->blocker == blocker ? &*it : nullptr;
}

std::size_t BlockingStore::storedDirectedPairs() const
{
    std::size_t n = 0;
    for (const std::vector<DirectedBlocking>& records : m_directed)
        n += records.size();
    return n;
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
    for (const std::vector<DirectedBlocking>& records : m_directed)
        for (const DirectedBlocking& r : records) {
            for (const CompactMask& m : r.dense)
                sizes.dense += m.byteSize();
            sizes.depth += sizeof(r.depth) + sizeof(r.blocker);
            sizes.dual += r.dual.byteSize();
        }
    sizes.total = sizeof(*this) + sizes.broad + sizes.dense + sizes.depth + sizes.dual +
                  m_axes.size() * sizeof(MotionAxes) + m_directed.size() * sizeof(std::vector<DirectedBlocking>);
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
    SampleMask blocked(m_broad.sampleCount()), reversed(m_broad.sampleCount());
    for (const Neighbour& n : m_neighbours[moving]) {
        if (!present.empty() && !present[n.other])
            continue;
        const PairEntry& pair = m_pairs[n.pair];
        (moving == pair.lower ? blocked : reversed) |= pair.broad;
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

void putMask(Writer& out, const CompactMask& mask)
{
    out.put(std::uint8_t(mask.encoding()));
    out.put(std::uint32_t(mask.data().size()));
    for (std::uint32_t w : mask.data())
        out.put(w);
}

CompactMask getMask(Reader& in, std::uint32_t size)
{
    const auto encoding = in.get<std::uint8_t>();
    const auto count = in.get<std::uint32_t>();
    if (count > in.remaining() / 4)
        throw StoreFormatError("blocking data is truncated");
    std::vector<std::uint32_t> data(count);
    for (std::uint32_t& w : data)
        w = in.get<std::uint32_t>();
    return CompactMask::fromParts(CompactMask::Encoding(encoding), size, std::move(data));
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
    out.put(std::uint64_t(storedDirectedPairs()));
    for (std::uint32_t moving = 0; moving < m_directed.size(); ++moving)
        for (const DirectedBlocking& r : m_directed[moving]) {
            out.put(moving);
            out.put(r.blocker);
            std::uint8_t finite = 0;
            for (int k = 0; k < 6; ++k)
                finite |= std::uint8_t((r.depth[std::size_t(k)] < DirectedBlocking::infinity() ? 1 : 0) << k);
            out.put(finite);
            for (int k = 0; k < 6; ++k)
                if (finite & (1 << k))
                    out.put(r.depth[std::size_t(k)]);
            for (const CompactMask& m : r.dense)
                putMask(out, m);
            putMask(out, r.dual);
        }
    return out.take();
}

BlockingStore BlockingStore::deserialize(std::span<const std::uint8_t> bytes)
{
    Reader in(bytes);
    if (in.get<std::uint32_t>() != kMagic)
        throw StoreFormatError("blocking data has an unknown format");
    const std::uint32_t version = in.get<std::uint32_t>();
    if (version != kVersion && version != 1)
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
        const std::uint32_t coneSamples = layout.cone.sampleCount(), dualSamples = layout.dualSampleCount();
        store.setMotionLayout(std::move(layout), std::move(axes));
        const std::uint64_t records = in.get<std::uint64_t>();
        if (records > in.remaining() / 44)
            throw StoreFormatError("blocking data is truncated");
        std::uint32_t previousMoving = 0, previousBlocker = 0;
        // Records come sorted by moving part: collect each part's run in one reused buffer and
        // move it into place with one allocation, rather than growing every part's vector.
        std::vector<DirectedBlocking> run;
        auto flush = [&](std::uint32_t moving) {
            store.m_directed[moving].assign(std::make_move_iterator(run.begin()), std::make_move_iterator(run.end()));
            run.clear();
        };
        for (std::uint64_t i = 0; i < records; ++i) {
            const std::uint32_t moving = in.get<std::uint32_t>();
            DirectedBlocking r;
            r.blocker = in.get<std::uint32_t>();
            if (moving >= parts || r.blocker >= parts || moving == r.blocker ||
                (i > 0 && std::tie(moving, r.blocker) <= std::tie(previousMoving, previousBlocker)))
                throw StoreFormatError("blocking data is corrupt (directed pair out of order or range)");
            if (i > 0 && moving != previousMoving)
                flush(previousMoving);
            previousMoving = moving;
            previousBlocker = r.blocker;
            const std::uint8_t finite = in.get<std::uint8_t>();
            if (finite >= 64)
                throw StoreFormatError("blocking data is corrupt (depth flags)");
            for (int k = 0; k < 6; ++k)
                if (finite & (1 << k)) {
                    const double depth = in.get<double>();
                    if (!(depth >= 0) || !std::isfinite(depth))
                        throw StoreFormatError("blocking data is corrupt (depth)");
                    r.depth[std::size_t(k)] = depth;
                }
            for (CompactMask& m : r.dense)
                m = getMask(in, coneSamples);
            r.dual = getMask(in, dualSamples);
            run.push_back(std::move(r));
        }
        if (!run.empty())
            flush(previousMoving);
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
    const std::vector<DirectedBlocking> none;
    for (std::size_t p = 0; p < std::max(m_directed.size(), other.m_directed.size()); ++p)
        if ((p < m_directed.size() ? m_directed[p] : none) !=
            (p < other.m_directed.size() ? other.m_directed[p] : none))
            return false;
    return true;
}

bool BlockingStore::equivalent(const BlockingStore& other, double depthTolerance) const
{
    BlockingStore a = *this, b = other;
    const double tolerance = depthTolerance * std::max(m_layout.diameter, 1e-300);
    for (std::size_t p = 0; p < a.m_directed.size() && p < b.m_directed.size(); ++p) {
        if (a.m_directed[p].size() != b.m_directed[p].size())
            return false;
        for (std::size_t i = 0; i < a.m_directed[p].size(); ++i)
            for (std::size_t k = 0; k < 6; ++k) {
                double& x = a.m_directed[p][i].depth[k];
                double& y = b.m_directed[p][i].depth[k];
                if (std::abs(x - y) <= tolerance)
                    y = x;
            }
    }
    return a == b;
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
template <typename T, typename Key, typename Both, typename One>
void mergeWalk(const std::vector<T>& xs, const std::vector<T>& ys, Key key, Both both, One one)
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
    const MotionLayout& layout = m_layout;
    const DirectedBlocking none;
    const auto compareRecords = [&](const DirectedBlocking& x, const DirectedBlocking& y) {
        for (std::size_t k = 0; k < 6; ++k) {
            const SampleMask empty(layout.cone.sampleCount());
            compareMasks(x.dense[k].any() ? x.dense[k].expand() : empty, y.dense[k].any() ? y.dense[k].expand() : empty,
                         d.compared, d.dense);
            ++d.compared;
            d.depth += std::memcmp(&x.depth[k], &y.depth[k], sizeof(double)) != 0 ? 1 : 0;
        }
        const SampleMask empty(layout.dualSampleCount());
        compareMasks(x.dual.any() ? x.dual.expand() : empty, y.dual.any() ? y.dual.expand() : empty, d.compared,
                     d.dual);
    };
    for (std::size_t p = 0; p < std::max(m_directed.size(), other.m_directed.size()); ++p) {
        static const std::vector<DirectedBlocking> nothing;
        const auto& xs = p < m_directed.size() ? m_directed[p] : nothing;
        const auto& ys = p < other.m_directed.size() ? other.m_directed[p] : nothing;
        mergeWalk(
            xs, ys, [](const DirectedBlocking& r) { return r.blocker; }, compareRecords,
            [&](const DirectedBlocking& r) { compareRecords(r, none); });
    }
    return d;
}

}  // namespace unbolt::gpu
