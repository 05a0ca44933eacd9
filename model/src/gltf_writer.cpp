// glTF 2.0 output of assemblies (see gltf_writer.h).
#include "unbolt/model/gltf_writer.h"

#include <Eigen/Geometry>
#include <QCoreApplication>
#include <QFileInfo>
#include <QHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <QtEndian>

#include <algorithm>
#include <map>
#include <optional>

namespace unbolt::model {
namespace {

constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

QString tr(const char* text)
{
    return QCoreApplication::translate("unbolt::model::GltfWriter", text);
}

class BinaryBuffer {
public:
    // Appends raw bytes 4-byte aligned and returns the new buffer view's index; `target` 0 for
    // data that is no vertex or index buffer (animation keys).
    int addView(QJsonArray& views, const QByteArray& bytes, int target)
    {
        while (m_data.size() % 4 != 0)
            m_data.append('\0');
        QJsonObject view{{QStringLiteral("buffer"), 0},
                         {QStringLiteral("byteOffset"), qint64(m_data.size())},
                         {QStringLiteral("byteLength"), qint64(bytes.size())}};
        if (target != 0)
            view.insert(QStringLiteral("target"), target);
        views.append(view);
        m_data.append(bytes);
        return int(views.size() - 1);
    }
    QByteArray& data() { return m_data; }

private:
    QByteArray m_data;
};

template <typename T>
void appendLittleEndian(QByteArray& bytes, T value)
{
    const T le = qToLittleEndian(value);
    bytes.append(reinterpret_cast<const char*>(&le), sizeof(T));
}

void appendFloat(QByteArray& bytes, float value)
{
    quint32 bits;
    std::memcpy(&bits, &value, sizeof bits);
    appendLittleEndian(bytes, bits);
}

QByteArray glbContainer(const QByteArray& json, const QByteArray& binary)
{
    QByteArray jsonChunk = json;
    while (jsonChunk.size() % 4 != 0)
        jsonChunk.append(' ');
    QByteArray binChunk = binary;
    while (binChunk.size() % 4 != 0)
        binChunk.append('\0');
    QByteArray out;
    const quint32 total = quint32(12 + 8 + jsonChunk.size() + 8 + binChunk.size());
    appendLittleEndian<quint32>(out, 0x46546C67u);  // "glTF"
    appendLittleEndian<quint32>(out, 2u);
    appendLittleEndian<quint32>(out, total);
    appendLittleEndian<quint32>(out, quint32(jsonChunk.size()));
    appendLittleEndian<quint32>(out, 0x4E4F534Au);  // "JSON"
    out.append(jsonChunk);
    appendLittleEndian<quint32>(out, quint32(binChunk.size()));
    appendLittleEndian<quint32>(out, 0x004E4942u);  // "BIN\0"
    out.append(binChunk);
    return out;
}

// Key frames of the presentation: per step its start, the corners of its path and its end, at
// `timing`; the poses of every part at each key.
struct KeyFrames {
    std::vector<float> times;
    std::vector<std::vector<PartPose>> poses;
};

KeyFrames keyFrames(const StepPresentation& presentation, GltfAnimationTiming timing)
{
    const double pause = std::max(timing.pauseSeconds, 1e-3);  // key times must strictly increase
    KeyFrames keys;
    for (std::size_t k = 0; k < presentation.size(); ++k) {
        const PresentedStep& step = presentation.step(k);
        std::vector<double> at{0.0};
        const double length = step.length();
        double along = 0;
        for (std::size_t i = 1; i + 1 < step.path.size() && length > 0; ++i) {
            along += (step.path[i] - step.path[i - 1]).norm();
            if (along / length > at.back() + 1e-6 && along / length < 1.0 - 1e-6)
                at.push_back(along / length);
        }
        at.push_back(1.0);
        const double start = double(k) * (timing.motionSeconds + pause);
        for (double t : at) {
            keys.times.push_back(float(start + t * timing.motionSeconds));
            keys.poses.push_back(presentation.posesAt(k, t));
        }
    }
    return keys;
}

// The animation's samplers and channels for the parts whose nodes are `partNodes`: accessors and
// data go to `accessors` and `buffer`.
QJsonObject sequenceAnimation(const Assembly& assembly, const StepPresentation& presentation,
                              GltfAnimationTiming timing, const std::vector<int>& partNodes, BinaryBuffer& buffer,
                              QJsonArray& views, QJsonArray& accessors)
{
    const KeyFrames keys = keyFrames(presentation, timing);
    QByteArray timeBytes;
    for (float t : keys.times)
        appendFloat(timeBytes, t);
    accessors.append(QJsonObject{{QStringLiteral("bufferView"), buffer.addView(views, timeBytes, 0)},
                                 {QStringLiteral("componentType"), kFloat},
                                 {QStringLiteral("count"), qint64(keys.times.size())},
                                 {QStringLiteral("type"), QStringLiteral("SCALAR")},
                                 {QStringLiteral("min"), QJsonArray{keys.times.front()}},
                                 {QStringLiteral("max"), QJsonArray{keys.times.back()}}});
    const int input = int(accessors.size() - 1);

    QJsonArray samplers, channels;
    auto addChannel = [&](int node, const char* path, const char* interpolation, const QByteArray& values) {
        accessors.append(QJsonObject{{QStringLiteral("bufferView"), buffer.addView(views, values, 0)},
                                     {QStringLiteral("componentType"), kFloat},
                                     {QStringLiteral("count"), qint64(keys.times.size())},
                                     {QStringLiteral("type"), QStringLiteral("VEC3")}});
        samplers.append(QJsonObject{{QStringLiteral("input"), input},
                                    {QStringLiteral("output"), int(accessors.size() - 1)},
                                    {QStringLiteral("interpolation"), QLatin1String(interpolation)}});
        channels.append(
            QJsonObject{{QStringLiteral("sampler"), int(samplers.size() - 1)},
                        {QStringLiteral("target"),
                         QJsonObject{{QStringLiteral("node"), node}, {QStringLiteral("path"), QLatin1String(path)}}}});
    };
    for (std::uint32_t p = 0; p < assembly.parts.size(); ++p) {
        // Out of the picture a part keeps the offset it had last in it (before it first shows:
        // the one it shows with), so it does not drift while hidden.
        std::vector<Eigen::Vector3d> offsets(keys.times.size(), Eigen::Vector3d::Zero());
        std::optional<Eigen::Vector3d> last;
        bool moves = false, hides = false;
        for (std::size_t k = 0; k < keys.times.size(); ++k) {
            const PartPose& pose = keys.poses[k][p];
            hides = hides || !pose.present;
            if (pose.present) {
                if (!last)
                    std::fill(offsets.begin(), offsets.begin() + std::ptrdiff_t(k), pose.offset);
                last = pose.offset;
                moves = moves || pose.offset.squaredNorm() > 0;
            }
            offsets[k] = last.value_or(Eigen::Vector3d::Zero());
        }
        if (moves) {
            QByteArray values;
            const Eigen::Vector3d& base = assembly.parts[p].transform.translation;
            for (const Eigen::Vector3d& offset : offsets)
                for (int c = 0; c < 3; ++c)
                    appendFloat(values, float(base[c] + offset[c]));
            addChannel(partNodes[p], "translation", "LINEAR", values);
        }
        if (hides) {
            QByteArray values;
            for (const std::vector<PartPose>& poses : keys.poses)
                for (int c = 0; c < 3; ++c)
                    appendFloat(values, poses[p].present ? 1.0f : 0.0f);
            addChannel(partNodes[p], "scale", "STEP", values);
        }
    }
    return QJsonObject{{QStringLiteral("name"), QStringLiteral("sequence")},
                       {QStringLiteral("samplers"), samplers},
                       {QStringLiteral("channels"), channels}};
}

void writeDocument(const Assembly& assembly, const QString& path, const StepPresentation* presentation,
                   GltfAnimationTiming timing)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("glb") && suffix != QLatin1String("gltf"))
        throw ExportError(tr("%1: glTF files end in .glb or .gltf").arg(path).toStdString());

