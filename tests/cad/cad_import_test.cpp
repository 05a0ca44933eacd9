// STEP, IGES and BREP import through Open CASCADE on files the tests write with Open CASCADE:
// product structure, shared geometry, colours, placements, tessellation settings, threads,
// progress and cancel, and bad input (malformed, truncated, empty products, unbounded faces).
#include "cad_test_files.h"
#include "test_files.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/assembly_info.h"

#include <QFile>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <atomic>

namespace unbolt::model {
namespace {

using test::importFailure;

bool contains(const std::string& text, const char* part)
{
    return text.find(part) != std::string::npos;
}

void writeBytes(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(bytes);
}

QByteArray readBytes(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// The bench's pre-order: plate, then per bracket-assembly its bracket and two bolts.
void expectBenchStructure(const Assembly& assembly)
{
    ASSERT_EQ(assembly.parts.size(), 7u);
    EXPECT_EQ(assembly.geometries.size(), 3u);
    EXPECT_EQ(assembly.instancing.fileInstances, 4);
    EXPECT_EQ(assembly.format, QStringLiteral("step"));
    EXPECT_EQ(assembly.units, QStringLiteral("mm"));
    EXPECT_EQ(assembly.up, Eigen::Vector3d::UnitZ());
    EXPECT_EQ(assembly.parts[0].name, QStringLiteral("plate"));
    EXPECT_EQ(assembly.parts[0].nodePath, QStringLiteral("bench/plate"));
    for (int i : {1, 4})
        EXPECT_EQ(assembly.parts[std::size_t(i)].nodePath, QStringLiteral("bench/bracket-assembly/bracket"));
    for (int i : {2, 3, 5, 6})
        EXPECT_EQ(assembly.parts[std::size_t(i)].nodePath, QStringLiteral("bench/bracket-assembly/bolt"));
    // Repeated parts share one geometry; names are unique.
    EXPECT_EQ(assembly.parts[1].geometry, assembly.parts[4].geometry);
    for (int i : {3, 5, 6})
        EXPECT_EQ(assembly.parts[std::size_t(i)].geometry, assembly.parts[2].geometry);
    QStringList names;
    for (const Part& part : assembly.parts)
        names << part.name;
    names.removeDuplicates();
    EXPECT_EQ(names.size(), 7);
}

TEST(CadImport, StepAssemblyKeepsProductsInstancesColoursAndPlacements)
{
    ASSERT_TRUE(cadImportAvailable());
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bench.step"));
    test::writeBench(path);

    const Assembly assembly = importAssembly(path);
    expectBenchStructure(assembly);
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(assembly.parts[0].colour[std::size_t(c)], test::benchColour[c], 0.01f);
    EXPECT_NE(assembly.parts[1].colour, assembly.parts[0].colour);  // only the plate is coloured

    // Placements: the second sub-assembly is turned 90° about z and moved by (80, 10, 5); its
    // first bolt sits at Rz(90)·(5, 5, -10) + (80, 10, 5) = (75, 15, -5).
    const Part& bolt = assembly.parts[5];
    EXPECT_TRUE(bolt.transform.translation.isApprox(Eigen::Vector3d(75, 15, -5), 1e-9));
    EXPECT_TRUE(bolt.transform.rotation.isApprox(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).matrix(), 1e-9));
    const gpu::BoundingBox box = worldBoundingBox(assembly, bolt);
    EXPECT_NEAR(box.min.z(), -5, 1e-6);
    EXPECT_NEAR(box.max.z(), 35, 1e-6);
    EXPECT_NEAR(box.min.x(), 72, 0.05);
    EXPECT_NEAR(box.max.y(), 18, 0.05);
    const gpu::BoundingBox firstBracket = worldBoundingBox(assembly, assembly.parts[1]);
    EXPECT_TRUE(firstBracket.min.isApprox(Eigen::Vector3d(10, 20, 5), 1e-9));
    EXPECT_TRUE(firstBracket.max.isApprox(Eigen::Vector3d(30, 30, 35), 1e-9));

    // Every tessellated solid is closed.
    const AssemblyInfo info = describeAssembly(assembly);
    EXPECT_EQ(info.closedParts, 7);
    EXPECT_EQ(info.instancedParts, 6);
    EXPECT_TRUE(assembly.dropped.empty());
    EXPECT_TRUE(assembly.warnings.isEmpty()) << assembly.warnings.join(QLatin1Char('\n')).toStdString();
}

TEST(CadImport, StpSuffixReadsAsStep)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bench.STP"));
    test::writeBench(path);
    expectBenchStructure(importAssembly(path));
    EXPECT_TRUE(importableSuffixes().contains(QStringLiteral("stp")));
    EXPECT_TRUE(importableSuffixes().contains(QStringLiteral("igs")));
}

TEST(CadImport, IgesKeepsSolidsAndColours)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bench.igs"));
    test::writeBench(path);

