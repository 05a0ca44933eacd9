// unbolt-cli info on STEP and BREP files: the structure in JSON, --deflection and its errors.
#include "cad_test_files.h"
#include "cli_process.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace {

using unbolt::test::cli;
using unbolt::test::CliRun;

TEST(CadCli, InfoReportsTheStepStructure)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bench.step"));
    unbolt::model::test::writeBench(path);
    const CliRun run = cli({QStringLiteral("info"), path, QStringLiteral("--json")});
    ASSERT_EQ(run.status, 0) << run.err.toStdString();
    const QJsonObject info = QJsonDocument::fromJson(run.out.toUtf8()).object();  // nothing else on stdout
    EXPECT_EQ(info[QStringLiteral("format")].toString(), QStringLiteral("step"));
    EXPECT_EQ(info[QStringLiteral("units")].toString(), QStringLiteral("mm"));
    EXPECT_EQ(info[QStringLiteral("parts")].toInt(), 7);
    EXPECT_EQ(info[QStringLiteral("unique_geometries")].toInt(), 3);
    EXPECT_EQ(info[QStringLiteral("file_instances")].toInt(), 4);
    EXPECT_EQ(info[QStringLiteral("closed_parts")].toInt(), 7);
}

TEST(CadCli, DeflectionChangesTheTessellation)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("cylinder.brep"));
    unbolt::model::test::writeBrepCylinder(path, 10, 20);
    const auto triangles = [&](const QStringList& options) {
        const CliRun run = cli(QStringList{QStringLiteral("info"), path, QStringLiteral("--json")} + options);
        EXPECT_EQ(run.status, 0) << run.err.toStdString();
        return QJsonDocument::fromJson(run.out.toUtf8()).object()[QStringLiteral("placed_triangles")].toInt();
    };
    const QString loose = QStringLiteral("--angular-deflection");
    const int coarse = triangles({QStringLiteral("--deflection"), QStringLiteral("1"), loose, QStringLiteral("60")});
    const int fine = triangles({QStringLiteral("--deflection"), QStringLiteral("0.01"), loose, QStringLiteral("60")});
    const int relative =
        triangles({QStringLiteral("--deflection"), QStringLiteral("0.01%"), loose, QStringLiteral("60")});
    EXPECT_GT(fine, 4 * coarse);
    EXPECT_GT(relative, coarse);

    for (const QString& bad :
         {QStringLiteral("0"), QStringLiteral("-1"), QStringLiteral("abc"), QStringLiteral("150%")}) {
        const CliRun run = cli({QStringLiteral("info"), path, QStringLiteral("--deflection"), bad});
        EXPECT_EQ(run.status, 2) << bad.toStdString();
        EXPECT_TRUE(run.err.contains(QStringLiteral("--deflection"))) << run.err.toStdString();
    }
}

}  // namespace
