// The benchmarks' preprocessing snapshots (see blocking_snapshot.h). Layout, little-endian:
// the magic, the settings and ε, the geometry reports, then the contacts and the store as
// length-prefixed byte blocks in their own serialized forms. Both directions stream the store
// in pieces: a store of gigabytes is never held in memory a second time. Scene files: their
// magic (version 03), the contact tolerance (a flag and the value), the geometries (counts, the
// erosion they already had, vertices, triangles), then the parts.
#include "blocking_snapshot.h"

#include "unbolt/gpu/contact_serialization.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <span>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace unbolt::bench {
namespace {

constexpr std::string_view kMagic = "UBSNAP01";
constexpr std::string_view kSceneMagic = "UBSCEN03";
// Version 01 had neither the geometries' erosion nor the contact tolerance; version 02's
// tolerance was already widened by twice the largest erosion, which the contact graph now adds
// per pair (gpu::pairDelta), so it would count twice.
constexpr std::string_view kSceneMagicVersion01 = "UBSCEN01";
constexpr std::string_view kSceneMagicVersion02 = "UBSCEN02";

// Writes straight into the file (beside the target, renamed when whole).
class Writer {
public:
    explicit Writer(std::string path)
        : m_path(std::move(path)), m_file(m_path + ".partial", std::ios::binary | std::ios::trunc)
    {
    }
    template <typename T>
    void put(T value)
    {
        raw(&value, sizeof value);
    }
    void putBlock(const std::vector<std::uint8_t>& block)
    {
        put(std::uint64_t(block.size()));
        raw(block.data(), block.size());
    }
    // The store as a block whose length is filled in once it is written.
    void putStore(const gpu::BlockingStore& store)
    {
        const std::streampos lengthAt = m_file.tellp();
        std::uint64_t length = 0;
        put(length);
        store.serialize([&](std::span<const std::uint8_t> piece) {
            raw(piece.data(), piece.size());
            length += piece.size();
        });
        const std::streampos end = m_file.tellp();
        m_file.seekp(lengthAt);
        put(length);
        m_file.seekp(end);
    }
    void raw(const void* data, std::size_t size)
    {
        m_file.write(static_cast<const char*>(data), std::streamsize(size));
    }
    void finish()
    {
        const std::string partial = m_path + ".partial";
        m_file.close();
        if (!m_file || std::rename(partial.c_str(), m_path.c_str()) != 0)
            throw std::runtime_error("cannot write " + m_path);
    }

private:
    std::string m_path;
    std::ofstream m_file;
};

// Reads from the file as it goes.
class Reader {
public:
    explicit Reader(const std::string& path) : m_file(path, std::ios::binary | std::ios::ate)
    {
        if (!m_file)
            throw std::runtime_error("cannot open " + path);
        m_left = std::uint64_t(m_file.tellg());
        m_file.seekg(0);
    }
    template <typename T>
    T get()
    {
        T value;
        read(&value, sizeof value);
        return value;
    }
    std::vector<std::uint8_t> getBlock()
    {
        std::vector<std::uint8_t> block(blockLength());
        read(block.data(), block.size());
        return block;
    }
    gpu::BlockingStore getStore()
    {
        const std::size_t length = blockLength();
        std::vector<std::uint8_t> piece(std::min<std::size_t>(length, std::size_t(1) << 20));
        std::size_t left = length;
        return gpu::BlockingStore::deserialize(length, [&]() {
            const std::size_t n = std::min(left, piece.size());
            read(piece.data(), n);
            left -= n;
            return std::span<const std::uint8_t>(piece.data(), n);
        });
    }
    void read(void* out, std::size_t size)
    {
        if (m_left < size)
            throw std::runtime_error("snapshot truncated");
        m_file.read(static_cast<char*>(out), std::streamsize(size));
        if (!m_file)
            throw std::runtime_error("snapshot truncated");
        m_left -= size;
    }

private:
    std::size_t blockLength()
    {
        const auto size = get<std::uint64_t>();
        if (size > m_left)
            throw std::runtime_error("snapshot truncated");
        return std::size_t(size);
    }

    std::ifstream m_file;
    std::uint64_t m_left = 0;
};

std::string magicOf(Reader& r)
{
    std::string found(8, '\0');
    r.read(found.data(), found.size());
    return found;
}

}  // namespace

void writeBlockingSnapshot(const std::string& path, const gpu::BlockingModel& model)
{
    Writer w(path);
    w.raw(kMagic.data(), kMagic.size());
    const gpu::BlockingSettings& s = model.settings;
    w.put(std::int32_t(s.broadResolution));
    w.put(std::int32_t(s.denseResolution));
    w.put(s.coneAngle);
    w.put(std::int32_t(s.dualMidpoints));
    w.put(std::uint8_t(s.catalog));
    w.put(std::uint8_t(s.primitives.filter));
    w.put(model.epsilon);
    w.put(model.contactDelta);
    w.put(model.statistics.secondsTotal);
    w.put(std::uint64_t(model.geometryReports.size()));
    for (const gpu::GeometryReport& r : model.geometryReports) {
        w.put(r.geometry);
        w.put(r.epsilon);
        w.put(std::uint8_t(r.status));
        w.put(std::uint8_t(r.thin));
    }
    w.putBlock(gpu::serializeContacts(model.contacts));
    w.putStore(model.store);

    w.finish();
}