    BinaryBuffer buffer;
    QJsonArray views, accessors, meshes, materials, nodes, sceneNodes;

    // Geometry data once per geometry: positions and indices accessors.
    std::vector<std::pair<int, int>> geometryAccessors;
    for (const Geometry& geometry : assembly.geometries) {
        QByteArray positions, indices;
        Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
        for (const Eigen::Vector3d& v : geometry.mesh.vertices) {
            const Eigen::Vector3f f = v.cast<float>();
            lo = lo.cwiseMin(f);
            hi = hi.cwiseMax(f);
            for (int k = 0; k < 3; ++k)
                appendFloat(positions, f[k]);
        }
        for (const gpu::Triangle& t : geometry.mesh.triangles)
            for (std::uint32_t i : t)
                appendLittleEndian<quint32>(indices, i);
        const int positionView = buffer.addView(views, positions, kArrayBuffer);
        accessors.append(QJsonObject{{QStringLiteral("bufferView"), positionView},
                                     {QStringLiteral("componentType"), kFloat},
                                     {QStringLiteral("count"), qint64(geometry.mesh.vertices.size())},
                                     {QStringLiteral("type"), QStringLiteral("VEC3")},
                                     {QStringLiteral("min"), QJsonArray{lo.x(), lo.y(), lo.z()}},
                                     {QStringLiteral("max"), QJsonArray{hi.x(), hi.y(), hi.z()}}});
        const int positionAccessor = int(accessors.size() - 1);
        const int indexView = buffer.addView(views, indices, kElementArrayBuffer);
        accessors.append(QJsonObject{{QStringLiteral("bufferView"), indexView},
                                     {QStringLiteral("componentType"), kUnsignedInt},
                                     {QStringLiteral("count"), qint64(3 * geometry.mesh.triangles.size())},
                                     {QStringLiteral("type"), QStringLiteral("SCALAR")}});
        geometryAccessors.emplace_back(positionAccessor, int(accessors.size() - 1));
    }

