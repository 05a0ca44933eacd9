// Writers of small model files for import tests (see test_files.h).
#include "test_files.h"

#include "test_meshes.h"

#include <QFile>
#include <QJsonDocument>
#include <QTextStream>

#include <cstring>

namespace unbolt::model::test {

std::string importFailure(const QString& path, const ImportOptions& options)
{
    try {
        importAssembly(path, options);
    } catch (const ImportError& error) {
        return error.what();
    }
    return {};
}

int GltfBuilder::addMesh(const gpu::TriangleMesh& mesh, const QString& name, int material)
{
    auto addView = [this](const QByteArray& bytes) {
        while (m_buffer.size() % 4)
            m_buffer.append('\0');
        m_views.append(QJsonObject{{QStringLiteral("buffer"), 0},
                                   {QStringLiteral("byteOffset"), qint64(m_buffer.size())},
                                   {QStringLiteral("byteLength"), qint64(bytes.size())}});
        m_buffer.append(bytes);
        return int(m_views.size() - 1);
    };
    QByteArray positions, indices;
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
    for (const Eigen::Vector3d& v : mesh.vertices) {
        const Eigen::Vector3f f = v.cast<float>();
        lo = lo.cwiseMin(f);
        hi = hi.cwiseMax(f);
        positions.append(reinterpret_cast<const char*>(f.data()), 12);
    }
    for (const gpu::Triangle& t : mesh.triangles)
        indices.append(reinterpret_cast<const char*>(t.data()), 12);
    m_accessors.append(QJsonObject{{QStringLiteral("bufferView"), addView(positions)},
                                   {QStringLiteral("componentType"), 5126},
                                   {QStringLiteral("count"), qint64(mesh.vertices.size())},
                                   {QStringLiteral("type"), QStringLiteral("VEC3")},
                                   {QStringLiteral("min"), QJsonArray{lo.x(), lo.y(), lo.z()}},
                                   {QStringLiteral("max"), QJsonArray{hi.x(), hi.y(), hi.z()}}});
    m_accessors.append(QJsonObject{{QStringLiteral("bufferView"), addView(indices)},
                                   {QStringLiteral("componentType"), 5125},
                                   {QStringLiteral("count"), qint64(3 * mesh.triangles.size())},
                                   {QStringLiteral("type"), QStringLiteral("SCALAR")}});
    QJsonObject primitive{
        {QStringLiteral("attributes"), QJsonObject{{QStringLiteral("POSITION"), int(m_accessors.size() - 2)}}},
        {QStringLiteral("indices"), int(m_accessors.size() - 1)}};
    if (material >= 0)
        primitive.insert(QStringLiteral("material"), material);
    QJsonObject object{{QStringLiteral("primitives"), QJsonArray{primitive}}};
    if (!name.isEmpty())
        object.insert(QStringLiteral("name"), name);
    m_meshes.append(object);
    return int(m_meshes.size() - 1);
}

int GltfBuilder::addMaterial(float r, float g, float b)
{
    m_materials.append(QJsonObject{{QStringLiteral("pbrMetallicRoughness"),
                                    QJsonObject{{QStringLiteral("baseColorFactor"), QJsonArray{r, g, b, 1.0}}}}});
    return int(m_materials.size() - 1);
}

int GltfBuilder::addNode(const QString& name, int mesh, int parent, const QJsonObject& transform)
{
    QJsonObject node = transform;
    if (!name.isEmpty())  // glTF nodes may be unnamed
        node.insert(QStringLiteral("name"), name);
    if (mesh >= 0)
        node.insert(QStringLiteral("mesh"), mesh);
    m_nodes.push_back(node);
    m_children.emplace_back();
    const int index = int(m_nodes.size() - 1);
    if (parent < 0)
        m_roots.push_back(index);
    else
        m_children[std::size_t(parent)].push_back(index);
    return index;
}

void GltfBuilder::write(const QString& path) const
{
    QJsonArray nodes, roots;
    for (std::size_t i = 0; i < m_nodes.size(); ++i) {
        QJsonObject node = m_nodes[i];
        if (!m_children[i].empty()) {
            QJsonArray children;
            for (int c : m_children[i])
                children.append(c);
            node.insert(QStringLiteral("children"), children);
        }
        nodes.append(node);
    }
    for (int r : m_roots)
        roots.append(r);
    QJsonObject document{
        {QStringLiteral("asset"), QJsonObject{{QStringLiteral("version"), QStringLiteral("2.0")}}},
        {QStringLiteral("scene"), 0},
        {QStringLiteral("scenes"), QJsonArray{QJsonObject{{QStringLiteral("nodes"), roots}}}},
        {QStringLiteral("nodes"), nodes},
        {QStringLiteral("buffers"),
         QJsonArray{QJsonObject{{QStringLiteral("byteLength"), qint64(m_buffer.size())},
                                {QStringLiteral("uri"), QStringLiteral("data:application/octet-stream;base64,") +
                                                            QString::fromLatin1(m_buffer.toBase64())}}}},
        {QStringLiteral("bufferViews"), m_views},
        {QStringLiteral("accessors"), m_accessors},
    };
    if (!m_meshes.isEmpty())
        document.insert(QStringLiteral("meshes"), m_meshes);
    if (!m_materials.isEmpty())
        document.insert(QStringLiteral("materials"), m_materials);
    QFile file(path);
    if (file.open(QIODevice::WriteOnly))
        file.write(QJsonDocument(document).toJson());
}

void writeObj(const QString& path, const std::vector<std::pair<QString, gpu::TriangleMesh>>& objects)
{
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
        return;
    QTextStream out(&file);
    out.setRealNumberPrecision(17);
    std::size_t base = 1;
    for (const auto& [name, mesh] : objects) {
        out << "o " << name << '\n';
        for (const Eigen::Vector3d& v : mesh.vertices)
            out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
        for (const gpu::Triangle& t : mesh.triangles)
            out << "f " << t[0] + base << ' ' << t[1] + base << ' ' << t[2] + base << '\n';
        base += mesh.vertices.size();
    }
}

gpu::TriangleMesh transformed(gpu::TriangleMesh mesh, const Eigen::Matrix3d& rotation,
                              const Eigen::Vector3d& translation)
{
    for (Eigen::Vector3d& v : mesh.vertices)
        v = rotation * v + translation;
    return mesh;
}

gpu::TriangleMesh lShape()
{
    gpu::TriangleMesh shape;
    for (const auto& [lo, hi] : {std::pair<Eigen::Vector3d, Eigen::Vector3d>{{0, 0, 0}, {4, 1, 1}},
                                 {{0, 1.5, 0}, {1, 3.5, 1}},
                                 {{0, 0, 1.5}, {1, 1, 2.5}}}) {
        const gpu::TriangleMesh box = gpu::test::box(lo, hi);
        const std::uint32_t base = std::uint32_t(shape.vertices.size());
        shape.vertices.insert(shape.vertices.end(), box.vertices.begin(), box.vertices.end());
        for (gpu::Triangle t : box.triangles)
            shape.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    return shape;
}

}  // namespace unbolt::model::test
