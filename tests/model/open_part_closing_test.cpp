// Open parts of mesh files closed volumetrically for blocking only (open_part_closing.h): the
// blocking mesh closed and within the fidelity bound, small parts kept in shape, not bigger than
// the original, far fewer triangles than a finely tiled original, the shown mesh unchanged, the
// option off as before, kept by the project file; and the inward simplification of the copies
// (inward_simplification.h): closed, only ever shrinking.
#include "test_files.h"
#include "test_meshes.h"

#include "../../model/src/open_part_closing.h"
#include "unbolt/gpu/inward_simplification.h"
#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/triangle_bvh.h"
#include "unbolt/model/assembly_import.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/project_file.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unbolt::model {
namespace {

gpu::TriangleMesh withoutTriangles(gpu::TriangleMesh mesh, std::size_t first, std::size_t count)
{
    mesh.triangles.erase(mesh.triangles.begin() + std::ptrdiff_t(first),
                         mesh.triangles.begin() + std::ptrdiff_t(first + count));
    return mesh;
}

// `mesh` with a crack around its first triangle (which shrinks by 1% towards its centre), as
// CAD exports leave between faces.
gpu::TriangleMesh cracked(gpu::TriangleMesh mesh)
{
    const gpu::Triangle first = mesh.triangles[0];
    const Eigen::Vector3d centre = (mesh.vertices[first[0]] + mesh.vertices[first[1]] + mesh.vertices[first[2]]) / 3;
    for (std::size_t k = 0; k < 3; ++k) {
        mesh.triangles[0][k] = std::uint32_t(mesh.vertices.size());
        mesh.vertices.push_back(centre + 0.99 * (mesh.vertices[first[k]] - centre));
    }
    return mesh;
}

// The intact U-shaped block: a bar 4 × 1 with two uprights either side of a slot 1 wide and 2
// deep, 2 thick (the U extruded along z), outward oriented.
gpu::TriangleMesh slottedBlock(double scale)
{
    const double u[8][2] = {{0, 0}, {4, 0}, {4, 3}, {2.5, 3}, {2.5, 1}, {1.5, 1}, {1.5, 3}, {0, 3}};
    gpu::TriangleMesh mesh;
    for (const double z : {0.0, 2.0})
        for (const auto& p : u)
            mesh.vertices.push_back(scale * Eigen::Vector3d(p[0], p[1], z));
    // The U's ears, counter-clockwise seen from +z.
    const std::uint32_t cap[6][3] = {{4, 2, 3}, {1, 2, 4}, {0, 1, 4}, {0, 4, 5}, {5, 6, 7}, {0, 5, 7}};
    for (const auto& t : cap) {
        mesh.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
        mesh.triangles.push_back({t[0], t[2], t[1]});
    }
    for (std::uint32_t i = 0; i < 8; ++i) {
        const std::uint32_t j = (i + 1) % 8;
        mesh.triangles.push_back({i, j, j + 8});
        mesh.triangles.push_back({i, j + 8, i + 8});
    }
    return mesh;
}

// The box [0, size] tiled with n × n squares on each face (as CAD exports tile big flat faces),
// outward oriented; the faces' borders are welded on import.
gpu::TriangleMesh tiledBox(const Eigen::Vector3d& size, int n)
{
    const Eigen::Vector3d x = size.x() * Eigen::Vector3d::UnitX(), y = size.y() * Eigen::Vector3d::UnitY(),
                          z = size.z() * Eigen::Vector3d::UnitZ(), o = Eigen::Vector3d::Zero();
    // Each face: a corner and two sides whose cross product points outward.
    const Eigen::Vector3d faces[6][3] = {{o, y, x}, {z, x, y}, {o, x, z}, {y, z, x}, {o, z, y}, {x, y, z}};
    gpu::TriangleMesh mesh;
    for (const auto& [corner, u, v] : faces) {
        const auto index = [&, first = std::uint32_t(mesh.vertices.size())](int i, int j) {
            return first + std::uint32_t(i * (n + 1) + j);
        };
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j)
                mesh.vertices.push_back(corner + (double(i) / n) * u + (double(j) / n) * v);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                mesh.triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
                mesh.triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
            }
    }
    return mesh;
}

// A torus (major radius 2, minor 0.7) of 48 × 24 quads: curved both ways, concave inside.
gpu::TriangleMesh torus()
{
    const int around = 48, across = 24;
    const double pi = std::acos(-1.0);
    gpu::TriangleMesh mesh;
    for (int i = 0; i < around; ++i)
        for (int j = 0; j < across; ++j) {
            const double a = 2 * pi * i / around, b = 2 * pi * j / across;
            const double r = 2 + 0.7 * std::cos(b);
            mesh.vertices.emplace_back(r * std::cos(a), r * std::sin(a), 0.7 * std::sin(b));
        }
    const auto index = [&](int i, int j) { return std::uint32_t((i % around) * across + j % across); };
    for (int i = 0; i < around; ++i)
        for (int j = 0; j < across; ++j) {
            mesh.triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
            mesh.triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
        }
    return mesh;
}

