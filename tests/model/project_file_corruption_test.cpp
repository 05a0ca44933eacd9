// Corruption test, built with AddressSanitizer (a target of its own, tests/model): a saved
// project truncated at many offsets and with random bytes flipped either opens with equal data
// or fails with a clear ProjectFileError; nothing else escapes and nothing reads out of bounds.
#include "project_fixtures.h"

#include "unbolt/gpu/contact_serialization.h"
#include "unbolt/model/project_file.h"

#include <QCoreApplication>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <optional>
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

// Flips 1–8 random bits in each of `trials` copies of the file at `path` (times
// $UNBOLT_CORRUPTION_SCALE, seeded by $UNBOLT_CORRUPTION_SEED, for longer runs by hand).
int flipTrials(const QString& path, const QString& damaged, const ProjectData& original, int trials)
{
    const QByteArray bytes = test::fileBytes(path);
    trials *= std::max(1, qEnvironmentVariableIntValue("UNBOLT_CORRUPTION_SCALE"));
    std::mt19937 random(41 + std::uint32_t(qEnvironmentVariableIntValue("UNBOLT_CORRUPTION_SEED")));
    int failures = 0;
    for (int trial = 0; trial < trials; ++trial) {
        QByteArray copy = bytes;
        const int flips = 1 + int(random() % 8);
        for (int f = 0; f < flips; ++f)
            copy[qsizetype(random() % std::uint32_t(bytes.size()))] ^= char(1 << (random() % 8));
        opensEqual(damaged, copy, original, failures);
    }
    return failures;
}

TEST(ProjectFileCorruption, FlippedBytesFailCleanlyOrReadEqual)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("good.unbolt"));
    const ProjectData original = test::richContainer();
    writeProjectFile(path, original);
    EXPECT_GT(flipTrials(path, dir.filePath(QStringLiteral("flipped.unbolt")), original, 300), 100);
    EXPECT_TRUE(sameProject(original, readProjectFile(path)));
}

TEST(ProjectFileCorruption, FlippedBytesInAFileSavedInPlace)
{
    // A file that saves have updated in place has free pages and another layout.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("updated.unbolt"));
    ProjectData data = test::richContainer();
    writeProjectFile(path, data);
    data.blockingRevision = newRevision();
    data.partitions.clear();
    saveProjectFile(path, data);
    data.assembly.parts[0].name = QStringLiteral("saved again");
    saveProjectFile(path, data);
    EXPECT_GT(flipTrials(path, dir.filePath(QStringLiteral("flipped.unbolt")), data, 150), 50);
}

TEST(ProjectFileCorruption, FlippedBytesInAChunkedStore)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("chunked.unbolt"));
    const ProjectData original = test::richContainer();
    writeProjectFile(path, original, 512);
    EXPECT_GT(flipTrials(path, dir.filePath(QStringLiteral("flipped.unbolt")), original, 200), 50);
}

// The store read from pieces of five bytes (values straddle them); nullopt when refused.
std::optional<gpu::BlockingStore> storeFromPieces(std::span<const std::uint8_t> bytes)
{
    std::size_t at = 0;
    try {
        return gpu::BlockingStore::deserialize(bytes.size(), [&]() {
            const std::size_t n = std::min<std::size_t>(5, bytes.size() - at);
            at += n;
            return bytes.subspan(at - n, n);
        });
    } catch (const gpu::StoreFormatError&) {
        return std::nullopt;
    }
}

// The store and contact decoders behind the checksums, fed damaged bytes directly: each
// either decodes or throws StoreFormatError, and never reads out of bounds. The store read
// in pieces decides as it does read whole.
TEST(ProjectFileCorruption, BlockingDecodersRefuseDamagedBytes)
{
    const BlockingData& blocking = *test::preprocessedContainer().blocking;
    const std::vector<std::uint8_t> store = blocking.store.serialize(),
                                    contacts = gpu::serializeContacts(blocking.contacts);
    std::mt19937 random(5);
    int refused = 0;
    for (const std::vector<std::uint8_t>* bytes : {&store, &contacts}) {
        auto decode = [&](std::span<const std::uint8_t> damaged) {
            std::optional<gpu::BlockingStore> whole;
            try {
                if (bytes == &store)
                    whole = gpu::BlockingStore::deserialize(damaged);
                else
                    (void)gpu::deserializeContacts(damaged);
            } catch (const gpu::StoreFormatError&) {
                ++refused;
            }
            if (bytes == &store) {
                const std::optional<gpu::BlockingStore> pieced = storeFromPieces(damaged);
                ASSERT_EQ(pieced.has_value(), whole.has_value());
                if (whole) {
                    EXPECT_TRUE(*pieced == *whole);
                }
            }
        };
        for (std::size_t cut = 0; cut < bytes->size(); cut += 1 + bytes->size() / 200)
            decode(std::span(bytes->data(), cut));
        for (int trial = 0; trial < 400; ++trial) {
            std::vector<std::uint8_t> damaged = *bytes;
            for (int f = 0; f < 1 + int(random() % 4); ++f)
                damaged[random() % damaged.size()] ^= std::uint8_t(1u << (random() % 8));
            decode(damaged);
        }
    }
    EXPECT_GT(refused, 300);
}

}  // namespace
}  // namespace unbolt::model
