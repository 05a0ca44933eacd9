// Binary form of the contact graph (see contact_serialization.h).
#include "unbolt/gpu/contact_serialization.h"

#include "unbolt/gpu/blocking_store.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <tuple>

namespace unbolt::gpu {
namespace {

constexpr std::uint32_t kMagic = 0x544E4355;  // "UCNT"
constexpr std::uint32_t kVersion = 1;

template <typename T>
void put(std::vector<std::uint8_t>& out, const T& value)
{
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    out.insert(out.end(), p, p + sizeof(T));
}

template <typename T>
T get(std::span<const std::uint8_t> bytes, std::size_t& offset)
{
    if (offset + sizeof(T) > bytes.size())
        throw StoreFormatError("contact data is truncated");
    T value;
    std::memcpy(&value, bytes.data() + offset, sizeof(T));
    offset += sizeof(T);
    return value;
}

}  // namespace

std::vector<std::uint8_t> serializeContacts(const ContactGraph& graph)
{
    std::vector<std::uint8_t> out;
    put(out, kMagic);
    put(out, kVersion);
    put(out, std::uint64_t(graph.partCount));
    put(out, std::uint64_t(graph.contacts.size()));
    for (const Contact& c : graph.contacts) {
        put(out, c.a);
        put(out, c.b);
        put(out, c.distance);
        put(out, c.area);
        put(out, std::uint32_t(c.normals.size()));
        for (const Eigen::Vector3d& n : c.normals)
            for (int k = 0; k < 3; ++k)
                put(out, n[k]);
    }
    return out;
}

ContactGraph deserializeContacts(std::span<const std::uint8_t> bytes)
{
    std::size_t offset = 0;
    if (get<std::uint32_t>(bytes, offset) != kMagic)
        throw StoreFormatError("contact data has an unknown format");
    if (get<std::uint32_t>(bytes, offset) != kVersion)
        throw StoreFormatError("contact data has an unknown version");
    ContactGraph graph;
    graph.partCount = std::size_t(get<std::uint64_t>(bytes, offset));
    const std::uint64_t count = get<std::uint64_t>(bytes, offset);
    if (graph.partCount > (1u << 28) || count > (bytes.size() - offset) / 28)
        throw StoreFormatError("contact data is corrupt");
    graph.neighbours.resize(graph.partCount);
    for (std::uint64_t i = 0; i < count; ++i) {
        Contact c;
        c.a = get<std::uint32_t>(bytes, offset);
        c.b = get<std::uint32_t>(bytes, offset);
        c.distance = get<double>(bytes, offset);
        c.area = get<double>(bytes, offset);
        const std::uint32_t normals = get<std::uint32_t>(bytes, offset);
        if (c.a >= c.b || c.b >= graph.partCount || normals > (bytes.size() - offset) / 24 ||
            !std::isfinite(c.distance) || !std::isfinite(c.area) ||
            (!graph.contacts.empty() &&
             std::tie(c.a, c.b) <= std::tie(graph.contacts.back().a, graph.contacts.back().b)))
            throw StoreFormatError("contact data is corrupt");
        for (std::uint32_t k = 0; k < normals; ++k) {
            Eigen::Vector3d n;
            for (int j = 0; j < 3; ++j)
                n[j] = get<double>(bytes, offset);
            c.normals.push_back(n);
        }
        graph.neighbours[c.a].push_back(c.b);
        graph.neighbours[c.b].push_back(c.a);
        graph.contacts.push_back(std::move(c));
    }
    if (offset != bytes.size())
        throw StoreFormatError("contact data has trailing bytes");
    return graph;
}

}  // namespace unbolt::gpu
