// The LDraw reader on models the tests write: sub-models as assembly levels, part files as
// parts, colours and their inheritance, BFC windings, official steps, library look-up, missing
// parts, and the closing of parts made of separate surface pieces.
#include "ldraw_test_models.h"

#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/triangle_bvh.h"
#include "unbolt/model/assembly_import.h"
#include "unbolt/model/official_order.h"
#include "unbolt/model/project_data.h"
#include "unbolt/model/project_file.h"

#include <QDir>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <algorithm>

namespace unbolt::model {
namespace {

using test::ldrawBoxPrimitive;
using test::ldrawReference;
using test::ldrawScale;

// "cube.dat": the part made of box.dat scaled to 10 LDU, one closed shell.
QString cubePart()
{
    return test::ldrawHeader(QStringLiteral("cube.dat"), QStringLiteral("Part")) +
           ldrawReference(16, {0, 0, 0}, ldrawScale(5, 5, 5), QStringLiteral("box.dat")) + QStringLiteral("0 NOFILE\n");
}

const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();

TEST(LDrawImport, SubModelsAreLevelsPartFilesArePartsAndStepsAreKept)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("tower.mpd"));
    // Main: step 1 a red cube, step 2 the sub-model twice (blue, then inheriting 16 from the
    // main model: default grey), step 3 a direct-colour cube.
    QString text = QStringLiteral("0 FILE main.ldr\n0 Tower\n0 Name: main.ldr\n0 !LDRAW_ORG Model\n");
    text += ldrawReference(4, {0, 0, 0}, I, QStringLiteral("cube.dat"));
    text += QStringLiteral("0 STEP\n");
    text += ldrawReference(1, {0, -10, 0}, I, QStringLiteral("pair.ldr"));
    text += ldrawReference(16, {0, -30, 0}, I, QStringLiteral("PAIR.LDR"));
    text += QStringLiteral("0 STEP\n");
    text += ldrawReference(0x2FF0000, {0, -50, 0}, I, QStringLiteral("cube.dat"));
    text += QStringLiteral("0 STEP\n0 NOFILE\n");
    // The sub-model: a cube in its colour (16) and a yellow one above it, in two steps.
    text += QStringLiteral("0 FILE pair.ldr\n0 Pair\n0 !LDRAW_ORG Model\n");
    text += ldrawReference(16, {0, 0, 0}, I, QStringLiteral("cube.dat"));
    text += QStringLiteral("0 STEP\n");
    text += ldrawReference(14, {0, -10, 0}, I, QStringLiteral("cube.dat"));
    text += QStringLiteral("0 NOFILE\n");
    text += cubePart() + ldrawBoxPrimitive();
    test::writeLDraw(path, text);

    const Assembly assembly = importAssembly(path);
    ASSERT_EQ(assembly.parts.size(), 6u);
    EXPECT_EQ(assembly.geometries.size(), 1u) << "one colour-independent geometry per part file";
    EXPECT_EQ(assembly.instancing.fileInstances, 5);
    EXPECT_EQ(assembly.units, QStringLiteral("LDU"));
    EXPECT_EQ(assembly.up, -Eigen::Vector3d::UnitY());
    EXPECT_TRUE(assembly.geometries[0].preparation.closed);
    EXPECT_EQ(assembly.geometries[0].mesh.triangles.size(), 12u) << "a closed part is not remeshed";

    // File order of the part references, sub-model parts under their level.
    const QStringList paths{QStringLiteral("cube.dat"),
                            QStringLiteral("pair.ldr/cube.dat"),
                            QStringLiteral("pair.ldr/cube.dat"),
                            QStringLiteral("pair.ldr#2/cube.dat"),
                            QStringLiteral("pair.ldr#2/cube.dat"),
                            QStringLiteral("cube.dat")};
    for (qsizetype p = 0; p < paths.size(); ++p)
        EXPECT_EQ(assembly.parts[std::size_t(p)].nodePath, paths[p]) << p;
    EXPECT_TRUE(assembly.parts[3].transform.translation.isApprox(Eigen::Vector3d(0, -30, 0)));
    EXPECT_TRUE(assembly.parts[4].transform.translation.isApprox(Eigen::Vector3d(0, -40, 0)));