    const Assembly assembly = importAssembly(path);
    EXPECT_EQ(assembly.format, QStringLiteral("iges"));
    EXPECT_EQ(assembly.units, QStringLiteral("mm"));
    // IGES keeps no assembly structure that XDE reads back as such, but every body arrives in
    // its place: the plate and the two brackets and four bolts.
    ASSERT_EQ(assembly.parts.size(), 7u);
    const gpu::BoundingBox all = worldBoundingBox(assembly);
    EXPECT_NEAR(all.min.z(), -5, 0.05);
    EXPECT_NEAR(all.max.z(), 35, 0.05);
    EXPECT_NEAR(all.max.x(), 100, 0.05);
    bool coloured = false;
    for (const Part& part : assembly.parts)
        coloured = coloured || std::abs(part.colour[0] - test::benchColour[0]) < 0.01f;
    EXPECT_TRUE(coloured);
}

TEST(CadImport, BrepWithSeveralSolidsGivesSeveralParts)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("blocks.brep"));
    test::writeBrepBoxes(path, {{{0, 0, 0}, {1, 2, 3}}, {{5, 0, 0}, {6, 2, 3}}, {{0, 5, 0}, {4, 6, 1}}});

    const Assembly assembly = importAssembly(path);
    EXPECT_EQ(assembly.format, QStringLiteral("brep"));
    ASSERT_EQ(assembly.parts.size(), 3u);
    EXPECT_EQ(assembly.parts[0].name, QStringLiteral("blocks solid 1"));
    EXPECT_EQ(assembly.parts[2].name, QStringLiteral("blocks solid 3"));
    // The two congruent boxes are found identical; the third is its own geometry.
    EXPECT_EQ(assembly.geometries.size(), 2u);
    EXPECT_EQ(assembly.instancing.detectedInstances, 1);
    const AssemblyInfo info = describeAssembly(assembly);
    EXPECT_EQ(info.placedTriangles, 36u);
    EXPECT_EQ(info.closedParts, 3);
    const gpu::BoundingBox second = worldBoundingBox(assembly, assembly.parts[1]);
    EXPECT_TRUE(second.min.isApprox(Eigen::Vector3d(5, 0, 0), 1e-9));
    EXPECT_TRUE(second.max.isApprox(Eigen::Vector3d(6, 2, 3), 1e-9));
}

