// assimp-based import of mesh files into the assembly of DESIGN.md §2.
#include "unbolt/model/assembly_import.h"

#include "unbolt/model/geometry_identity.h"

#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <QCoreApplication>
#include <QFileInfo>
#include <QHash>
#include <QRegularExpression>

#include <map>
#include <unordered_set>

namespace unbolt::model {
namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("unbolt::model::AssemblyImport", text);
}

class ImportProgress final : public Assimp::ProgressHandler {
public:
    explicit ImportProgress(const std::function<bool(double)>& callback) : m_callback(callback) {}
    bool Update(float percentage) override
    {
        if (!m_callback)
            return true;
        m_cancelled = !m_callback(percentage < 0 ? 0.0 : 0.5 * std::clamp(percentage, 0.0f, 1.0f));
        return !m_cancelled;
    }
    bool cancelled() const { return m_cancelled; }

private:
    std::function<bool(double)> m_callback;
    bool m_cancelled = false;
};

Eigen::Matrix4d toEigen(const aiMatrix4x4& m)
{
    Eigen::Matrix4d result;
    result << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
    return result;
}

// Splits a world matrix into a rigid motion and the scale/shear (and reflection) that is folded
// into the geometry: A = R S with R proper (polar decomposition).
void splitRigid(const Eigen::Matrix4d& world, RigidTransform& rigid, Eigen::Matrix3d& shape)
{
    const Eigen::Matrix3d a = world.topLeftCorner<3, 3>();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d u = svd.matrixU();
    const Eigen::Matrix3d v = svd.matrixV();
    if ((u * v.transpose()).determinant() < 0)
        u.col(2) *= -1;
    rigid.rotation = u * v.transpose();
    rigid.translation = world.topRightCorner<3, 1>();
    shape = rigid.rotation.transpose() * a;
    if ((shape - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9)
        shape.setIdentity();
}

std::array<float, 4> materialColour(const aiScene& scene, const aiMesh& mesh)
{
    std::array<float, 4> colour{0.72f, 0.72f, 0.74f, 1.0f};
    if (mesh.mMaterialIndex >= scene.mNumMaterials)
        return colour;
    const aiMaterial* material = scene.mMaterials[mesh.mMaterialIndex];
    aiColor4D c;
    if (material->Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS ||
        material->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) {
        const std::array<float, 4> read{c.r, c.g, c.b, c.a};
        bool valid = true;
        for (float x : read)
            valid = valid && std::isfinite(x);
        if (valid)
            for (int i = 0; i < 4; ++i)
                colour[std::size_t(i)] = std::clamp(read[std::size_t(i)], 0.0f, 1.0f);
    }
    return colour;
}

struct FormatFacts {
    QString units;
    Eigen::Vector3d up;
};

FormatFacts formatFacts(const QString& suffix)
{
    if (suffix == QLatin1String("gltf") || suffix == QLatin1String("glb"))
        return {QStringLiteral("m"), Eigen::Vector3d::UnitY()};
    if (suffix == QLatin1String("3mf"))
        return {QStringLiteral("mm"), Eigen::Vector3d::UnitZ()};
    if (suffix == QLatin1String("stl") || suffix == QLatin1String("3ds"))
        return {QStringLiteral("unspecified"), Eigen::Vector3d::UnitZ()};
    if (suffix == QLatin1String("dae"))
        return {QStringLiteral("m"), Eigen::Vector3d::UnitY()};
    return {QStringLiteral("unspecified"), Eigen::Vector3d::UnitY()};
}

// The triangles of one node's meshes, with the shape matrix applied.
struct NodeGeometry {
    gpu::TriangleMesh mesh;
    bool nonFinite = false;
};

NodeGeometry collectNodeGeometry(const aiScene& scene, const aiNode& node, const Eigen::Matrix3d& shape)
{
    NodeGeometry result;
    const bool mirrored = shape.determinant() < 0;
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
        if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE))
            continue;
        const std::uint32_t base = std::uint32_t(result.mesh.vertices.size());
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D& p = mesh.mVertices[v];
            const Eigen::Vector3d x = shape * Eigen::Vector3d(p.x, p.y, p.z);
            result.nonFinite = result.nonFinite || !x.allFinite();
            result.mesh.vertices.push_back(x);
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices != 3)
                continue;
            gpu::Triangle t{base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]};
            if (mirrored)
                std::swap(t[1], t[2]);
            result.mesh.triangles.push_back(t);
        }
    }
    return result;
}

bool hasTriangleMesh(const aiScene& scene, const aiNode& node)
{
    for (unsigned i = 0; i < node.mNumMeshes; ++i)
        if (scene.mMeshes[node.mMeshes[i]]->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)
            return true;
    return false;
}

