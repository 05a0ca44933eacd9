// Corruption test, built with AddressSanitizer (a target of its own, tests/model): a saved
// project truncated at many offsets and with random bytes flipped either opens with equal data
// or fails with a clear ProjectFileError; nothing else escapes and nothing reads out of bounds.
#include "project_fixtures.h"

#include "unbolt/model/project_file.h"

#include <QCoreApplication>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <random>

namespace unbolt::model {
namespace {

// Opens the damaged bytes; true when they read back as the original project.
bool opensEqual(const QString& path, const QByteArray& bytes, const ProjectData& original, int& failures)
{
    test::writeBytes(path, bytes);
    try {
        const ProjectData read = readProjectFile(path);
        EXPECT_TRUE(sameProject(original, read)) << "damage went unnoticed";
        return true;
    } catch (const ProjectFileError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find(path.toStdString()), std::string::npos) << message;  // names the file
        EXPECT_GT(message.size(), std::size_t(path.size()) + 10) << message;        // and the problem
        ++failures;
        return false;
    }
}

TEST(ProjectFileCorruption, TruncatedFilesFailCleanly)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("good.unbolt"));
    const ProjectData original = test::richContainer();
    writeProjectFile(path, original);
    const QByteArray bytes = test::fileBytes(path);
    int failures = 0;
    const QString damaged = dir.filePath(QStringLiteral("truncated.unbolt"));
    // Every page boundary, and offsets inside pages.
    for (qsizetype cut = 0; cut < bytes.size(); cut += cut < 8192 ? 97 : 1499)
        opensEqual(damaged, bytes.left(cut), original, failures);
    EXPECT_GT(failures, 40);
    EXPECT_TRUE(sameProject(original, readProjectFile(path)));
}

TEST(ProjectFileCorruption, FlippedBytesFailCleanlyOrReadEqual)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("good.unbolt"));
    const ProjectData original = test::richContainer();
    writeProjectFile(path, original);
    const QByteArray bytes = test::fileBytes(path);
    const QString damaged = dir.filePath(QStringLiteral("flipped.unbolt"));
    std::mt19937 random(41);
    int failures = 0;
    for (int trial = 0; trial < 300; ++trial) {
        QByteArray copy = bytes;
        const int flips = 1 + int(random() % 8);
        for (int f = 0; f < flips; ++f)
            copy[qsizetype(random() % std::uint32_t(bytes.size()))] ^= char(1 << (random() % 8));
        opensEqual(damaged, copy, original, failures);
    }
    EXPECT_GT(failures, 100);
    EXPECT_TRUE(sameProject(original, readProjectFile(path)));
}

}  // namespace
}  // namespace unbolt::model