TEST(CadImport, DeflectionBoundsTheDistanceToTheSurface)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("cylinder.brep"));
    const double radius = 10;
    test::writeBrepCylinder(path, radius, 20);

    const auto import = [&](double linear) {
        ImportOptions options;
        options.linearDeflection = linear;
        options.angularDeflection = 1.0;  // loose, so that the linear deflection decides
        return importAssembly(path, options);
    };
    const Assembly coarse = import(1.0);
    const Assembly fine = import(0.01);
    ASSERT_EQ(coarse.parts.size(), 1u);
    ASSERT_EQ(fine.parts.size(), 1u);
    EXPECT_GT(fine.geometries[0].mesh.triangles.size(), 4 * coarse.geometries[0].mesh.triangles.size());
    // Every edge midpoint on the side lies within the deflection of the surface.
    for (const auto& [assembly, deflection] : {std::pair{&coarse, 1.0}, std::pair{&fine, 0.01}}) {
        const gpu::TriangleMesh& mesh = assembly->geometries[0].mesh;
        const auto onSide = [&](const Eigen::Vector3d& x) {
            return std::abs(std::hypot(x.x(), x.y()) - radius) < 1e-6;
        };
        double worst = 0;
        for (const gpu::Triangle& t : mesh.triangles) {
            const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
            if (!onSide(a) || !onSide(b) || !onSide(c) || (a.z() == b.z() && b.z() == c.z()))
                continue;  // a cap triangle
            for (int k = 0; k < 3; ++k) {
                const Eigen::Vector3d m = 0.5 * (mesh.vertices[t[k]] + mesh.vertices[t[(k + 1) % 3]]);
                worst = std::max(worst, radius - std::hypot(m.x(), m.y()));
            }
        }
        EXPECT_GT(worst, 0.0);
        EXPECT_LE(worst, deflection * 1.05);
    }
}

TEST(CadImport, DefaultDeflectionFollowsThePartSize)
{
    QTemporaryDir dir;
    const QString small = dir.filePath(QStringLiteral("small.brep"));
    const QString large = dir.filePath(QStringLiteral("large.brep"));
    test::writeBrepCylinder(small, 1, 2);
    test::writeBrepCylinder(large, 1000, 2000);
    ImportOptions options;
    options.angularDeflection = 1.0;
    // The same shape at 1000× the size tessellates the same under the relative default.
    EXPECT_EQ(importAssembly(small, options).geometries[0].mesh.triangles.size(),
              importAssembly(large, options).geometries[0].mesh.triangles.size());
}

TEST(CadImport, ThreadCountDoesNotChangeTheResult)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bench.step"));
    test::writeBench(path);
    ImportOptions one, four;
    one.threads = 1;
    four.threads = 4;
    const Assembly a = importAssembly(path, one);
    const Assembly b = importAssembly(path, four);
    ASSERT_EQ(a.geometries.size(), b.geometries.size());
    for (std::size_t g = 0; g < a.geometries.size(); ++g) {
        EXPECT_EQ(a.geometries[g].mesh.vertices, b.geometries[g].mesh.vertices);
        EXPECT_EQ(a.geometries[g].mesh.triangles, b.geometries[g].mesh.triangles);
    }
}

TEST(CadImport, ProgressRisesToOneAndCancelStops)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bench.step"));
    test::writeBench(path);
    std::vector<double> seen;
    ImportOptions options;
    options.progress = [&](double fraction) {
        seen.push_back(fraction);
        return true;
    };
    importAssembly(path, options);
    ASSERT_GE(seen.size(), 2u);
    EXPECT_EQ(seen.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));

    // Cancelling once tessellation has started.
    std::atomic<int> calls{0};
    options.progress = [&](double fraction) {
        ++calls;
        return fraction < 0.4;
    };
    EXPECT_TRUE(contains(importFailure(path, options), "cancelled"));
    options.progress = [](double) { return false; };
    EXPECT_TRUE(contains(importFailure(path, options), "cancelled"));
}

TEST(CadImport, MalformedFilesGiveAClearMessage)
{
    QTemporaryDir dir;
    const QString step = dir.filePath(QStringLiteral("noise.step"));
    writeBytes(step, "this is not a STEP file\n\x01\x02\x03");
    const std::string stepFailure = importFailure(step);
    EXPECT_TRUE(contains(stepFailure, "cannot read the file as STEP")) << stepFailure;
    EXPECT_TRUE(contains(stepFailure, "noise.step")) << stepFailure;

    const QString iges = dir.filePath(QStringLiteral("noise.iges"));
    writeBytes(iges, "garbage\n");
    EXPECT_FALSE(importFailure(iges).empty());

    const QString brep = dir.filePath(QStringLiteral("noise.brep"));
    writeBytes(brep, "DBRep_DrawableShape\nnonsense\n");
    EXPECT_TRUE(contains(importFailure(brep), "cannot read the file as BREP")) << importFailure(brep);

    const QString empty = dir.filePath(QStringLiteral("empty.stp"));
    writeBytes(empty, "");
    EXPECT_FALSE(importFailure(empty).empty());
}