// Loaders name the root they add themselves: "ROOT" (glTF with several scene roots),
// "RootNode" (FBX), the file name (OBJ), "<…>" (STL, 3MF, …). A real single root keeps its name.
bool isArtificialRootName(const QString& name, const QFileInfo& file)
{
    return name.isEmpty() || name == QLatin1String("ROOT") || name == QLatin1String("RootNode") ||
           name == QLatin1String("Scene") || name.startsWith(QLatin1Char('<')) || name == file.fileName() ||
           name == file.completeBaseName();
}

QString nodeName(const aiNode& node)
{
    return QString::fromUtf8(node.mName.C_Str(), int(node.mName.length));
}

// A part's name: empty for a node the file leaves unnamed (assimp's glTF loader calls those
// "nodes[<index>]"), so that the mesh name, which CAD exporters fill, is used instead.
QString partName(const aiNode& node)
{
    static const QRegularExpression placeholder(QStringLiteral("^nodes\\[\\d+\\]$"));
    const QString name = nodeName(node);
    return placeholder.match(name).hasMatch() ? QString() : name;
}

// Gives every part a unique name: the plain node name, else its path, else the path and a number.
void assignUniqueNames(std::vector<Part>& parts)
{
    QHash<QString, int> plainCount, pathCount;
    for (const Part& part : parts) {
        ++plainCount[part.name];
        ++pathCount[part.nodePath];
    }
    QHash<QString, int> seen;
    for (Part& part : parts) {
        if (plainCount[part.name] > 1)
            part.name = part.nodePath;
        if (pathCount[part.nodePath] > 1 && plainCount[part.name] > 1)
            part.name += QStringLiteral("#%1").arg(++seen[part.nodePath]);
    }
}

}  // namespace

QStringList importableSuffixes()
{
    return {QStringLiteral("gltf"), QStringLiteral("glb"), QStringLiteral("obj"),
            QStringLiteral("stl"),  QStringLiteral("ply"), QStringLiteral("dae"),
            QStringLiteral("3mf"),  QStringLiteral("fbx"), QStringLiteral("3ds")};
}

