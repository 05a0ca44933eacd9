// unbolt-cli info and generate: output, JSON, exit status and one-line errors.
#include "test_files.h"
#include "test_meshes.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <gtest/gtest.h>

namespace {

struct CliRun {
    int status = -1;
    QString out, err;
};

CliRun cli(const QStringList& arguments)
{
    QProcess process;
    process.start(QStringLiteral(UNBOLT_CLI), arguments);
    process.waitForFinished(120000);
    return {process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
            QString::fromUtf8(process.readAllStandardError())};
}

TEST(Cli, InfoJsonDescribesAnInstancedFile)
{
    QTemporaryDir dir;
    unbolt::model::test::GltfBuilder gltf;
    const int cube = gltf.addMesh(unbolt::gpu::test::box({0, 0, 0}, {1, 1, 1}));
    gltf.addNode(QStringLiteral("a"), cube);
    gltf.addNode(QStringLiteral("b"), cube, -1, {{QStringLiteral("translation"), QJsonArray{3, 0, 0}}});
    const QString path = dir.filePath(QStringLiteral("two.gltf"));
    gltf.write(path);
    const CliRun run = cli({QStringLiteral("info"), path, QStringLiteral("--json")});
    ASSERT_EQ(run.status, 0) << run.err.toStdString();
    const QJsonObject info = QJsonDocument::fromJson(run.out.toUtf8()).object();
    EXPECT_EQ(info[QStringLiteral("parts")].toInt(), 2);
    EXPECT_EQ(info[QStringLiteral("unique_geometries")].toInt(), 1);
    EXPECT_EQ(info[QStringLiteral("placed_triangles")].toInt(), 24);
    EXPECT_EQ(info[QStringLiteral("units")].toString(), QStringLiteral("m"));
    EXPECT_EQ(info[QStringLiteral("bbox_max")].toArray()[0].toDouble(), 4.0);
    EXPECT_EQ(info[QStringLiteral("open_parts")].toInt(), 0);

    const CliRun text = cli({QStringLiteral("info"), path});
    EXPECT_EQ(text.status, 0);
    EXPECT_TRUE(text.out.contains(QStringLiteral("Parts:             2")));
}

TEST(Cli, BadInputExitsWithTwoAndOneLine)
{
    QTemporaryDir dir;
    const QString garbage = dir.filePath(QStringLiteral("broken.glb"));
    QFile file(garbage);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("glTF\x02\0\0\0garbage", 16);
    file.close();
    for (const QStringList& arguments : {QStringList{QStringLiteral("info"), QStringLiteral("/no/such/file.glb")},
                                         QStringList{QStringLiteral("info"), garbage},
                                         QStringList{QStringLiteral("info")}, QStringList{QStringLiteral("frobnicate")},
                                         QStringList{QStringLiteral("generate"), QStringLiteral("no-such-kind"),
                                                     QStringLiteral("-o"), dir.filePath(QStringLiteral("x.glb"))},
                                         QStringList{QStringLiteral("generate"), QStringLiteral("container")}}) {
        const CliRun run = cli(arguments);
        EXPECT_EQ(run.status, 2) << arguments.join(QLatin1Char(' ')).toStdString();
        EXPECT_EQ(run.err.trimmed().count(QLatin1Char('\n')), 0) << run.err.toStdString();
        EXPECT_TRUE(run.err.startsWith(QStringLiteral("unbolt-cli: "))) << run.err.toStdString();
    }
}

TEST(Cli, GenerateWritesAnImportableGlb)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("container.glb"));
    const CliRun run = cli({QStringLiteral("generate"), QStringLiteral("container"), QStringLiteral("-o"), path});
    ASSERT_EQ(run.status, 0) << run.err.toStdString();
    const CliRun info = cli({QStringLiteral("info"), path, QStringLiteral("--json")});
    ASSERT_EQ(info.status, 0) << info.err.toStdString();
    const QJsonObject object = QJsonDocument::fromJson(info.out.toUtf8()).object();
    EXPECT_GE(object[QStringLiteral("parts")].toInt(), 3);
    EXPECT_EQ(object[QStringLiteral("open_parts")].toInt(), 0);

    const CliRun list = cli({QStringLiteral("generate"), QStringLiteral("--list")});
    EXPECT_EQ(list.status, 0);
    for (const char* kind : {"container", "press", "valve", "wall", "studs", "tower", "engine", "radial", "interlock"})
        EXPECT_TRUE(list.out.contains(QLatin1String(kind))) << kind;
}

}  // namespace