TEST(CadImport, TruncatedStepImportsWhatItHolds)
{
    QTemporaryDir dir;
    const QString whole = dir.filePath(QStringLiteral("bench.step"));
    test::writeBench(whole);
    const QByteArray bytes = readBytes(whole);
    std::size_t previous = 0;
    for (double fraction : {0.3, 0.6, 0.9, 0.99}) {
        const QString path = dir.filePath(QStringLiteral("cut-%1.step").arg(int(fraction * 100)));
        writeBytes(path, bytes.left(qsizetype(fraction * double(bytes.size()))));
        try {
            const Assembly assembly = importAssembly(path);
            EXPECT_TRUE(assembly.warnings.join(QLatin1Char(' ')).contains(QStringLiteral("truncated")));
            EXPECT_LE(assembly.parts.size(), 7u);
            EXPECT_GE(assembly.parts.size(), previous);  // a longer piece holds at least as much
            previous = assembly.parts.size();
        } catch (const ImportError& error) {
            // Too little left for a part: the message still names the file.
            EXPECT_TRUE(contains(error.what(), "cut-")) << error.what();
            EXPECT_LT(fraction, 0.9) << error.what();
        }
    }
    EXPECT_GE(previous, 1u);
    const QString brep = dir.filePath(QStringLiteral("blocks.brep"));
    test::writeBrepBoxes(brep, {{{0, 0, 0}, {1, 1, 1}}, {{2, 0, 0}, {3, 1, 1}}});
    const QByteArray brepBytes = readBytes(brep);
    writeBytes(brep, brepBytes.left(brepBytes.size() / 2));
    EXPECT_TRUE(contains(importFailure(brep), "cannot read the file as BREP")) << importFailure(brep);
}

TEST(CadImport, EmptyProductIsReportedAndTheRestImported)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bench.step"));
    test::BenchOptions options;
    options.emptyProduct = true;
    test::writeBench(path, options);
    const Assembly assembly = importAssembly(path);
    EXPECT_EQ(assembly.parts.size(), 7u);
    ASSERT_EQ(assembly.dropped.size(), 1u);
    EXPECT_TRUE(assembly.dropped[0].nodePath.endsWith(QStringLiteral("nothing")))
        << assembly.dropped[0].nodePath.toStdString();
    EXPECT_TRUE(assembly.dropped[0].reason.contains(QStringLiteral("empty product")))
        << assembly.dropped[0].reason.toStdString();
}

TEST(CadImport, ShapeThatCannotBeTessellatedIsDroppedWithAReason)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("unbounded.brep"));
    test::writeBrepBoxes(path, {{{0, 0, 0}, {1, 1, 1}}}, true);
    const Assembly assembly = importAssembly(path);
    ASSERT_EQ(assembly.parts.size(), 1u);
    EXPECT_EQ(assembly.parts[0].name, QStringLiteral("unbounded solid 1"));
    ASSERT_EQ(assembly.dropped.size(), 1u);
    EXPECT_EQ(assembly.dropped[0].nodePath, QStringLiteral("unbounded surfaces"));
    EXPECT_TRUE(assembly.dropped[0].reason.contains(QStringLiteral("unbounded")))
        << assembly.dropped[0].reason.toStdString();
}

TEST(CadImport, InfoReportsTheStructure)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bench.step"));
    test::writeBench(path);
    const AssemblyInfo info = describeAssembly(importAssembly(path));
    EXPECT_EQ(info.parts, 7);
    EXPECT_EQ(info.geometries, 3);
    EXPECT_EQ(info.instancing.fileInstances, 4);
    EXPECT_TRUE(toText(info).contains(QStringLiteral("4 from the file's instancing")));
}

}  // namespace
}  // namespace unbolt::model