    // One glTF mesh per (geometry, colour): a material belongs to the mesh, not the node.
    std::map<std::array<float, 4>, int> materialOf;
    std::map<std::pair<int, int>, int> meshOf;
    auto meshFor = [&](const Part& part) {
        auto [materialIt, newMaterial] = materialOf.try_emplace(part.colour, int(materials.size()));
        if (newMaterial) {
            const auto& c = part.colour;
            materials.append(
                QJsonObject{{QStringLiteral("name"), QStringLiteral("colour.%1").arg(materials.size())},
                            {QStringLiteral("pbrMetallicRoughness"),
                             QJsonObject{{QStringLiteral("baseColorFactor"), QJsonArray{c[0], c[1], c[2], c[3]}},
                                         {QStringLiteral("metallicFactor"), 0.1},
                                         {QStringLiteral("roughnessFactor"), 0.6}}}});
        }
        const auto key = std::make_pair(part.geometry, materialIt->second);
        auto [meshIt, newMesh] = meshOf.try_emplace(key, int(meshes.size()));
        if (newMesh) {
            const auto [positions, indices] = geometryAccessors[std::size_t(part.geometry)];
            meshes.append(QJsonObject{{QStringLiteral("name"), assembly.geometries[std::size_t(part.geometry)].name},
                                      {QStringLiteral("primitives"),
                                       QJsonArray{QJsonObject{{QStringLiteral("attributes"),
                                                               QJsonObject{{QStringLiteral("POSITION"), positions}}},
                                                              {QStringLiteral("indices"), indices},
                                                              {QStringLiteral("material"), materialIt->second}}}}});
        }
        return meshIt->second;
    };