    // Colours: red, blue inherited, yellow, default grey inherited from the main model, direct red.
    EXPECT_GT(assembly.parts[0].colour[0], 0.4f);
    EXPECT_LT(assembly.parts[0].colour[1], 0.05f);
    EXPECT_GT(assembly.parts[1].colour[2], 0.2f);
    EXPECT_LT(assembly.parts[1].colour[0], 0.05f);
    EXPECT_GT(assembly.parts[2].colour[1], 0.4f);
    EXPECT_EQ(assembly.parts[3].colour, Part().colour);
    EXPECT_FLOAT_EQ(assembly.parts[5].colour[0], 1.0f);
    EXPECT_FLOAT_EQ(assembly.parts[5].colour[1], 0.0f);

    // Reading order: main step 1, then each sub-model's steps before the main step placing them.
    const std::vector<int> steps{assembly.parts[0].officialStep, assembly.parts[1].officialStep,
                                 assembly.parts[2].officialStep, assembly.parts[3].officialStep,
                                 assembly.parts[4].officialStep, assembly.parts[5].officialStep};
    EXPECT_LT(steps[0], steps[1]);
    EXPECT_LT(steps[1], steps[2]);
    EXPECT_LT(steps[2], steps[3]);
    EXPECT_LT(steps[3], steps[4]);
    EXPECT_LT(steps[4], steps[5]);

    // Saved and reopened, the steps come back.
    ProjectData data;
    data.assembly = assembly;
    data.modelRevision = newRevision();
    const QString projectPath = dir.filePath(QStringLiteral("tower.unbolt"));
    writeProjectFile(projectPath, data);
    const ProjectData reopened = readProjectFile(projectPath);
    EXPECT_TRUE(sameProject(data, reopened));
    EXPECT_EQ(reopened.assembly.parts[5].officialStep, steps[5]);
}

TEST(LDrawImport, BfcWindingMirroringAndInvertNextOrientTheSoup)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bfc.ldr"));
    // "half.dat": the top half of a cube, open at y = 0, certified CW (so every face is written
    // clockwise). "whole.dat" is it and its mirror image in y: one closed cube if the mirror
    // reverses the winding as BFC says.
    QString half = test::ldrawHeader(QStringLiteral("half.dat"), QStringLiteral("Subpart"), QStringLiteral("CW"));
    const Eigen::Vector3d a(-5, -5, -5), b(5, 0, 5);
    auto corner = [&](int x, int y, int z) {
        return Eigen::Vector3d(x ? b.x() : a.x(), y ? b.y() : a.y(), z ? b.z() : a.z());
    };
    // Counter-clockwise seen from inside: clockwise seen from outside.
    auto cw = [](std::vector<Eigen::Vector3d> p, const Eigen::Vector3d& outward) {
        return test::ldrawFace(p, -outward);
    };
    half += cw({corner(0, 0, 0), corner(1, 0, 0), corner(1, 0, 1), corner(0, 0, 1)}, -Eigen::Vector3d::UnitY());
    half += cw({corner(0, 0, 0), corner(1, 0, 0), corner(1, 1, 0), corner(0, 1, 0)}, -Eigen::Vector3d::UnitZ());
    half += cw({corner(0, 0, 1), corner(1, 0, 1), corner(1, 1, 1), corner(0, 1, 1)}, Eigen::Vector3d::UnitZ());
    half += cw({corner(0, 0, 0), corner(0, 0, 1), corner(0, 1, 1), corner(0, 1, 0)}, -Eigen::Vector3d::UnitX());
    half += cw({corner(1, 0, 0), corner(1, 0, 1), corner(1, 1, 1), corner(1, 1, 0)}, Eigen::Vector3d::UnitX());
    half += QStringLiteral("0 NOFILE\n");
    QString whole = test::ldrawHeader(QStringLiteral("whole.dat"), QStringLiteral("Part"));
    whole += ldrawReference(16, {0, 0, 0}, I, QStringLiteral("half.dat"));
    whole += ldrawReference(16, {0, 0, 0}, ldrawScale(1, -1, 1), QStringLiteral("half.dat"));
    whole += QStringLiteral("0 NOFILE\n");
    // "hollow.dat": a cube with a cube-shaped cavity, the inner cube under INVERTNEXT.
    QString hollow = test::ldrawHeader(QStringLiteral("hollow.dat"), QStringLiteral("Part"));
    hollow += ldrawReference(16, {0, 0, 0}, ldrawScale(10, 10, 10), QStringLiteral("box.dat"));
    hollow += QStringLiteral("0 BFC INVERTNEXT\n");
    hollow += ldrawReference(16, {0, 0, 0}, ldrawScale(5, 5, 5), QStringLiteral("box.dat"));
    hollow += QStringLiteral("0 NOFILE\n");
    QString text = QStringLiteral("0 FILE bfc.ldr\n0 !LDRAW_ORG Model\n");
    text += ldrawReference(4, {0, 0, 0}, I, QStringLiteral("whole.dat"));
    text += ldrawReference(4, {40, 0, 0}, I, QStringLiteral("hollow.dat"));
    text += QStringLiteral("0 NOFILE\n") + whole + half + hollow + ldrawBoxPrimitive();
    test::writeLDraw(path, text);

    ImportOptions options;
    options.volumetricRepair = false;  // the soups as BFC oriented them
    const Assembly assembly = importAssembly(path, options);
    ASSERT_EQ(assembly.parts.size(), 2u);
    const Geometry& cube = assembly.geometries[std::size_t(assembly.parts[0].geometry)];
    EXPECT_TRUE(cube.preparation.closed);
    EXPECT_EQ(cube.preparation.shells, 1u);
    EXPECT_EQ(cube.preparation.flippedTriangles, 0u) << "the mirrored half keeps its outward side";
    EXPECT_NEAR(gpu::signedVolume(cube.mesh), 1000, 1e-6);
    const Geometry& box = assembly.geometries[std::size_t(assembly.parts[1].geometry)];
    EXPECT_EQ(box.preparation.shells, 2u);
    EXPECT_EQ(box.preparation.flippedTriangles, 0u) << "INVERTNEXT winds the cavity inward";
    EXPECT_NEAR(gpu::signedVolume(box.mesh), 8000 - 1000, 1e-6);
}

