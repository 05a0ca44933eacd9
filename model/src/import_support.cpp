// What the mesh and B-rep importers share (import_support.h).
#include "import_support.h"

#include "ldraw_import.h"
#include "open_part_closing.h"

#include "unbolt/model/geometry_identity.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <QCoreApplication>
#include <QHash>

namespace unbolt::model::detail {
namespace {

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
        if (plainCount[part.name] <= 1)
            continue;
        part.name = part.nodePath;
        if (pathCount[part.nodePath] > 1)
            part.name += QStringLiteral("#%1").arg(++seen[part.nodePath]);
    }
}

}  // namespace

QString importTr(const char* text, const char* disambiguation, int n)
{
    return QCoreApplication::translate("unbolt::model::AssemblyImport", text, disambiguation, n);
}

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

void applyShape(gpu::TriangleMesh& mesh, const Eigen::Matrix3d& shape)
{
    if (shape == Eigen::Matrix3d::Identity())
        return;
    for (Eigen::Vector3d& x : mesh.vertices)
        x = shape * x;
    if (shape.determinant() < 0)
        for (gpu::Triangle& t : mesh.triangles)
            std::swap(t[1], t[2]);
}

QString prepareGeometry(gpu::TriangleMesh mesh, Geometry& geometry)
{
    for (const Eigen::Vector3d& x : mesh.vertices)
        if (!x.allFinite())
            return importTr("its vertices have NaN or infinite coordinates");
    if (mesh.triangles.empty())
        return importTr("it has no triangles");
    gpu::PreparedMesh prepared = gpu::prepareMesh(mesh);
    if (prepared.mesh.triangles.empty() || gpu::surfaceArea(prepared.mesh) <= 0)
        return importTr("its surface has zero area");
    geometry.mesh = std::move(prepared.mesh);
    geometry.preparation = prepared.report;
    return {};
}

void finishImport(Assembly& assembly, const QString& path, const ImportOptions& options)
{
    const std::size_t placedTriangles = placedTriangleCount(assembly);
    if (placedTriangles > 4 * options.maximumTriangles)
        throw ImportError(importTr("%1: %2 placed triangles exceed the import limit of %3")
                              .arg(path)
                              .arg(qulonglong(placedTriangles))
                              .arg(qulonglong(4 * options.maximumTriangles))
                              .toStdString());
    if (assembly.parts.empty()) {
        if (assembly.dropped.empty())
            throw ImportError(importTr("%1: the scene contains no triangle meshes").arg(path).toStdString());
        throw ImportError(importTr("%1: no part could be imported (%2 dropped; first: %3 – %4)")
                              .arg(path)
                              .arg(assembly.dropped.size())
                              .arg(assembly.dropped.front().nodePath, assembly.dropped.front().reason)
                              .toStdString());
    }
    assignUniqueNames(assembly.parts);
    if (options.detectIdenticalGeometries)
        assembly.instancing.detectedInstances = mergeIdenticalGeometries(assembly);
    // LDraw gives its parts their closed copies itself (ldraw_import.cpp).
    if (!ldrawSuffixes().contains(assembly.format))
        closeOpenGeometries(assembly, options);
    for (const Geometry& geometry : assembly.geometries)
        if (!geometry.preparation.closed && geometry.blockingMesh.triangles.empty())
            assembly.warnings << importTr("geometry \"%1\" is open (%2 boundary, %3 non-manifold edges)")
                                     .arg(geometry.name)
                                     .arg(geometry.preparation.boundaryEdges)
                                     .arg(geometry.preparation.nonManifoldEdges);
    if (options.progress)
        options.progress(1.0);
}

}  // namespace unbolt::model::detail
