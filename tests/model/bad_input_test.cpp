// Bad input: missing, unsupported, corrupt, truncated, empty, NaN, zero-area, dangling, huge.
#include "test_files.h"
#include "test_meshes.h"

#include "unbolt/model/assembly_import.h"

#include <QFile>
#include <QJsonDocument>
#include <gtest/gtest.h>

#include <random>

namespace unbolt::model {
namespace {

using test::importFailure;

void writeBytes(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(bytes);
}

QString goodGltf(QTemporaryDir& dir)
{
    test::GltfBuilder gltf;
    const int cube = gltf.addMesh(gpu::test::box({0, 0, 0}, {1, 1, 1}));
    gltf.addNode(QStringLiteral("a"), cube);
    gltf.addNode(QStringLiteral("b"), cube, -1, {{QStringLiteral("translation"), QJsonArray{2, 0, 0}}});
    const QString path = dir.filePath(QStringLiteral("good.gltf"));
    gltf.write(path);
    return path;
}

TEST(BadInput, MissingFile)
{
    EXPECT_NE(importFailure(QStringLiteral("/nonexistent/model.glb")).find("no such file"), std::string::npos);
}

TEST(BadInput, UnsupportedSuffix)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("model.xyz"));
    writeBytes(path, "hello");
    EXPECT_NE(importFailure(path).find("unsupported format"), std::string::npos);
}

TEST(BadInput, StepWithoutOpenCascadeSaysWhy)
{
    if (cadImportAvailable())
        GTEST_SKIP() << "built with Open CASCADE: tests/cad covers STEP, IGES and BREP";
    QTemporaryDir dir;
    for (const char* name : {"part.step", "part.STP", "part.igs", "part.brep"}) {
        const QString path = dir.filePath(QString::fromLatin1(name));
        writeBytes(path, "ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\nENDSEC;\nEND-ISO-10303-21;\n");
        const std::string failure = importFailure(path);
        EXPECT_NE(failure.find("Open CASCADE"), std::string::npos) << failure;
        EXPECT_EQ(failure.find("unsupported format"), std::string::npos) << failure;
    }
    EXPECT_FALSE(importableSuffixes().contains(QStringLiteral("step")));
}

TEST(BadInput, DirectoryInsteadOfFile)
{
    QTemporaryDir dir;
    QDir(dir.path()).mkdir(QStringLiteral("folder.glb"));
    EXPECT_NE(importFailure(dir.filePath(QStringLiteral("folder.glb"))).find("not a readable file"), std::string::npos);
}

TEST(BadInput, GarbageAndTruncatedFilesFailCleanly)
{
    QTemporaryDir dir;
    const QString good = goodGltf(dir);
    QFile file(good);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    file.close();
    // Every truncation either imports or throws ImportError; nothing else escapes.
    for (int cut : {0, 1, 10, 50, int(bytes.size() / 3), int(bytes.size() / 2), int(bytes.size()) - 20}) {
        const QString path = dir.filePath(QStringLiteral("cut%1.gltf").arg(cut));
        writeBytes(path, bytes.left(cut));
        EXPECT_NO_THROW({
            try {
                importAssembly(path);
            } catch (const ImportError&) {
            }
        }) << cut;
    }
    std::mt19937 random(3);
    QByteArray noise(4096, '\0');
    for (char& c : noise)
        c = char(random());
    for (const char* suffix : {"glb", "obj", "stl", "ply", "fbx", "3ds", "dae", "3mf", "ldr", "mpd", "dat"}) {
        const QString path = dir.filePath(QStringLiteral("noise.") + QLatin1String(suffix));
        writeBytes(path, noise);
        EXPECT_NO_THROW({
            try {
                importAssembly(path);
            } catch (const ImportError&) {
            }
        }) << suffix;
    }
}

TEST(BadInput, EmptySceneIsAClearError)
{
    QTemporaryDir dir;
    test::GltfBuilder gltf;
    gltf.addNode(QStringLiteral("empty"), -1);
    const QString path = dir.filePath(QStringLiteral("empty.gltf"));
    gltf.write(path);
    const std::string failure = importFailure(path);
    EXPECT_FALSE(failure.empty());
}