TEST(LDrawImport, PartsComeFromTheLibraryFolderAndMissingOnesAreListed)
{
    QTemporaryDir dir;
    const QDir root(dir.path());
    root.mkpath(QStringLiteral("library/parts/s"));
    root.mkpath(QStringLiteral("library/p"));
    root.mkpath(QStringLiteral("model"));
    // A part whose faces sit in a sub-part (parts/s/, named with a backslash), which uses a
    // primitive from p/; names differ in case from the references.
    test::writeLDraw(dir.filePath(QStringLiteral("library/parts/Block.DAT")),
                     QStringLiteral("0 Block\n0 Name: block.dat\n0 !LDRAW_ORG Part\n0 BFC CERTIFY CCW\n") +
                         ldrawReference(16, {0, 0, 0}, I, QStringLiteral("s\\BLOCKS01.dat")));
    test::writeLDraw(dir.filePath(QStringLiteral("library/parts/s/blocks01.dat")),
                     QStringLiteral("0 Block sub-part\n0 !LDRAW_ORG Subpart\n0 BFC CERTIFY CCW\n") +
                         ldrawReference(16, {0, 0, 0}, ldrawScale(4, 4, 4), QStringLiteral("box.dat")));
    QString box = ldrawBoxPrimitive();
    box.remove(QStringLiteral("0 FILE box.dat\n")).remove(QStringLiteral("0 NOFILE\n"));
    test::writeLDraw(dir.filePath(QStringLiteral("library/p/box.dat")), box);
    const QString path = dir.filePath(QStringLiteral("model/blocks.ldr"));
    test::writeLDraw(path, QStringLiteral("0 Blocks\n0 !LDRAW_ORG Model\n") +
                               ldrawReference(4, {0, 0, 0}, I, QStringLiteral("block.dat")) +
                               ldrawReference(4, {8, 0, 0}, I, QStringLiteral("BLOCK.DAT")) +
                               ldrawReference(4, {16, 0, 0}, I, QStringLiteral("nowhere.dat")));

    // Without the library nothing is found.
    EXPECT_THROW(importAssembly(path), ImportError);

    ImportOptions options;
    options.ldrawLibrary = dir.filePath(QStringLiteral("library"));
    const Assembly assembly = importAssembly(path, options);
    ASSERT_EQ(assembly.parts.size(), 2u);
    EXPECT_EQ(assembly.parts[0].name, QStringLiteral("block.dat#1"));
    EXPECT_EQ(assembly.geometries.size(), 1u);
    EXPECT_TRUE(assembly.geometries[0].preparation.closed);
    ASSERT_EQ(assembly.dropped.size(), 1u);
    EXPECT_EQ(assembly.dropped[0].nodePath, QStringLiteral("nowhere.dat"));
    EXPECT_TRUE(assembly.warnings.join(QLatin1Char('\n')).contains(QStringLiteral("nowhere.dat")));
}