gpu::BlockingModel readBlockingSnapshot(const std::string& path)
{
    Reader r(path);
    if (magicOf(r) != kMagic)
        throw std::runtime_error(path + " is not a blocking snapshot");
    gpu::BlockingModel model;
    gpu::BlockingSettings& s = model.settings;
    s.broadResolution = r.get<std::int32_t>();
    s.denseResolution = r.get<std::int32_t>();
    s.coneAngle = r.get<double>();
    s.dualMidpoints = r.get<std::int32_t>();
    s.catalog = r.get<std::uint8_t>() != 0;
    s.primitives.filter = r.get<std::uint8_t>() != 0;
    model.epsilon = r.get<double>();
    model.contactDelta = r.get<double>();
    model.statistics.secondsTotal = r.get<double>();
    const auto reports = r.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < reports; ++k) {
        gpu::GeometryReport report;
        report.geometry = r.get<std::uint32_t>();
        report.epsilon = r.get<double>();
        const auto status = r.get<std::uint8_t>();
        if (status > std::uint8_t(gpu::ErosionStatus::Failed))
            throw std::runtime_error(path + ": bad erosion status");
        report.status = gpu::ErosionStatus(status);
        report.thin = r.get<std::uint8_t>() != 0;
        model.geometryReports.push_back(report);
    }
    model.contacts = gpu::deserializeContacts(r.getBlock());
    model.store = r.getStore();
    return model;
}

void writeSceneFile(const std::string& path, const SceneFile& file)
{
    const gpu::Scene& scene = file.scene;
    Writer w(path);
    w.raw(kSceneMagic.data(), kSceneMagic.size());
    w.put(std::uint8_t(file.contactDelta.has_value()));
    w.put(file.contactDelta.value_or(0.0));
    w.put(std::uint64_t(scene.geometries.size()));
    for (std::size_t g = 0; g < scene.geometries.size(); ++g) {
        const gpu::TriangleMesh& mesh = scene.geometries[g];
        w.put(std::uint64_t(mesh.vertices.size()));
        w.put(std::uint64_t(mesh.triangles.size()));
        w.put(scene.alreadyErodedBy(g));
        for (const Eigen::Vector3d& v : mesh.vertices)
            w.raw(v.data(), 3 * sizeof(double));
        for (const gpu::Triangle& t : mesh.triangles)
            w.raw(t.data(), sizeof t);
    }
    w.put(std::uint64_t(scene.parts.size()));
    for (const gpu::ScenePart& part : scene.parts) {
        w.put(part.geometry);
        w.raw(part.rotation.data(), 9 * sizeof(double));
        w.raw(part.translation.data(), 3 * sizeof(double));
    }
    w.finish();
}

SceneFile readSceneFile(const std::string& path)
{
    Reader r(path);
    const std::string magic = magicOf(r);
    if (magic == kSceneMagicVersion01)
        throw std::runtime_error(path +
                                 " is a scene file of an older version (01), without the geometries' erosion and "
                                 "the contact tolerance: write it again with `unbolt-bench blocking "
                                 "--write-scenes`");
    if (magic == kSceneMagicVersion02)
        throw std::runtime_error(path + " is a scene file of an older version (02), whose contact tolerance already "
                                        "allows for the largest erosion: write it again with `unbolt-bench blocking "
                                        "--write-scenes`");
    if (magic != kSceneMagic)
        throw std::runtime_error(path + " is not a scene file");
    SceneFile file;
    const bool hasContactDelta = r.get<std::uint8_t>() != 0;
    const auto contactDelta = r.get<double>();
    if (hasContactDelta)
        file.contactDelta = contactDelta;
    gpu::Scene& scene = file.scene;
    scene.geometries.resize(r.get<std::uint64_t>());
    scene.alreadyEroded.resize(scene.geometries.size());
    for (std::size_t g = 0; g < scene.geometries.size(); ++g) {
        gpu::TriangleMesh& mesh = scene.geometries[g];
        mesh.vertices.resize(r.get<std::uint64_t>());
        mesh.triangles.resize(r.get<std::uint64_t>());
        scene.alreadyEroded[g] = r.get<double>();
        for (Eigen::Vector3d& v : mesh.vertices)
            r.read(v.data(), 3 * sizeof(double));
        for (gpu::Triangle& t : mesh.triangles) {
            r.read(t.data(), sizeof t);
            for (std::uint32_t corner : t)
                if (corner >= mesh.vertices.size())
                    throw std::runtime_error(path + ": a triangle names a vertex it does not have");
        }
    }
    scene.parts.resize(r.get<std::uint64_t>());
    for (gpu::ScenePart& part : scene.parts) {
        part.geometry = r.get<std::uint32_t>();
        if (part.geometry >= scene.geometries.size())
            throw std::runtime_error(path + ": a part names a geometry it does not have");
        r.read(part.rotation.data(), 9 * sizeof(double));
        r.read(part.translation.data(), 3 * sizeof(double));
    }
    return file;
}

}  // namespace unbolt::bench
