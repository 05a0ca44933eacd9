// What the viewport uploads per geometry: normals split at creases and smooth on curved
// surfaces, feature edges at creases only.
#include "unbolt/examples/mesh_builder.h"
#include "unbolt/views/render_mesh.h"

#include <QObject>
#include <QTest>

#include <memory>

namespace unbolt::views::test {
namespace {

gpu::TriangleMesh toTriangleMesh(const examples::Mesh& mesh)
{
    gpu::TriangleMesh result;
    result.vertices = mesh.vertices;
    for (const auto& t : mesh.triangles)
        result.triangles.push_back({t[0], t[1], t[2]});
    return result;
}

class RenderMeshTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void aBoxHasTwelveEdgesAndFlatFaces()
    {
        const RenderMesh mesh = buildRenderMesh(toTriangleMesh(examples::box({0, 0, 0}, {1, 2, 3})));
        QCOMPARE(mesh.edges.size(), std::size_t(2 * 12));  // the face diagonals are no edges
        QCOMPARE(mesh.vertices.size(), std::size_t(24));   // each corner once per face
        QCOMPARE(mesh.triangles.size(), std::size_t(36));
        for (const RenderVertex& v : mesh.vertices) {
            const double length =
                std::sqrt(v.normal[0] * v.normal[0] + v.normal[1] * v.normal[1] + v.normal[2] * v.normal[2]);
            QVERIFY(std::abs(length - 1.0) < 1e-6);
            // Flat faces: each normal is an axis.
            QVERIFY(std::max({std::abs(v.normal[0]), std::abs(v.normal[1]), std::abs(v.normal[2])}) > 0.9999f);
        }
    }

    void aCylinderIsSmoothAroundAndCreasedAtItsCaps()
    {
        const int segments = 32;
        const RenderMesh mesh = buildRenderMesh(toTriangleMesh(examples::cylinderY(1.0, 0.0, 2.0, segments)));
        // Only the two rims are edges: `segments` segments each.
        QCOMPARE(mesh.edges.size(), std::size_t(2 * 2 * segments));
        // Side vertices have radial normals (no y component), cap vertices axial ones.
        int radial = 0;
        for (const RenderVertex& v : mesh.vertices)
            if (std::abs(v.normal[1]) < 1e-6f)
                ++radial;
        QCOMPARE(radial, 2 * segments);
    }
};

}  // namespace

std::unique_ptr<QObject> makeRenderMeshTest()
{
    return std::make_unique<RenderMeshTest>();
}

}  // namespace unbolt::views::test

#include "render_mesh_test.moc"