// A model of one 2 × 2 brick (test::ldrawBrick2x2), written into `dir`; returns its path.
QString writeBrickModel(const QTemporaryDir& dir)
{
    const QString path = dir.filePath(QStringLiteral("brick.mpd"));
    test::writeLDraw(path, QStringLiteral("0 FILE main.ldr\n0 !LDRAW_ORG Model\n") +
                               ldrawReference(4, {0, 0, 0}, I, QStringLiteral("brick2x2.dat")) +
                               QStringLiteral("0 NOFILE\n") + test::ldrawBrick2x2() + ldrawBoxPrimitive() +
                               test::ldrawStudPrimitive());
    return path;
}

// The import's options with the closed copies as the volumetric repair gives them, not simplified.
ImportOptions unsimplified()
{
    ImportOptions options;
    options.repairSimplificationVoxels = 0;
    return options;
}

TEST(LDrawImport, APartOfSeparatePiecesShowsItsFacesAndBlocksWithAClosedCopy)
{
    if (!volumetricRepairAvailable())
        GTEST_SKIP() << "built without OpenVDB";
    QTemporaryDir dir;
    const QString path = writeBrickModel(dir);
    ImportOptions open;
    open.volumetricRepair = false;
    const Assembly soup = importAssembly(path, open);
    ASSERT_EQ(soup.parts.size(), 1u);
    EXPECT_FALSE(soup.geometries[0].preparation.closed && soup.geometries[0].preparation.shells == 1);
    EXPECT_TRUE(soup.geometries[0].blockingMesh.triangles.empty());

    // The repair's copy itself here; simplified (the default) in the next test.
    const Assembly assembly = importAssembly(path, unsimplified());
    ASSERT_EQ(assembly.parts.size(), 1u);
    const Geometry& brick = assembly.geometries[0];
    // Shown (and exported): the welded faces, as without the closing.
    EXPECT_EQ(brick.mesh.vertices, soup.geometries[0].mesh.vertices);
    EXPECT_EQ(brick.mesh.triangles, soup.geometries[0].mesh.triangles);
    EXPECT_EQ(brick.preparation.closed, soup.geometries[0].preparation.closed);
    EXPECT_EQ(brick.preparation.shells, soup.geometries[0].preparation.shells);
    // Blocking: the closed copy, one shell.
    const gpu::TriangleMesh& closed = blockingMesh(brick);
    ASSERT_FALSE(brick.blockingMesh.triangles.empty());
    const gpu::MeshPreparationReport copy = gpu::prepareMesh(closed).report;
    EXPECT_TRUE(copy.closed);
    EXPECT_EQ(copy.shells, 1u);
    EXPECT_LT(closed.triangles.size(), 20000u) << "adaptive remeshing keeps the count sensible";
    EXPECT_NEAR(brick.closingVoxel, 0.5, 1e-9);
    // The erosion in the volume: the option's 0.1 LDU beyond the remeshing's error (one voxel of
    // 0.5 LDU), recorded so that the engine does not erode again and contacts allow for it.
    const double erosion = brick.closingErosion;
    EXPECT_NEAR(erosion, 0.1 + 0.5, 1e-9);
    EXPECT_DOUBLE_EQ(assembly.importErosion, erosion);
    // The body's volume (40·40·24 − 32·32·20 = 17,920) and the studs' (4 · 16-gon · 4 ≈ 1,763),
    // less the erosion over the surface and the voxel-sized chamfers of edges.
    const double area = gpu::surfaceArea(closed);
    EXPECT_NEAR(gpu::signedVolume(closed), 17920 + 1763 - erosion * area, 350) << "edges are chamfered by a voxel";
    const gpu::BoundingBox box = gpu::boundingBox(closed);
    EXPECT_NEAR(box.min.y(), -4 + erosion, 0.05);
    EXPECT_NEAR(box.max.y(), 24 - erosion, 0.05);
    EXPECT_NEAR(box.max.x(), 20 - erosion, 0.05);
    EXPECT_NEAR(worldBoundingBox(assembly).min.y(), -4, 1e-9) << "the shown faces are not eroded";
}