// A closed block much bigger than the test parts, as the housing of an assembly.
gpu::TriangleMesh housing()
{
    return gpu::test::box({0, 0, 0}, {20, 20, 20});
}

// Half a cylinder's side, 1 in radius and 3 long: a bent sheet without thickness.
gpu::TriangleMesh thinShell()
{
    gpu::TriangleMesh mesh;
    const int segments = 24;
    for (int i = 0; i <= segments; ++i) {
        const double a = std::acos(-1.0) * i / segments;
        mesh.vertices.emplace_back(std::cos(a), std::sin(a), 0);
        mesh.vertices.emplace_back(std::cos(a), std::sin(a), 3);
    }
    for (std::uint32_t i = 0; i < std::uint32_t(segments); ++i) {
        mesh.triangles.push_back({2 * i, 2 * i + 2, 2 * i + 1});
        mesh.triangles.push_back({2 * i + 1, 2 * i + 2, 2 * i + 3});
    }
    return mesh;
}

Assembly importedGltf(const QTemporaryDir& dir, const std::vector<gpu::TriangleMesh>& meshes,
                      const ImportOptions& options = {})
{
    test::GltfBuilder gltf;
    for (std::size_t m = 0; m < meshes.size(); ++m)
        gltf.addNode(QStringLiteral("part%1").arg(m), gltf.addMesh(meshes[m], QStringLiteral("mesh%1").arg(m)), -1,
                     {{QStringLiteral("translation"), QJsonArray{10.0 * double(m), 0, 0}}});
    const QString path = dir.filePath(QStringLiteral("open.gltf"));
    gltf.write(path);
    return importAssembly(path, options);
}

// The closing of geometry `g` is closed and within its bound; returns it.
const gpu::TriangleMesh& expectClosedWithinBound(const Geometry& geometry)
{
    EXPECT_FALSE(geometry.preparation.closed) << "the shown mesh stays open";
    EXPECT_TRUE(gpu::isClosedManifold(geometry.blockingMesh));
    const double diagonal = gpu::boundingBox(geometry.mesh).diagonal();
    EXPECT_GT(geometry.closingVoxel, 0);
    EXPECT_LE(geometry.closingDeviation, 5 * geometry.closingVoxel);
    EXPECT_LE(geometry.closingDeviation, diagonal / 20);
    EXPECT_NEAR(detail::sampledHausdorffDistance(geometry.mesh, geometry.blockingMesh, geometry.closingVoxel / 2),
                geometry.closingDeviation, 1e-9);
    return geometry.blockingMesh;
}

TEST(OpenPartClosing, SampledHausdorffDistanceOfParallelSquares)
{
    const gpu::TriangleMesh lower = withoutTriangles(gpu::test::box({0, 0, 0}, {1, 1, 1}), 2, 10);
    gpu::TriangleMesh upper = lower;
    for (Eigen::Vector3d& v : upper.vertices)
        v.z() += 0.3;
    EXPECT_NEAR(detail::sampledHausdorffDistance(lower, upper, 0.1), 0.3, 1e-12);
    // One side far: the distance is two-sided.
    gpu::TriangleMesh wider = upper;
    wider.vertices[1].x() = 2;
    EXPECT_GT(detail::sampledHausdorffDistance(lower, wider, 0.1), 0.9);
}

// Flat faces shrink to a few triangles; edges and corners (whose collapse would cut off more
// than the bound) stay, so the volume is the box's.
TEST(InwardSimplification, ATiledBoxKeepsItsShapeWithFewTriangles)
{
    const gpu::TriangleMesh tiled = gpu::prepareMesh(tiledBox({6, 4, 2}, 16)).mesh;
    ASSERT_TRUE(gpu::isClosedManifold(tiled));
    const gpu::TriangleMesh simplified = gpu::simplifyInward(tiled, 0.01);
    EXPECT_TRUE(gpu::isClosedManifold(simplified));
    EXPECT_LE(simplified.triangles.size(), 60u) << "of " << tiled.triangles.size();
    EXPECT_NEAR(gpu::signedVolume(simplified), 48, 1e-9);
    EXPECT_EQ(gpu::boundingBox(simplified).min, gpu::boundingBox(tiled).min);
    EXPECT_EQ(gpu::boundingBox(simplified).max, gpu::boundingBox(tiled).max);
}

