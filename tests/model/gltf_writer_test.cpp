// glTF output: a written assembly imports back with the same parts, instancing and placement.
#include "test_files.h"
#include "test_meshes.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/gltf_writer.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace unbolt::model {
namespace {

Assembly sampleAssembly()
{
    Assembly assembly;
    for (const gpu::TriangleMesh& mesh : {test::lShape(), gpu::test::cylinder(0.25, 0, 1, 12)}) {
        Geometry geometry;
        geometry.name = QStringLiteral("geometry");
        gpu::PreparedMesh prepared = gpu::prepareMesh(mesh);
        geometry.mesh = prepared.mesh;
        geometry.preparation = prepared.report;
        assembly.geometries.push_back(geometry);
    }
    for (int i = 0; i < 5; ++i) {
        Part part;
        part.name = QStringLiteral("part.%1").arg(i);
        part.nodePath = i < 3 ? part.name : QStringLiteral("group/sub/") + part.name;
        part.geometry = i % 2;
        part.transform.rotation = Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
        part.transform.translation = Eigen::Vector3d(i, 2.0 * i, -i);
        part.colour = {0.1f * float(i), 0.5f, 0.2f, 1.0f};
        assembly.parts.push_back(part);
    }
    return assembly;
}

TEST(GltfWriter, RoundTripKeepsPartsInstancingAndPlacement)
{
    const Assembly original = sampleAssembly();
    QTemporaryDir dir;
    for (const char* name : {"round.glb", "round.gltf"}) {
        const QString path = dir.filePath(QLatin1String(name));
        writeGltf(original, path);
        const Assembly back = importAssembly(path);
        ASSERT_EQ(back.parts.size(), original.parts.size()) << name;
        EXPECT_EQ(back.geometries.size(), 2u) << name;
        for (std::size_t p = 0; p < original.parts.size(); ++p) {
            EXPECT_EQ(back.parts[p].name, original.parts[p].name);
            EXPECT_EQ(back.parts[p].nodePath, original.parts[p].nodePath);
            const gpu::BoundingBox a = worldBoundingBox(original, original.parts[p]);
            const gpu::BoundingBox b = worldBoundingBox(back, back.parts[p]);
            EXPECT_TRUE(a.min.isApprox(b.min, 1e-5)) << p;
            EXPECT_TRUE(a.max.isApprox(b.max, 1e-5)) << p;
            EXPECT_NEAR(back.parts[p].colour[0], original.parts[p].colour[0], 1e-6);
        }
    }
}

TEST(GltfWriter, RefusesOtherSuffixesAndUnwritablePaths)
{
    EXPECT_THROW(writeGltf(sampleAssembly(), QStringLiteral("/tmp/x.obj")), ExportError);
    EXPECT_THROW(writeGltf(sampleAssembly(), QStringLiteral("/nonexistent/dir/x.glb")), ExportError);
}

}  // namespace
}  // namespace unbolt::model