    // Group nodes for sub-assembly paths ("frame/left/bolt" puts bolt under frame → left).
    std::vector<QJsonObject> nodeObjects;
    std::vector<std::vector<int>> children;
    QHash<QString, int> groupNode;
    std::vector<int> roots;
    auto attach = [&](int node, const QString& parentPath) {
        if (parentPath.isEmpty())
            roots.push_back(node);
        else
            children[std::size_t(groupNode.value(parentPath))].push_back(node);
    };
    auto groupFor = [&](const QString& groupPath) {
        QString prefix;
        for (const QString& piece : groupPath.split(QLatin1Char('/'), Qt::SkipEmptyParts)) {
            const QString next = prefix.isEmpty() ? piece : prefix + QLatin1Char('/') + piece;
            if (!groupNode.contains(next)) {
                groupNode.insert(next, int(nodeObjects.size()));
                nodeObjects.push_back(QJsonObject{{QStringLiteral("name"), piece}});
                children.emplace_back();
                attach(int(nodeObjects.size() - 1), prefix);
            }
            prefix = next;
        }
        return prefix;
    };
    std::vector<int> partNodes;
    for (const Part& part : assembly.parts) {
        const int slash = int(part.nodePath.lastIndexOf(QLatin1Char('/')));
        const QString parent = slash > 0 ? groupFor(part.nodePath.left(slash)) : QString();
        const Eigen::Quaterniond q(part.transform.rotation);
        const Eigen::Vector3d& t = part.transform.translation;
        QJsonObject node{
            {QStringLiteral("name"), slash > 0 ? part.nodePath.mid(slash + 1) : part.name},
            {QStringLiteral("mesh"), meshFor(part)},
            {QStringLiteral("translation"), QJsonArray{t.x(), t.y(), t.z()}},
            {QStringLiteral("rotation"), QJsonArray{q.x(), q.y(), q.z(), q.w()}},
            // The part's index, for readers that follow the sequence JSON (the web manual).
            {QStringLiteral("extras"), QJsonObject{{QStringLiteral("unboltPart"), qint64(partNodes.size())}}}};
        partNodes.push_back(int(nodeObjects.size()));
        nodeObjects.push_back(node);
        children.emplace_back();
        attach(int(nodeObjects.size() - 1), parent);
    }
    for (std::size_t n = 0; n < nodeObjects.size(); ++n) {
        if (!children[n].empty()) {
            QJsonArray list;
            for (int c : children[n])
                list.append(c);
            nodeObjects[n].insert(QStringLiteral("children"), list);
        }
        nodes.append(nodeObjects[n]);
    }
    for (int r : roots)
        sceneNodes.append(r);

    QJsonArray animations;
    if (presentation && !presentation->empty())
        animations.append(sequenceAnimation(assembly, *presentation, timing, partNodes, buffer, views, accessors));

    QJsonObject bufferObject{{QStringLiteral("byteLength"), qint64(buffer.data().size())}};
    if (suffix == QLatin1String("gltf"))
        bufferObject.insert(QStringLiteral("uri"), QStringLiteral("data:application/octet-stream;base64,") +
                                                       QString::fromLatin1(buffer.data().toBase64()));
    QJsonObject document{
        {QStringLiteral("asset"), QJsonObject{{QStringLiteral("version"), QStringLiteral("2.0")},
                                              {QStringLiteral("generator"), QStringLiteral("Unbolt")}}},
        {QStringLiteral("scene"), 0},
        {QStringLiteral("scenes"), QJsonArray{QJsonObject{{QStringLiteral("nodes"), sceneNodes}}}},
        {QStringLiteral("nodes"), nodes},
        {QStringLiteral("meshes"), meshes},
        {QStringLiteral("materials"), materials},
        {QStringLiteral("accessors"), accessors},
        {QStringLiteral("bufferViews"), views},
        {QStringLiteral("buffers"), QJsonArray{bufferObject}},
    };
    if (!animations.isEmpty())
        document.insert(QStringLiteral("animations"), animations);
    const QByteArray json = QJsonDocument(document).toJson(QJsonDocument::Compact);

    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw ExportError(tr("%1: cannot write (%2)").arg(path, file.errorString()).toStdString());
    file.write(suffix == QLatin1String("glb") ? glbContainer(json, buffer.data()) : json);
    if (!file.commit())
        throw ExportError(tr("%1: cannot write (%2)").arg(path, file.errorString()).toStdString());
}

}  // namespace

void writeGltf(const Assembly& assembly, const QString& path)
{
    writeDocument(assembly, path, nullptr, {});
}

void writeAnimatedGltf(const Assembly& assembly, const StepPresentation& presentation, const QString& path,
                       GltfAnimationTiming timing)
{
    writeDocument(assembly, path, &presentation, timing);
}

}  // namespace unbolt::model