TEST(BadInput, NanAndZeroAreaPartsAreDroppedTheRestImported)
{
    QTemporaryDir dir;
    test::GltfBuilder gltf;
    gpu::TriangleMesh nanBox = gpu::test::box({0, 0, 0}, {1, 1, 1});
    nanBox.vertices[3].x() = std::numeric_limits<double>::quiet_NaN();
    gpu::TriangleMesh flat = gpu::test::box({0, 0, 0}, {1, 1, 0});  // zero thickness: zero volume
    gpu::TriangleMesh needle;
    needle.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    needle.triangles = {{0, 1, 2}};
    gltf.addNode(QStringLiteral("good"), gltf.addMesh(gpu::test::box({0, 0, 0}, {1, 1, 1})));
    gltf.addNode(QStringLiteral("nan"), gltf.addMesh(nanBox));
    gltf.addNode(QStringLiteral("needle"), gltf.addMesh(needle));
    gltf.addNode(QStringLiteral("scaled.to.nothing"), gltf.addMesh(gpu::test::box({0, 0, 0}, {1, 1, 1})), -1,
                 {{QStringLiteral("scale"), QJsonArray{0, 0, 0}}});
    gltf.addNode(QStringLiteral("flat"), gltf.addMesh(flat));
    const QString path = dir.filePath(QStringLiteral("mixed.gltf"));
    gltf.write(path);

    const Assembly assembly = importAssembly(path);
    ASSERT_EQ(assembly.parts.size(), 2u);
    EXPECT_EQ(assembly.parts[0].name, QStringLiteral("good"));
    EXPECT_EQ(assembly.parts[1].name, QStringLiteral("flat"));  // a sheet is kept, flagged open
    EXPECT_FALSE(assembly.geometries[std::size_t(assembly.parts[1].geometry)].preparation.closed);
    ASSERT_EQ(assembly.dropped.size(), 3u);
    EXPECT_EQ(assembly.dropped[0].nodePath, QStringLiteral("nan"));
    EXPECT_TRUE(assembly.dropped[0].reason.contains(QStringLiteral("NaN")));
    EXPECT_EQ(assembly.dropped[1].nodePath, QStringLiteral("needle"));
    EXPECT_EQ(assembly.dropped[2].nodePath, QStringLiteral("scaled.to.nothing"));
}

TEST(BadInput, OnlyBadPartsIsAClearError)
{
    QTemporaryDir dir;
    test::GltfBuilder gltf;
    gpu::TriangleMesh nanBox = gpu::test::box({0, 0, 0}, {1, 1, 1});
    nanBox.vertices[0].y() = std::numeric_limits<double>::infinity();
    gltf.addNode(QStringLiteral("bad"), gltf.addMesh(nanBox));
    const QString path = dir.filePath(QStringLiteral("bad.gltf"));
    gltf.write(path);
    const std::string failure = importFailure(path);
    EXPECT_NE(failure.find("no part could be imported"), std::string::npos) << failure;
}

TEST(BadInput, DanglingReferencesFailCleanly)
{
    QTemporaryDir dir;
    const QString good = goodGltf(dir);
    QFile file(good);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    QJsonObject document = QJsonDocument::fromJson(file.readAll()).object();
    QJsonArray nodes = document[QStringLiteral("nodes")].toArray();
    QJsonObject node = nodes[1].toObject();
    node[QStringLiteral("mesh")] = 7;  // there is one mesh
    nodes[1] = node;
    QJsonObject extra{{QStringLiteral("name"), QStringLiteral("loop")}, {QStringLiteral("children"), QJsonArray{0, 2}}};
    nodes.append(extra);  // a node that is its own child
    document[QStringLiteral("nodes")] = nodes;
    const QString path = dir.filePath(QStringLiteral("dangling.gltf"));
    writeBytes(path, QJsonDocument(document).toJson());
    EXPECT_NO_THROW({
        try {
            const Assembly assembly = importAssembly(path);
            EXPECT_GE(assembly.parts.size(), 1u);
        } catch (const ImportError& error) {
            EXPECT_GT(std::strlen(error.what()), 0u);
        }
    });
}

TEST(BadInput, TriangleLimitRefusesHugeFiles)
{
    QTemporaryDir dir;
    const QString path = goodGltf(dir);
    ImportOptions options;
    options.maximumTriangles = 11;
    EXPECT_NE(importFailure(path, options).find("exceed the import limit"), std::string::npos);
}

TEST(BadInput, ProgressCanCancel)
{
    QTemporaryDir dir;
    const QString path = goodGltf(dir);
    ImportOptions options;
    options.progress = [](double) { return false; };
    EXPECT_NE(importFailure(path, options).find("cancelled"), std::string::npos);
}

}  // namespace
}  // namespace unbolt::model