// How many of the points (the vertices and the face centres of `mesh`) lie outside the closed
// `container`, farther than `tolerance` from its surface.
int pointsOutside(const gpu::TriangleMesh& mesh, const gpu::TriangleMesh& container, double tolerance)
{
    const gpu::TriangleBvh tree(container);
    std::vector<Eigen::Vector3d> points = mesh.vertices;
    for (const gpu::Triangle& t : mesh.triangles)
        points.push_back((mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3);
    return int(std::count_if(points.begin(), points.end(), [&](const Eigen::Vector3d& p) {
        return !gpu::isInsideClosedMesh(tree, p) && tree.distanceTo(p) > tolerance;
    }));
}

TEST(LDrawImport, TheClosedCopyIsSimplifiedInwardToAFewBigFaces)
{
    if (!volumetricRepairAvailable())
        GTEST_SKIP() << "built without OpenVDB";
    QTemporaryDir dir;
    const QString path = writeBrickModel(dir);
    const Assembly repairedAssembly = importAssembly(path, unsimplified());
    const Assembly assembly = importAssembly(path);
    const Geometry& repaired = repairedAssembly.geometries[0];
    const Geometry& brick = assembly.geometries[0];
    const gpu::TriangleMesh& copy = brick.blockingMesh;
    const gpu::MeshPreparationReport report = gpu::prepareMesh(copy).report;
    EXPECT_TRUE(report.closed);
    EXPECT_EQ(report.shells, 1u);
    // The repair tiles the brick's flat faces with quads of a voxel (adaptivity merges some):
    // 8,280 triangles; simplified 1,186.
    EXPECT_GT(repaired.blockingMesh.triangles.size(), 6000u);
    EXPECT_LT(copy.triangles.size(), repaired.blockingMesh.triangles.size() / 6);
    EXPECT_LT(copy.triangles.size(), 1500u);
    // Inside the repair's copy, so eroded at least as far: the same erosion is recorded.
    const double bound = ImportOptions().repairSimplificationVoxels * brick.closingVoxel;
    EXPECT_EQ(pointsOutside(copy, repaired.blockingMesh, 1e-3 * bound), 0);
    EXPECT_DOUBLE_EQ(brick.closingVoxel, repaired.closingVoxel);
    EXPECT_DOUBLE_EQ(brick.closingErosion, repaired.closingErosion);
    EXPECT_DOUBLE_EQ(assembly.importErosion, repairedAssembly.importErosion);
    // Flat faces stay where the erosion put them (the sides that touch a neighbouring brick, the
    // top and bottom, the studs' tops): the repair's vertices on them scatter by a few hundredths
    // of a voxel, which is as far as they move; only edges are cut, by up to the bound.
    const gpu::BoundingBox before = gpu::boundingBox(repaired.blockingMesh), after = gpu::boundingBox(copy);
    EXPECT_LT((after.min - before.min).cwiseAbs().maxCoeff(), 0.1 * brick.closingVoxel);
    EXPECT_LT((after.max - before.max).cwiseAbs().maxCoeff(), 0.1 * brick.closingVoxel);
    const double volume = gpu::signedVolume(repaired.blockingMesh);
    EXPECT_LT(gpu::signedVolume(copy), volume);
    EXPECT_GT(gpu::signedVolume(copy), volume - 0.02 * volume);
}

TEST(LDrawImport, AProjectOfAnLDrawModelReopensWithItsClosedCopies)
{
    if (!volumetricRepairAvailable())
        GTEST_SKIP() << "built without OpenVDB";
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bricks.mpd"));
    test::writeLDraw(path, QStringLiteral("0 FILE main.ldr\n0 !LDRAW_ORG Model\n") +
                               ldrawReference(4, {0, 0, 0}, I, QStringLiteral("brick2x2.dat")) +
                               ldrawReference(1, {40, 0, 0}, I, QStringLiteral("cube.dat")) +
                               QStringLiteral("0 NOFILE\n") + test::ldrawBrick2x2() + cubePart() + ldrawBoxPrimitive() +
                               test::ldrawStudPrimitive());
    ProjectData data;
    data.assembly = importAssembly(path);
    data.modelRevision = newRevision();
    ASSERT_EQ(data.assembly.geometries.size(), 2u);
    EXPECT_GT(data.assembly.geometries[0].closingErosion, 0);
    EXPECT_TRUE(data.assembly.geometries[1].blockingMesh.triangles.empty()) << "the cube is closed already";
    const QString projectPath = dir.filePath(QStringLiteral("bricks.unbolt"));
    writeProjectFile(projectPath, data);
    const ProjectData read = readProjectFile(projectPath);
    EXPECT_TRUE(sameAssembly(read.assembly, data.assembly));
    EXPECT_EQ(read.assembly.geometries[0].blockingMesh.vertices, data.assembly.geometries[0].blockingMesh.vertices);
    EXPECT_EQ(read.assembly.geometries[0].closingErosion, data.assembly.geometries[0].closingErosion);
    EXPECT_DOUBLE_EQ(read.assembly.importErosion, data.assembly.importErosion);
}

TEST(LDrawImport, ASubModelThatContainsItselfIsCutOffWithAWarning)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("loop.mpd"));
    test::writeLDraw(path,
                     QStringLiteral("0 FILE a.ldr\n") + ldrawReference(4, {0, 0, 0}, I, QStringLiteral("cube.dat")) +
                         ldrawReference(4, {0, -10, 0}, I, QStringLiteral("b.ldr")) +
                         QStringLiteral("0 NOFILE\n0 FILE b.ldr\n") +
                         ldrawReference(4, {0, -10, 0}, I, QStringLiteral("cube.dat")) +
                         ldrawReference(4, {0, -10, 0}, I, QStringLiteral("a.ldr")) +
                         QStringLiteral("1 4 0 0 0 1 0 0 0 1 0 0 0\n0 NOFILE\n") + cubePart() + ldrawBoxPrimitive());
    const Assembly assembly = importAssembly(path);
    EXPECT_EQ(assembly.parts.size(), 2u);
    EXPECT_TRUE(assembly.warnings.join(QLatin1Char('\n')).contains(QStringLiteral("a.ldr")));
    for (const Part& part : assembly.parts)
        EXPECT_EQ(part.officialStep, -1) << "a model without 0 STEP has no official order";
}

