// The .unbolt project file: save → reopen returns the same assembly and blocking data;
// damaged, truncated or newer files fail with a clear message and leave the original intact.
#include "test_meshes.h"

#include "unbolt/examples/generators.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/example_assembly.h"
#include "unbolt/model/project_file.h"

#include <QFile>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <random>

namespace unbolt::model {
namespace {

ProjectContents preprocessedContainer()
{
    ProjectContents contents;
    contents.assembly = assemblyFromExample(examples::generate("container"));
    gpu::BlockingSettings settings;
    settings.broadResolution = 11;
    settings.backend = gpu::BackendRequest::Cpu;
    contents.blocking = blockingData(gpu::preprocess(blockingScene(contents.assembly), settings));
    return contents;
}

void expectEqual(const ProjectContents& a, const ProjectContents& b)
{
    ASSERT_EQ(a.assembly.parts.size(), b.assembly.parts.size());
    ASSERT_EQ(a.assembly.geometries.size(), b.assembly.geometries.size());
    for (std::size_t p = 0; p < a.assembly.parts.size(); ++p) {
        EXPECT_EQ(a.assembly.parts[p].name, b.assembly.parts[p].name);
        EXPECT_EQ(a.assembly.parts[p].nodePath, b.assembly.parts[p].nodePath);
        EXPECT_EQ(a.assembly.parts[p].geometry, b.assembly.parts[p].geometry);
        EXPECT_EQ(a.assembly.parts[p].transform, b.assembly.parts[p].transform);
        EXPECT_EQ(a.assembly.parts[p].colour, b.assembly.parts[p].colour);
    }
    for (std::size_t g = 0; g < a.assembly.geometries.size(); ++g) {
        EXPECT_EQ(a.assembly.geometries[g].mesh.vertices, b.assembly.geometries[g].mesh.vertices);
        EXPECT_EQ(a.assembly.geometries[g].mesh.triangles, b.assembly.geometries[g].mesh.triangles);
    }
    EXPECT_EQ(a.assembly.units, b.assembly.units);
    EXPECT_EQ(a.assembly.up, b.assembly.up);
    ASSERT_EQ(a.blocking.has_value(), b.blocking.has_value());
    if (a.blocking) {
        EXPECT_EQ(a.blocking->store, b.blocking->store);
        EXPECT_EQ(a.blocking->epsilon, b.blocking->epsilon);
        EXPECT_EQ(a.blocking->contacts.contacts.size(), b.blocking->contacts.contacts.size());
        EXPECT_EQ(a.blocking->statistics.catalogEntries, b.blocking->statistics.catalogEntries);
        EXPECT_EQ(a.blocking->statistics.primitivesKept.total(), b.blocking->statistics.primitivesKept.total());
    }
}

TEST(ProjectFile, SaveAndReopenGiveTheSameProject)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("container.unbolt"));
    const ProjectContents original = preprocessedContainer();
    writeProjectFile(path, original);
    expectEqual(original, readProjectFile(path));
    // Saving again over the file replaces it whole.
    writeProjectFile(path, original);
    expectEqual(original, readProjectFile(path));
}

TEST(ProjectFile, TruncatedAndFlippedFilesFailCleanly)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("good.unbolt"));
    const ProjectContents original = preprocessedContainer();
    writeProjectFile(path, original);
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray bytes = file.readAll();
    file.close();
    std::mt19937 random(41);
    int failures = 0, successes = 0;
    for (int trial = 0; trial < 40; ++trial) {
        QByteArray damaged = bytes;
        if (trial % 2 == 0) {
            damaged.truncate(qsizetype(random() % std::uint32_t(bytes.size())));
        } else {
            for (int flips = 0; flips < 8; ++flips)
                damaged[qsizetype(random() % std::uint32_t(bytes.size()))] ^= char(1 << (random() % 8));
        }
        const QString damagedPath = dir.filePath(QStringLiteral("damaged%1.unbolt").arg(trial));
        QFile out(damagedPath);
        ASSERT_TRUE(out.open(QIODevice::WriteOnly));
        out.write(damaged);
        out.close();
        try {
            expectEqual(original, readProjectFile(damagedPath));
            ++successes;
        } catch (const ProjectFileError& error) {
            EXPECT_GT(std::strlen(error.what()), 10u);
            ++failures;
        }
    }
    EXPECT_GT(failures, 0);
    // The original file is untouched by all of this.
    expectEqual(original, readProjectFile(path));
}

TEST(ProjectFile, NewerSchemaVersionIsRefused)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("newer.unbolt"));
    writeProjectFile(path, preprocessedContainer());
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("bump"));
        db.setDatabaseName(path);
        ASSERT_TRUE(db.open());
        QSqlQuery(db).exec(QStringLiteral("UPDATE meta SET value = '99' WHERE key = 'schema_version'"));
        db.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("bump"));
    try {
        readProjectFile(path);
        FAIL() << "a newer schema must be refused";
    } catch (const ProjectFileError& error) {
        EXPECT_NE(std::string(error.what()).find("newer"), std::string::npos);
    }
}

TEST(ProjectFile, MissingAndForeignFiles)
{
    EXPECT_THROW(readProjectFile(QStringLiteral("/no/such/file.unbolt")), ProjectFileError);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("text.unbolt"));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("just text");
    file.close();
    EXPECT_THROW(readProjectFile(path), ProjectFileError);
}

}  // namespace
}  // namespace unbolt::model
