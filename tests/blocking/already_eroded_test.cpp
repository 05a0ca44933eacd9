// Geometries a scene says are already eroded (closed copies eroded at import) are prepared as
// they are, with that erosion recorded and no attempt; snapshots and reopened projects rebuild
// every geometry exactly as preprocessing prepared it (prepareAsReported).
#include "test_meshes.h"

#include "unbolt/gpu/blocking_engine.h"

#include <gtest/gtest.h>

namespace unbolt::gpu {
namespace {

// Geometry 0 already eroded by 0.3, geometry 1 not, geometry 2 open (a box without its top).
Scene scene()
{
    Scene s;
    s.geometries.push_back(test::box({0, 0, 0}, {4, 4, 4}));
    s.geometries.push_back(test::box({0, 0, 0}, {4, 4, 4}));
    TriangleMesh open = test::box({0, 0, 0}, {4, 4, 4});
    open.triangles.pop_back();
    s.geometries.push_back(open);
    s.alreadyEroded = {0.3, 0, 0.2};
    for (std::uint32_t g = 0; g < 3; ++g)
        s.parts.push_back({g, Eigen::Matrix3d::Identity(), Eigen::Vector3d(10.0 * g, 0, 0)});
    return s;
}

constexpr double kEpsilon = 0.05;

// Geometry `g` of scene() as preprocessing at kEpsilon prepares it.
struct Eroded {
    GeometryReport report;
    PreparedGeometry prepared;
};

Eroded erode(std::uint32_t g)
{
    Eroded result;
    result.report = erodeGeometry(scene(), g, kEpsilon, {}, result.prepared);
    return result;
}

TEST(AlreadyEroded, IsTakenAsItIsWithItsErosionRecorded)
{
    const auto [report, prepared] = erode(0);
    EXPECT_EQ(report.status, ErosionStatus::Eroded);
    EXPECT_DOUBLE_EQ(report.epsilon, 0.3);
    EXPECT_TRUE(report.problem.empty());
    EXPECT_TRUE(prepared.closed);
    EXPECT_EQ(prepared.erosion.status, ErosionStatus::Eroded);
    EXPECT_DOUBLE_EQ(prepared.erosion.epsilon, 0.3);
    EXPECT_EQ(prepared.mesh.vertices, scene().geometries[0].vertices) << "not eroded a second time";
}

TEST(AlreadyEroded, OtherClosedGeometriesAreErodedByEpsilon)
{
    const auto [report, prepared] = erode(1);
    EXPECT_EQ(report.status, ErosionStatus::Eroded);
    EXPECT_DOUBLE_EQ(report.epsilon, kEpsilon);
    const BoundingBox box = boundingBox(prepared.mesh);
    EXPECT_NEAR(box.min.x(), kEpsilon, 1e-9);
    EXPECT_NEAR(box.max.z(), 4 - kEpsilon, 1e-9);
}

TEST(AlreadyEroded, AnOpenGeometryStaysOpenWhateverTheStatement)
{
    const auto [report, prepared] = erode(2);
    EXPECT_EQ(report.status, ErosionStatus::NeedsVolumetricRepair);
    EXPECT_EQ(report.epsilon, 0);
    EXPECT_FALSE(prepared.closed);
}

TEST(AlreadyEroded, PreprocessingReportsItAndReportsRebuildTheSameGeometries)
{
    const Scene s = scene();
    BlockingSettings settings = test::coarseSettings();
    settings.epsilon = kEpsilon;
    const BlockingModel model = preprocess(s, settings);
    ASSERT_EQ(model.geometryReports.size(), 3u);
    EXPECT_DOUBLE_EQ(model.geometryReports[0].epsilon, 0.3);
    EXPECT_DOUBLE_EQ(model.geometryReports[1].epsilon, kEpsilon);
    for (std::size_t g = 0; g < 3; ++g) {
        const PreparedGeometry again = prepareAsReported(s, model.geometryReports[g]);
        EXPECT_EQ(again.mesh.vertices, model.geometries[g].mesh.vertices) << "geometry " << g;
        EXPECT_EQ(again.mesh.triangles, model.geometries[g].mesh.triangles) << "geometry " << g;
        EXPECT_EQ(again.closed, model.geometries[g].closed) << "geometry " << g;
        EXPECT_EQ(again.erosion.status, model.geometries[g].erosion.status) << "geometry " << g;
        EXPECT_EQ(again.erosion.epsilon, model.geometries[g].erosion.epsilon) << "geometry " << g;
    }
}

TEST(AlreadyEroded, AFailedErosionIsRebuiltUneroded)
{
    Scene s;
    s.geometries.push_back(test::box({0, 0, 0}, {4, 4, 4}));
    s.parts.push_back({0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()});
    GeometryReport failed;
    failed.status = ErosionStatus::Failed;
    const PreparedGeometry prepared = prepareAsReported(s, failed);
    EXPECT_TRUE(prepared.closed);
    EXPECT_EQ(prepared.erosion.status, ErosionStatus::Failed);
    EXPECT_EQ(prepared.mesh.vertices, s.geometries[0].vertices);
}

}  // namespace
}  // namespace unbolt::gpu