TEST(LDrawImport, OfficialOrderAgreementCountsPairsFromDifferentSteps)
{
    Assembly assembly;
    assembly.parts.resize(4);
    const std::vector<int> official{0, 0, 1, 2};
    for (std::size_t p = 0; p < 4; ++p)
        assembly.parts[p].officialStep = official[p];
    PlanResult plan;
    // Disassembly: 3, then {2, 1}; 0 stays. Assembly: 0, {1, 2}, 3.
    plan.steps.resize(2);
    plan.steps[0].parts = {3};
    plan.steps[1].parts = {1, 2};
    plan.remaining = {0};
    const std::optional<OfficialOrderAgreement> o = compareWithOfficialOrder(assembly, plan);
    ASSERT_TRUE(o);
    EXPECT_EQ(o->parts, 4u);
    EXPECT_EQ(o->steps, 3u);
    // Pairs from different steps: (0,2) agree, (0,3) agree, (1,2) tied, (1,3) agree, (2,3) agree.
    EXPECT_EQ(o->agreeing, 4u);
    EXPECT_EQ(o->tied, 1u);
    EXPECT_EQ(o->disagreeing, 0u);
    EXPECT_DOUBLE_EQ(o->agreement(), 1.0);
    // Read backwards it disagrees everywhere it orders.
    std::swap(plan.steps[0].parts, plan.steps[1].parts);
    plan.steps[1].parts = {0};
    plan.steps.push_back({});
    plan.steps[2].parts = {3};
    plan.remaining.clear();
    // Disassembly: {1,2}, 0, 3 → assembly 3, 0, {1,2}.
    const std::optional<OfficialOrderAgreement> reversed = compareWithOfficialOrder(assembly, plan);
    // (0,2) agrees, (1,2) is tied, (0,3), (1,3) and (2,3) disagree.
    EXPECT_EQ(reversed->agreeing, 1u);
    EXPECT_EQ(reversed->tied, 1u);
    EXPECT_EQ(reversed->disagreeing, 3u);
    EXPECT_FALSE(compareWithOfficialOrder(Assembly(), plan));
}

}  // namespace
}  // namespace unbolt::model