// On a curved, partly concave surface the simplified copy lies inside the original everywhere,
// not only at its vertices (which are the original's).
TEST(InwardSimplification, ATorusOnlyShrinks)
{
    const gpu::TriangleMesh original = torus();
    ASSERT_TRUE(gpu::isClosedManifold(original));
    ASSERT_GT(gpu::signedVolume(original), 0) << "outward";
    const gpu::TriangleMesh simplified = gpu::simplifyInward(original, 0.1);
    EXPECT_TRUE(gpu::isClosedManifold(simplified));
    EXPECT_TRUE(gpu::selfIntersections(simplified).empty());
    EXPECT_LT(simplified.triangles.size(), original.triangles.size() / 2) << simplified.triangles.size();
    EXPECT_LT(gpu::signedVolume(simplified), gpu::signedVolume(original));
    const gpu::TriangleBvh tree(original);
    double outside = 0;
    for (const gpu::Triangle& t : simplified.triangles)
        for (const double a : {0.1, 1.0 / 3, 0.45})
            for (const double b : {0.1, 1.0 / 3, 0.45}) {
                const Eigen::Vector3d p = simplified.vertices[t[0]] +
                                          a * (simplified.vertices[t[1]] - simplified.vertices[t[0]]) +
                                          b * (simplified.vertices[t[2]] - simplified.vertices[t[0]]);
                if (!gpu::isInsideClosedMesh(tree, p))
                    outside = std::max(outside, tree.distanceTo(p));
            }
    EXPECT_LE(outside, 1e-4 * 0.1);
    EXPECT_LE(detail::sampledHausdorffDistance(original, simplified, 0.02), 0.1 * 2);
}

TEST(OpenPartClosing, AnOpenBoxIsClosedForBlockingAndShownAsImported)
{
    if (!volumetricRepairAvailable())
        GTEST_SKIP() << "built without OpenVDB";
    QTemporaryDir dir;
    const gpu::TriangleMesh cup = withoutTriangles(gpu::test::box({0, 0, 0}, {6, 2, 1}), 2, 2);
    const Assembly closed = importedGltf(dir, {cup, housing()});
    ImportOptions off;
    off.closeOpenParts = false;
    const Assembly open = importedGltf(dir, {cup, housing()}, off);

    ASSERT_EQ(closed.geometries.size(), 2u);
    const Geometry& geometry = closed.geometries[0];
    expectClosedWithinBound(geometry);
    EXPECT_EQ(geometry.mesh.vertices, open.geometries[0].mesh.vertices) << "the shown mesh is unchanged";
    EXPECT_EQ(geometry.mesh.triangles, open.geometries[0].mesh.triangles);
    const gpu::Scene scene = blockingScene(closed);
    EXPECT_EQ(scene.geometries[0].triangles, geometry.blockingMesh.triangles) << "the engine blocks with the copy";
    const QString warnings = closed.warnings.join(QLatin1Char('\n'));
    EXPECT_TRUE(warnings.contains(QStringLiteral("1 open part(s) closed volumetrically"))) << qPrintable(warnings);
    EXPECT_FALSE(warnings.contains(QStringLiteral("is open"))) << qPrintable(warnings);

    // The option off: no copy, the engine gets the open mesh and the warning names it.
    EXPECT_TRUE(open.geometries[0].blockingMesh.triangles.empty());
    EXPECT_EQ(blockingScene(open).geometries[0].triangles, open.geometries[0].mesh.triangles);
    EXPECT_TRUE(open.warnings.join(QLatin1Char('\n')).contains(QStringLiteral("\"mesh0\" is open")));
}

TEST(OpenPartClosing, AThinOpenShellGetsAClosedSkin)
{
    if (!volumetricRepairAvailable())
        GTEST_SKIP() << "built without OpenVDB";
    QTemporaryDir dir;
    const Assembly assembly = importedGltf(dir, {thinShell(), housing()});
    const gpu::TriangleMesh& skin = expectClosedWithinBound(assembly.geometries[0]);
    // A skin around the sheet: the axis (inside the half cylinder) stays free.
    EXPECT_FALSE(gpu::isInsideClosedMesh(skin, {0, 0.2, 1.5}));
    EXPECT_GT(gpu::signedVolume(skin), 0);
    EXPECT_EQ(assembly.geometries[0].closingErosion, 0) << "a skin lies around the sheet, not inside it";
}

