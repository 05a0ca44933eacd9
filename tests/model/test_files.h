// Writers of small model files for import tests: hand-built glTF (nodes, instancing, TRS),
// OBJ and ASCII STL, independent of Unbolt's own glTF writer.
#pragma once

#include "unbolt/gpu/mesh.h"
#include "unbolt/model/assembly_import.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QString>
#include <QTemporaryDir>

#include <vector>

namespace unbolt::model::test {

// A glTF document under construction; meshes are stored once, nodes reference them.
class GltfBuilder {
public:
    int addMesh(const gpu::TriangleMesh& mesh, const QString& name = QString(), int material = -1);
    int addMaterial(float r, float g, float b);
    // Adds a node (optionally with a mesh and a parent); `transform` holds glTF node keys
    // ("translation", "rotation", "scale", "matrix").
    int addNode(const QString& name, int mesh, int parent = -1, const QJsonObject& transform = {});
    void write(const QString& path) const;

private:
    QByteArray m_buffer;
    QJsonArray m_views, m_accessors, m_meshes, m_materials;
    std::vector<QJsonObject> m_nodes;
    std::vector<std::vector<int>> m_children;
    std::vector<int> m_roots;
};

// An OBJ file with one object per mesh, vertices already in world coordinates.
void writeObj(const QString& path, const std::vector<std::pair<QString, gpu::TriangleMesh>>& objects);

gpu::TriangleMesh transformed(gpu::TriangleMesh mesh, const Eigen::Matrix3d& rotation,
                              const Eigen::Vector3d& translation);

// The ImportError message of importing `path`, or "" when the import succeeded.
std::string importFailure(const QString& path, const ImportOptions& options = {});

// A chiral L-shaped solid made of two boxes (its mirror image is a different geometry).
gpu::TriangleMesh lShape();

}  // namespace unbolt::model::test