Assembly importAssembly(const QString& path, const ImportOptions& options)
{
    const QFileInfo file(path);
    if (!file.exists())
        throw ImportError(tr("%1: no such file").arg(path).toStdString());
    if (!file.isFile() || !file.isReadable())
        throw ImportError(tr("%1: not a readable file").arg(path).toStdString());
    const QString suffix = file.suffix().toLower();
    if (!importableSuffixes().contains(suffix))
        throw ImportError(tr("%1: unsupported format \"%2\" (supported: %3)")
                              .arg(path, suffix, importableSuffixes().join(QStringLiteral(", ")))
                              .toStdString());

    Assimp::Importer importer;
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    auto* progress = new ImportProgress(options.progress);
    importer.SetProgressHandler(progress);  // the importer owns it
    const aiScene* scene =
        importer.ReadFile(QFile::encodeName(path).constData(),
                          aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_ValidateDataStructure);
    if (progress->cancelled())
        throw ImportError(tr("%1: import cancelled").arg(path).toStdString());
    if (!scene || !scene->mRootNode)
        throw ImportError(tr("%1: cannot read the file (%2)")
                              .arg(path, QString::fromUtf8(importer.GetErrorString()).trimmed())
                              .toStdString());

    std::size_t sceneTriangles = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m)
        if (scene->mMeshes[m]->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)
            sceneTriangles += scene->mMeshes[m]->mNumFaces;
    if (sceneTriangles > options.maximumTriangles)
        throw ImportError(tr("%1: %2 triangles exceed the import limit of %3")
                              .arg(path)
                              .arg(qulonglong(sceneTriangles))
                              .arg(qulonglong(options.maximumTriangles))
                              .toStdString());

    Assembly assembly;
    assembly.sourcePath = file.absoluteFilePath();
    assembly.format = suffix;
    const FormatFacts facts = formatFacts(suffix);
    assembly.units = facts.units;
    assembly.up = facts.up;

    // Pre-order walk (a node's own meshes before its children) with an explicit stack, so deep
    // or hostile hierarchies cannot overflow the call stack.
    struct Pending {
        const aiNode* node;
        Eigen::Matrix4d parentWorld;
        QString parentPath;
    };
    std::vector<Pending> stack{{scene->mRootNode, Eigen::Matrix4d::Identity(), QString()}};
    std::unordered_set<const aiNode*> visited;
    std::map<std::pair<std::vector<unsigned>, std::vector<double>>, int> geometryByKey;  // -1: dropped
    std::map<std::pair<std::vector<unsigned>, std::vector<double>>, QString> dropReason;
    std::size_t placedTriangles = 0;
    std::size_t nodesDone = 0;
    while (!stack.empty()) {
        const Pending pending = stack.back();
        stack.pop_back();
        const aiNode& node = *pending.node;
        if (!visited.insert(&node).second) {
            assembly.warnings << tr("node \"%1\" is referenced twice; the repeat was skipped").arg(nodeName(node));
            continue;
        }
        const Eigen::Matrix4d world = pending.parentWorld * toEigen(node.mTransformation);
        const QString name = nodeName(node);
        const bool artificialRoot =
            &node == scene->mRootNode && node.mNumMeshes == 0 && isArtificialRootName(name, file);
        const QString nodePath = artificialRoot                 ? QString()
                                 : pending.parentPath.isEmpty() ? name
                                                                : pending.parentPath + QLatin1Char('/') + name;
        for (unsigned c = node.mNumChildren; c-- > 0;)
            stack.push_back({node.mChildren[c], world, nodePath});
        if (options.progress && (++nodesDone % 64) == 0 && !options.progress(0.5))
            throw ImportError(tr("%1: import cancelled").arg(path).toStdString());
        if (!hasTriangleMesh(*scene, node))
            continue;

        const QString shownPath = nodePath.isEmpty() ? tr("(root)") : nodePath;
        if (!world.allFinite()) {
            assembly.dropped.push_back({shownPath, tr("its transform has NaN or infinite entries")});
            continue;
        }
        Part part;
        Eigen::Matrix3d shape;
        splitRigid(world, part.transform, shape);
        part.nodePath = shownPath;
        part.name = partName(node);
        if (part.name.isEmpty())
            part.name = QString::fromUtf8(scene->mMeshes[node.mMeshes[0]]->mName.C_Str());
        if (part.name.isEmpty())
            part.name = tr("part");
        part.colour = materialColour(*scene, *scene->mMeshes[node.mMeshes[0]]);

        std::vector<unsigned> meshes(node.mMeshes, node.mMeshes + node.mNumMeshes);
        std::vector<double> shapeKey(shape.data(), shape.data() + 9);
        const auto key = std::make_pair(meshes, shapeKey);
        auto known = geometryByKey.find(key);
        if (known != geometryByKey.end()) {
            if (known->second < 0) {
                assembly.dropped.push_back({shownPath, dropReason[key]});
                continue;
            }
            part.geometry = known->second;
            ++assembly.instancing.fileInstances;
        } else {
            NodeGeometry collected = collectNodeGeometry(*scene, node, shape);
            QString reason;
            Geometry geometry;
            if (collected.nonFinite) {
                reason = tr("its vertices have NaN or infinite coordinates");
            } else if (collected.mesh.triangles.empty()) {
                reason = tr("it has no triangles");
            } else {
                geometry.preparation = {};
                gpu::PreparedMesh prepared = gpu::prepareMesh(collected.mesh);
                if (prepared.mesh.triangles.empty() || gpu::surfaceArea(prepared.mesh) <= 0)
                    reason = tr("its surface has zero area");
                geometry.mesh = std::move(prepared.mesh);
                geometry.preparation = prepared.report;
            }
            if (!reason.isEmpty()) {
                geometryByKey[key] = -1;
                dropReason[key] = reason;
                assembly.dropped.push_back({shownPath, reason});
                continue;
            }
            geometry.name = QString::fromUtf8(scene->mMeshes[node.mMeshes[0]]->mName.C_Str());
            if (geometry.name.isEmpty())
                geometry.name = part.name;
            part.geometry = int(assembly.geometries.size());
            geometryByKey[key] = part.geometry;
            assembly.geometries.push_back(std::move(geometry));
        }
        placedTriangles += assembly.geometries[std::size_t(part.geometry)].mesh.triangles.size();
        assembly.parts.push_back(std::move(part));
    }
    if (placedTriangles > 4 * options.maximumTriangles)
        throw ImportError(tr("%1: %2 placed triangles exceed the import limit of %3")
                              .arg(path)
                              .arg(qulonglong(placedTriangles))
                              .arg(qulonglong(4 * options.maximumTriangles))
                              .toStdString());

    if (assembly.parts.empty()) {
        if (assembly.dropped.empty())
            throw ImportError(tr("%1: the scene contains no triangle meshes").arg(path).toStdString());
        throw ImportError(tr("%1: no part could be imported (%2 dropped; first: %3 – %4)")
                              .arg(path)
                              .arg(assembly.dropped.size())
                              .arg(assembly.dropped.front().nodePath, assembly.dropped.front().reason)
                              .toStdString());
    }
    assignUniqueNames(assembly.parts);
    if (options.detectIdenticalGeometries)
        assembly.instancing.detectedInstances = mergeIdenticalGeometries(assembly);
    for (const Geometry& geometry : assembly.geometries)
        if (!geometry.preparation.closed)
            assembly.warnings << tr("geometry \"%1\" is open (%2 boundary, %3 non-manifold edges)")
                                     .arg(geometry.name)
                                     .arg(geometry.preparation.boundaryEdges)
                                     .arg(geometry.preparation.nonManifoldEdges);
    if (options.progress)
        options.progress(1.0);
    return assembly;
}

}  // namespace unbolt::model
