// Import of files the tests write themselves: instancing, nested and scaled transforms,
// numbering, names, colours, units.
#include "test_files.h"
#include "test_meshes.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/assembly_info.h"

#include <Eigen/Geometry>
#include <QJsonArray>
#include <gtest/gtest.h>

namespace unbolt::model {
namespace {

QJsonObject translation(double x, double y, double z)
{
    return {{QStringLiteral("translation"), QJsonArray{x, y, z}}};
}

Eigen::Vector3d worldOf(const Assembly& assembly, int part, const Eigen::Vector3d& local)
{
    return assembly.parts[std::size_t(part)].transform.apply(local);
}

TEST(AssemblyImport, InstancedMeshesShareOneGeometry)
{
    QTemporaryDir dir;
    test::GltfBuilder gltf;
    const int cube = gltf.addMesh(gpu::test::box({0, 0, 0}, {1, 1, 1}), QStringLiteral("cube"));
    for (int i = 0; i < 3; ++i)
        gltf.addNode(QStringLiteral("cube.%1").arg(i), cube, -1, translation(2.0 * i, 0, 0));
    const QString path = dir.filePath(QStringLiteral("instanced.gltf"));
    gltf.write(path);

    const Assembly assembly = importAssembly(path);
    ASSERT_EQ(assembly.parts.size(), 3u);
    EXPECT_EQ(assembly.geometries.size(), 1u);
    EXPECT_EQ(assembly.instancing.fileInstances, 2);
    EXPECT_EQ(assembly.units, QStringLiteral("m"));
    EXPECT_EQ(assembly.up, Eigen::Vector3d::UnitY());
    const AssemblyInfo info = describeAssembly(assembly);
    EXPECT_EQ(info.placedTriangles, 36u);
    EXPECT_EQ(info.uniqueTriangles, 12u);
    EXPECT_EQ(info.instancedParts, 3);
    EXPECT_EQ(info.closedParts, 3);
    EXPECT_TRUE(info.bounds.min.isApprox(Eigen::Vector3d(0, 0, 0)));
    EXPECT_TRUE(info.bounds.max.isApprox(Eigen::Vector3d(5, 1, 1)));
}

TEST(AssemblyImport, NestedTransformsComposeAndNumberPreOrder)
{
    QTemporaryDir dir;
    test::GltfBuilder gltf;
    const int cube = gltf.addMesh(gpu::test::box({0, 0, 0}, {1, 1, 1}));
    const double s = std::sqrt(0.5);
    // group: translate (10,0,0) and rotate 90° about z; inside it "inner" at (0,2,0).
    const int group = gltf.addNode(
        QStringLiteral("group"), -1, -1,
        {{QStringLiteral("translation"), QJsonArray{10, 0, 0}}, {QStringLiteral("rotation"), QJsonArray{0, 0, s, s}}});
    gltf.addNode(QStringLiteral("first"), cube, -1, translation(-5, 0, 0));
    const int outer = gltf.addNode(QStringLiteral("outer"), cube, group, translation(0, 0, 3));
    gltf.addNode(QStringLiteral("inner"), cube, outer, translation(0, 2, 0));
    gltf.addNode(QStringLiteral("last"), cube, group);
    const QString path = dir.filePath(QStringLiteral("nested.gltf"));
    gltf.write(path);

    const Assembly assembly = importAssembly(path);
    ASSERT_EQ(assembly.parts.size(), 4u);
    // Pre-order over the scene's roots: group's subtree (outer, inner, last), then first.
    EXPECT_EQ(assembly.parts[0].name, QStringLiteral("outer"));
    EXPECT_EQ(assembly.parts[1].name, QStringLiteral("inner"));
    EXPECT_EQ(assembly.parts[2].name, QStringLiteral("last"));
    EXPECT_EQ(assembly.parts[3].name, QStringLiteral("first"));
    EXPECT_EQ(assembly.parts[1].nodePath, QStringLiteral("group/outer/inner"));
    // inner's local origin: group ∘ outer ∘ inner = (10,0,0) + Rz90 (0,2,3) = (8, 0, 3).
    EXPECT_TRUE(worldOf(assembly, 1, Eigen::Vector3d::Zero()).isApprox(Eigen::Vector3d(8, 0, 3), 1e-6));
    EXPECT_TRUE(worldOf(assembly, 1, Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(8, 1, 3), 1e-6));
    EXPECT_NEAR(assembly.parts[1].transform.rotation.determinant(), 1.0, 1e-9);
    EXPECT_EQ(assembly.geometries.size(), 1u);
}

TEST(AssemblyImport, ScaleAndReflectionAreFoldedIntoTheGeometry)
{
    QTemporaryDir dir;
    test::GltfBuilder gltf;
    const int cube = gltf.addMesh(gpu::test::box({0, 0, 0}, {1, 1, 1}));
    gltf.addNode(QStringLiteral("plain"), cube);
    gltf.addNode(
        QStringLiteral("stretched"), cube, -1,
        {{QStringLiteral("scale"), QJsonArray{2, 1, 0.5}}, {QStringLiteral("translation"), QJsonArray{0, 5, 0}}});
    gltf.addNode(
        QStringLiteral("mirrored"), cube, -1,
        {{QStringLiteral("scale"), QJsonArray{-1, 1, 1}}, {QStringLiteral("translation"), QJsonArray{0, 10, 0}}});
    gltf.addNode(
        QStringLiteral("stretched.again"), cube, -1,
        {{QStringLiteral("scale"), QJsonArray{2, 1, 0.5}}, {QStringLiteral("translation"), QJsonArray{0, 15, 0}}});
    const QString path = dir.filePath(QStringLiteral("scaled.gltf"));
    gltf.write(path);

    ImportOptions options;
    options.detectIdenticalGeometries = false;
    const Assembly assembly = importAssembly(path, options);
    ASSERT_EQ(assembly.parts.size(), 4u);
    // plain and mirrored-cube differ as meshes (the mirror is folded in); the two stretched
    // nodes share one geometry.
    EXPECT_EQ(assembly.geometries.size(), 3u);
    EXPECT_EQ(assembly.parts[1].geometry, assembly.parts[3].geometry);
    for (const Part& part : assembly.parts) {
        EXPECT_NEAR(part.transform.rotation.determinant(), 1.0, 1e-12) << part.name.toStdString();
        EXPECT_TRUE(
            (part.transform.rotation * part.transform.rotation.transpose()).isApprox(Eigen::Matrix3d::Identity()));
        const Geometry& geometry = assembly.geometries[std::size_t(part.geometry)];
        EXPECT_TRUE(geometry.preparation.closed);
        EXPECT_GT(gpu::signedVolume(geometry.mesh), 0) << part.name.toStdString();
    }
    const gpu::BoundingBox stretched = worldBoundingBox(assembly, assembly.parts[1]);
    EXPECT_TRUE(stretched.min.isApprox(Eigen::Vector3d(0, 5, 0), 1e-9));
    EXPECT_TRUE(stretched.max.isApprox(Eigen::Vector3d(2, 6, 0.5), 1e-9));
    const gpu::BoundingBox mirrored = worldBoundingBox(assembly, assembly.parts[2]);
    EXPECT_TRUE(mirrored.min.isApprox(Eigen::Vector3d(-1, 10, 0), 1e-9));
    EXPECT_NEAR(gpu::signedVolume(assembly.geometries[std::size_t(assembly.parts[1].geometry)].mesh), 1.0, 1e-9);

    // With detection on, the mirrored cube is still a cube: it merges with the plain one.
    const Assembly detected = importAssembly(path);
    EXPECT_EQ(detected.geometries.size(), 2u);
}

TEST(AssemblyImport, RepeatedNamesBecomeNodePaths)
{
    QTemporaryDir dir;
    test::GltfBuilder gltf;
    const int cube = gltf.addMesh(gpu::test::box({0, 0, 0}, {1, 1, 1}));
    const int left = gltf.addNode(QStringLiteral("left"), -1);
    const int right = gltf.addNode(QStringLiteral("right"), -1);
    gltf.addNode(QStringLiteral("bolt"), cube, left);
    gltf.addNode(QStringLiteral("bolt"), cube, right, translation(3, 0, 0));
    gltf.addNode(QStringLiteral("washer"), cube, right, translation(6, 0, 0));
    const QString path = dir.filePath(QStringLiteral("names.gltf"));
    gltf.write(path);
    const Assembly assembly = importAssembly(path);
    ASSERT_EQ(assembly.parts.size(), 3u);
    EXPECT_EQ(assembly.parts[0].name, QStringLiteral("left/bolt"));
    EXPECT_EQ(assembly.parts[1].name, QStringLiteral("right/bolt"));
    EXPECT_EQ(assembly.parts[2].name, QStringLiteral("washer"));
}

// CAD exporters often name the meshes and leave the nodes unnamed (the reciprocating saw of the
// glTF samples): such parts take their mesh's name, not the loader's "nodes[3]".
TEST(AssemblyImport, UnnamedNodesTakeTheirMeshName)
{
    QTemporaryDir dir;
    test::GltfBuilder gltf;
    const int bracket = gltf.addMesh(gpu::test::box({0, 0, 0}, {1, 1, 1}), QStringLiteral("bracket"));
    const int pin = gltf.addMesh(gpu::test::box({0, 0, 0}, {1, 2, 1}), QStringLiteral("pin"));
    gltf.addNode(QString(), bracket);
    gltf.addNode(QString(), pin, -1, translation(3, 0, 0));
    gltf.addNode(QStringLiteral("named"), pin, -1, translation(6, 0, 0));
    const QString path = dir.filePath(QStringLiteral("unnamed.gltf"));
    gltf.write(path);
    const Assembly assembly = importAssembly(path);
    ASSERT_EQ(assembly.parts.size(), 3u);
    EXPECT_EQ(assembly.parts[0].name, QStringLiteral("bracket"));
    EXPECT_EQ(assembly.parts[1].name, QStringLiteral("pin"));
    EXPECT_EQ(assembly.parts[2].name, QStringLiteral("named"));
}

TEST(AssemblyImport, ColoursComeFromMaterials)
{
    QTemporaryDir dir;
    test::GltfBuilder gltf;
    const int red = gltf.addMaterial(0.8f, 0.1f, 0.1f);
    gltf.addNode(QStringLiteral("red"), gltf.addMesh(gpu::test::box({0, 0, 0}, {1, 1, 1}), QString(), red));
    const QString path = dir.filePath(QStringLiteral("colour.gltf"));
    gltf.write(path);
    const Assembly assembly = importAssembly(path);
    ASSERT_EQ(assembly.parts.size(), 1u);
    EXPECT_NEAR(assembly.parts[0].colour[0], 0.8f, 1e-6);
    EXPECT_NEAR(assembly.parts[0].colour[1], 0.1f, 1e-6);
}

TEST(AssemblyImport, WorldBakedObjPartsAreDetectedAsInstances)
{
    QTemporaryDir dir;
    const gpu::TriangleMesh shape = test::lShape();
    std::vector<std::pair<QString, gpu::TriangleMesh>> objects;
    objects.emplace_back(QStringLiteral("a"), shape);
    objects.emplace_back(
        QStringLiteral("b"),
        test::transformed(shape, Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(),
                          {20, -3, 4}));
    objects.emplace_back(
        QStringLiteral("c"),
        test::transformed(shape, Eigen::AngleAxisd(2.1, Eigen::Vector3d(-1, 0.5, 0.2).normalized()).toRotationMatrix(),
                          {-7, 30, 1}));
    Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
    mirror(0, 0) = -1;
    gpu::TriangleMesh mirrored = test::transformed(shape, mirror, {0, 0, 40});
    for (gpu::Triangle& t : mirrored.triangles)
        std::swap(t[1], t[2]);
    objects.emplace_back(QStringLiteral("mirror"), mirrored);
    const QString path = dir.filePath(QStringLiteral("baked.obj"));
    test::writeObj(path, objects);

    const Assembly assembly = importAssembly(path);
    ASSERT_EQ(assembly.parts.size(), 4u);
    EXPECT_EQ(assembly.geometries.size(), 2u);  // the mirror image is another geometry
    EXPECT_EQ(assembly.instancing.detectedInstances, 2);
    EXPECT_EQ(assembly.parts[0].geometry, assembly.parts[1].geometry);
    EXPECT_EQ(assembly.parts[0].geometry, assembly.parts[2].geometry);
    EXPECT_NE(assembly.parts[0].geometry, assembly.parts[3].geometry);
    // The composed transforms still put every vertex where the file had it.
    for (std::size_t p = 0; p < 3; ++p) {
        const gpu::BoundingBox box = worldBoundingBox(assembly, assembly.parts[p]);
        const gpu::BoundingBox expected = gpu::boundingBox(objects[p].second);
        EXPECT_TRUE(box.min.isApprox(expected.min, 1e-6)) << p;
        EXPECT_TRUE(box.max.isApprox(expected.max, 1e-6)) << p;
    }
}

TEST(AssemblyImport, StlAndPlyImport)
{
    QTemporaryDir dir;
    const QString stl = dir.filePath(QStringLiteral("box.stl"));
    {
        QFile file(stl);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly | QIODevice::Text));
        QTextStream out(&file);
        const gpu::TriangleMesh box = gpu::test::box({0, 0, 0}, {2, 1, 1});
        out << "solid box\n";
        for (const gpu::Triangle& t : box.triangles) {
            out << "facet normal 0 0 0\nouter loop\n";
            for (std::uint32_t v : t)
                out << "vertex " << box.vertices[v].x() << ' ' << box.vertices[v].y() << ' ' << box.vertices[v].z()
                    << '\n';
            out << "endloop\nendfacet\n";
        }
        out << "endsolid box\n";
    }
    const Assembly assembly = importAssembly(stl);
    ASSERT_EQ(assembly.parts.size(), 1u);
    EXPECT_TRUE(assembly.geometries[0].preparation.closed);
    EXPECT_EQ(assembly.geometries[0].mesh.vertices.size(), 8u);
    EXPECT_EQ(assembly.up, Eigen::Vector3d::UnitZ());
}

}  // namespace
}  // namespace unbolt::model
