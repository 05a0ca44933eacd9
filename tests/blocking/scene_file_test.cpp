// The benchmarks' scene files: what the GPU machine needs to preprocess a model exactly as the
// full build would (geometries with the erosion they already have, parts, the contact tolerance).
#include "test_meshes.h"

#include "blocking_snapshot.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

namespace unbolt::bench {
namespace {

std::string temporaryPath(const std::string& name)
{
    return (std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()) + ".scene")).string();
}

SceneFile sceneFile()
{
    SceneFile file;
    file.scene.geometries.push_back(gpu::test::box({0, 0, 0}, {1, 2, 3}));
    file.scene.geometries.push_back(gpu::test::cylinder(0.5, 0, 2, 12));
    file.scene.alreadyEroded = {0.25, 0};
    Eigen::Matrix3d turned;
    turned << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    file.scene.parts.push_back({1, turned, Eigen::Vector3d(1, 2, 3)});
    file.scene.parts.push_back({0, Eigen::Matrix3d::Identity(), Eigen::Vector3d(-1, 0, 0.5)});
    file.contactDelta = 1.375;
    return file;
}

TEST(SceneFile, RoundTripsGeometriesTheirErosionPartsAndTheContactTolerance)
{
    const std::string path = temporaryPath("round-trip");
    const SceneFile written = sceneFile();
    writeSceneFile(path, written);
    const SceneFile read = readSceneFile(path);
    std::filesystem::remove(path);
    ASSERT_EQ(read.scene.geometries.size(), 2u);
    for (std::size_t g = 0; g < 2; ++g) {
        EXPECT_EQ(read.scene.geometries[g].vertices, written.scene.geometries[g].vertices);
        EXPECT_EQ(read.scene.geometries[g].triangles, written.scene.geometries[g].triangles);
    }
    EXPECT_EQ(read.scene.alreadyEroded, written.scene.alreadyEroded);
    ASSERT_EQ(read.scene.parts.size(), 2u);
    for (std::size_t p = 0; p < 2; ++p) {
        EXPECT_EQ(read.scene.parts[p].geometry, written.scene.parts[p].geometry);
        EXPECT_EQ(read.scene.parts[p].rotation, written.scene.parts[p].rotation);
        EXPECT_EQ(read.scene.parts[p].translation, written.scene.parts[p].translation);
    }
    EXPECT_EQ(read.contactDelta, written.contactDelta);
}

TEST(SceneFile, WithoutAContactToleranceOrErodedGeometriesReadsAsNone)
{
    const std::string path = temporaryPath("defaults");
    SceneFile written = sceneFile();
    written.scene.alreadyEroded.clear();
    written.contactDelta.reset();
    writeSceneFile(path, written);
    const SceneFile read = readSceneFile(path);
    std::filesystem::remove(path);
    EXPECT_FALSE(read.contactDelta.has_value());
    EXPECT_EQ(read.scene.alreadyEroded, std::vector<double>(2, 0.0));
}

TEST(SceneFile, OlderVersionsAreRefusedWithAReason)
{
    // 01 lacks the erosion and the tolerance; 02's tolerance already holds the largest erosion.
    for (const std::string magic : {"UBSCEN01", "UBSCEN02"}) {
        const std::string path = temporaryPath("old-" + magic);
        {
            std::ofstream old(path, std::ios::binary);
            old << magic << std::string(16, '\0');
        }
        try {
            readSceneFile(path);
            ADD_FAILURE() << "an old scene file was read: " << magic;
        } catch (const std::runtime_error& error) {
            EXPECT_NE(std::string(error.what()).find("older version"), std::string::npos) << error.what();
            EXPECT_NE(std::string(error.what()).find("--write-scenes"), std::string::npos) << error.what();
        }
        std::filesystem::remove(path);
    }
}

}  // namespace
}  // namespace unbolt::bench
