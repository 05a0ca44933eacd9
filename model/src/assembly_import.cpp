// Import into the assembly of DESIGN.md §2: mesh files through assimp, B-rep files (STEP, IGES,
// BREP) handed to the Open CASCADE importer (cad_import.cpp) where the build has it.
#include "unbolt/model/assembly_import.h"

#include "cad_import.h"
#include "import_support.h"
#include "ldraw_import.h"

#include <assimp/Importer.hpp>
#include <assimp/ProgressHandler.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <QFileInfo>
#include <QRegularExpression>

#include <map>
#include <unordered_set>

namespace unbolt::model {
namespace {

QString tr(const char* text)
{
    return detail::importTr(text);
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
gpu::TriangleMesh collectNodeGeometry(const aiScene& scene, const aiNode& node, const Eigen::Matrix3d& shape)
{
    gpu::TriangleMesh result;
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
        const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
        if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE))
            continue;
        const std::uint32_t base = std::uint32_t(result.vertices.size());
        for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
            const aiVector3D& p = mesh.mVertices[v];
            result.vertices.emplace_back(p.x, p.y, p.z);
        }
        for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
            const aiFace& face = mesh.mFaces[f];
            if (face.mNumIndices == 3)
                result.triangles.push_back({base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
        }
    }
    detail::applyShape(result, shape);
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

}  // namespace

QStringList importableSuffixes()
{
    QStringList suffixes{QStringLiteral("gltf"), QStringLiteral("glb"), QStringLiteral("obj"),
                         QStringLiteral("stl"),  QStringLiteral("ply"), QStringLiteral("dae"),
                         QStringLiteral("3mf"),  QStringLiteral("fbx"), QStringLiteral("3ds")};
    suffixes << detail::ldrawSuffixes();
    if (cadImportAvailable())
        suffixes << detail::cadSuffixes();
    return suffixes;
}

bool cadImportAvailable()
{
#ifdef UNBOLT_HAVE_OCCT
    return true;
#else
    return false;
#endif
}

Assembly importAssembly(const QString& path, const ImportOptions& options)
{
    const QFileInfo file(path);
    if (!file.exists())
        throw ImportError(tr("%1: no such file").arg(path).toStdString());
    if (!file.isFile() || !file.isReadable())
        throw ImportError(tr("%1: not a readable file").arg(path).toStdString());
    const QString suffix = file.suffix().toLower();
    if (detail::ldrawSuffixes().contains(suffix))
        return detail::importLDrawAssembly(path, options);
    if (detail::cadSuffixes().contains(suffix)) {
#ifdef UNBOLT_HAVE_OCCT
        return detail::importCadAssembly(path, suffix, options);
#else
        throw ImportError(tr("%1: STEP, IGES and BREP files are read through Open CASCADE, which this build of Unbolt "
                             "does not have (rebuild with -DUNBOLT_OCCT=ON, or convert the file to glTF)")
                              .arg(path)
                              .toStdString());
#endif
    }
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
        detail::splitRigid(world, part.transform, shape);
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
            Geometry geometry;
            const QString reason = detail::prepareGeometry(collectNodeGeometry(*scene, node, shape), geometry);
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
        assembly.parts.push_back(std::move(part));
    }
    detail::finishImport(assembly, path, options);
    return assembly;
}

}  // namespace unbolt::model
