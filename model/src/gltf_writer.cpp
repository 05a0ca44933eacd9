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

#include <map>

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
    // Appends raw bytes 4-byte aligned and returns the new buffer view's index.
    int addView(QJsonArray& views, const QByteArray& bytes, int target)
    {
        while (m_data.size() % 4 != 0)
            m_data.append('\0');
        views.append(QJsonObject{{QStringLiteral("buffer"), 0},
                                 {QStringLiteral("byteOffset"), qint64(m_data.size())},
                                 {QStringLiteral("byteLength"), qint64(bytes.size())},
                                 {QStringLiteral("target"), target}});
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

}  // namespace

void writeGltf(const Assembly& assembly, const QString& path)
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
    for (const Part& part : assembly.parts) {
        const int slash = int(part.nodePath.lastIndexOf(QLatin1Char('/')));
        const QString parent = slash > 0 ? groupFor(part.nodePath.left(slash)) : QString();
        const Eigen::Quaterniond q(part.transform.rotation);
        const Eigen::Vector3d& t = part.transform.translation;
        QJsonObject node{{QStringLiteral("name"), slash > 0 ? part.nodePath.mid(slash + 1) : part.name},
                         {QStringLiteral("mesh"), meshFor(part)},
                         {QStringLiteral("translation"), QJsonArray{t.x(), t.y(), t.z()}},
                         {QStringLiteral("rotation"), QJsonArray{q.x(), q.y(), q.z(), q.w()}}};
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

    QJsonObject bufferObject{{QStringLiteral("byteLength"), qint64(buffer.data().size())}};
    if (suffix == QLatin1String("gltf"))
        bufferObject.insert(QStringLiteral("uri"), QStringLiteral("data:application/octet-stream;base64,") +
                                                       QString::fromLatin1(buffer.data().toBase64()));
    const QJsonObject document{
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
    const QByteArray json = QJsonDocument(document).toJson(QJsonDocument::Compact);

    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw ExportError(tr("%1: cannot write (%2)").arg(path, file.errorString()).toStdString());
    file.write(suffix == QLatin1String("glb") ? glbContainer(json, buffer.data()) : json);
    if (!file.commit())
        throw ExportError(tr("%1: cannot write (%2)").arg(path, file.errorString()).toStdString());
}

}  // namespace unbolt::model