// A small slotted part beside a big closed block: the first voxel from the assembly would make
// it a box of a few voxels; the bound refines it until the slot is kept.
TEST(OpenPartClosing, ASmallPartKeepsItsSlotAndIsNotBiggerThanTheOriginal)
{
    if (!volumetricRepairAvailable())
        GTEST_SKIP() << "built without OpenVDB";
    QTemporaryDir dir;
    const double scale = 0.25;
    const gpu::TriangleMesh intact = gpu::prepareMesh(slottedBlock(scale)).mesh;
    const Assembly assembly =
        importedGltf(dir, {cracked(slottedBlock(scale)), gpu::test::box({0, 0, 0}, {100, 100, 100})});
    ASSERT_EQ(assembly.geometries.size(), 2u);
    const gpu::TriangleMesh& closed = expectClosedWithinBound(assembly.geometries[0]);
    EXPECT_TRUE(assembly.geometries[1].blockingMesh.triangles.empty()) << "closed parts need no copy";
    // The repair's erosion of half a voxel is recorded, so that the engine does not erode the
    // copy again; the closed block has no copy and is eroded by the engine.
    EXPECT_DOUBLE_EQ(assembly.geometries[0].closingErosion, 0.5 * assembly.geometries[0].closingVoxel);
    EXPECT_EQ(blockingScene(assembly).alreadyEroded, (std::vector<double>{assembly.geometries[0].closingErosion, 0.0}));
    EXPECT_GT(closed.triangles.size(), 100u) << "not collapsed into a box";
    EXPECT_LT(assembly.geometries[0].closingVoxel, worldBoundingBox(assembly).diagonal() / 400)
        << "finer than the assembly allows";
    EXPECT_FALSE(gpu::isInsideClosedMesh(closed, scale * Eigen::Vector3d(2, 2, 1))) << "the slot stays open";
    EXPECT_TRUE(gpu::isInsideClosedMesh(closed, scale * Eigen::Vector3d(0.75, 2, 1)));
    EXPECT_TRUE(gpu::isInsideClosedMesh(closed, scale * Eigen::Vector3d(2, 0.5, 1)));

    // Contact semantics: the closed copy stays inside the intact part but for what the
    // remeshing adds in its concave edges (the slot's bottom), less the erosion.
    const gpu::TriangleBvh tree(intact);
    double outside = 0;
    for (const Eigen::Vector3d& v : closed.vertices)
        if (!gpu::isInsideClosedMesh(tree, v))
            outside = std::max(outside, tree.distanceTo(v));
    EXPECT_LE(outside, 0.35 * assembly.geometries[0].closingVoxel);
}

// A big flat-faced part with a hole in one of its many tiles: the copy closes it with far fewer
// triangles than the original has, inside the original's box.
TEST(OpenPartClosing, AnOpenTiledBoxGetsACheaperCopyInsideItsBox)
{
    if (!volumetricRepairAvailable())
        GTEST_SKIP() << "built without OpenVDB";
    QTemporaryDir dir;
    const gpu::TriangleMesh tiled = withoutTriangles(tiledBox({12, 4, 2}, 16), 2 * (8 * 16 + 8), 2);
    const Assembly assembly = importedGltf(dir, {tiled, housing()});
    const Geometry& geometry = assembly.geometries[0];
    const gpu::TriangleMesh& closed = expectClosedWithinBound(geometry);
    EXPECT_TRUE(gpu::selfIntersections(closed).empty());
    EXPECT_LT(closed.triangles.size(), geometry.mesh.triangles.size() / 4)
        << closed.triangles.size() << " of " << geometry.mesh.triangles.size();
    const gpu::BoundingBox box = gpu::boundingBox(closed), original = gpu::boundingBox(geometry.mesh);
    EXPECT_TRUE((box.min.array() >= original.min.array()).all() && (box.max.array() <= original.max.array()).all())
        << "eroded, so inside the original's box";
}

TEST(OpenPartClosing, TheProjectFileKeepsTheClosedCopy)
{
    if (!volumetricRepairAvailable())
        GTEST_SKIP() << "built without OpenVDB";
    QTemporaryDir dir;
    ProjectData data;
    data.assembly = importedGltf(dir, {thinShell(), housing()});
    ASSERT_FALSE(data.assembly.geometries[0].blockingMesh.triangles.empty());
    const QString path = dir.filePath(QStringLiteral("open.unbolt"));
    writeProjectFile(path, data);
    const ProjectData read = readProjectFile(path);
    EXPECT_TRUE(sameAssembly(data.assembly, read.assembly));
    EXPECT_EQ(read.assembly.geometries[0].blockingMesh.triangles, data.assembly.geometries[0].blockingMesh.triangles);
    EXPECT_EQ(read.assembly.geometries[0].closingDeviation, data.assembly.geometries[0].closingDeviation);
    EXPECT_TRUE(read.assembly.geometries[1].blockingMesh.triangles.empty());
}

}  // namespace
}  // namespace unbolt::model
