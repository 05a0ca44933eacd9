// The sparse blocking store and its binary form (see blocking_store.h).
#include "unbolt/gpu/blocking_store.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace unbolt::gpu {
namespace {

constexpr std::uint32_t kMagic = 0x4B4C4255;  // "UBLK"
constexpr std::uint32_t kVersion = 1;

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

}  // namespace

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
    for (std::uint32_t s = 0; s < mask.size(); ++s)
        if (pair->broad.test(m_broad.antipode(s)))
            mask.set(s);
    return mask;
}

SampleMask BlockingStore::freeBroadSamples(std::uint32_t moving, const std::vector<char>& present) const
{
    SampleMask blocked(m_broad.sampleCount());
    for (const Neighbour& n : m_neighbours[moving])
        if (present.empty() || present[n.other])
            blocked |= broadMask(moving, n.other);
    SampleMask free(m_broad.sampleCount());
    for (std::uint32_t s = 0; s < free.size(); ++s)
        if (!blocked.test(s))
            free.set(s);
    return free;
}

std::size_t BlockingStore::byteSize() const
{
    std::size_t bytes = sizeof(*this);
    for (const PairEntry& p : m_pairs)
        bytes += sizeof(PairEntry) + p.broad.words().size() * sizeof(std::uint64_t);
    return bytes;
}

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
    return out.take();
}

BlockingStore BlockingStore::deserialize(std::span<const std::uint8_t> bytes)
{
    Reader in(bytes);
    if (in.get<std::uint32_t>() != kMagic)
        throw StoreFormatError("blocking data has an unknown format");
    const std::uint32_t version = in.get<std::uint32_t>();
    if (version != kVersion)
        throw StoreFormatError("blocking data has version " + std::to_string(version) + ", this build reads version " +
                               std::to_string(kVersion));
    const std::uint32_t parts = in.get<std::uint32_t>();
    const std::int32_t resolution = in.get<std::int32_t>();
    if (resolution < 0 || resolution > 4096)
        throw StoreFormatError("blocking data has an invalid broad resolution");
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
    return true;
}

}  // namespace unbolt::gpu
