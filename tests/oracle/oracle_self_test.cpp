// The oracle on configurations with known answers, including one that only the edge sweeps see.
#include "oracle.h"
#include "shapes.h"

#include "unbolt/gpu/mesh_preparation.h"

#include <gtest/gtest.h>

namespace unbolt::oracle {
namespace {

OracleSolid solid(const gpu::TriangleMesh& mesh, const Eigen::Vector3d& t = Eigen::Vector3d::Zero(),
                  const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity())
{
    return OracleSolid(placeMesh(mesh, r, t));
}

TEST(Oracle, BlockAbovePlate)
{
    const OracleSolid plate = solid(shapes::box({0, 0, 0}, {4, 4, 1}));
    const OracleSolid block = solid(shapes::box({1, 1, 1.1}, {2, 2, 2}));
    EXPECT_EQ(translationCollision(block, plate, {0, 0, -1}).kind, WitnessKind::VertexOfMoving);
    EXPECT_FALSE(translationCollision(block, plate, {0, 0, 1}));
    EXPECT_FALSE(translationCollision(block, plate, Eigen::Vector3d(1, 0.3, 0).normalized()));
    // Slightly downwards: the block lands on the plate before it leaves its footprint.
    EXPECT_TRUE(translationCollision(block, plate, Eigen::Vector3d(1, 0, -0.06).normalized()));
    EXPECT_FALSE(translationCollision(block, plate, Eigen::Vector3d(1, 0, -0.03).normalized()));
    // The plate moving up meets the block through the block's vertices (case 2).
    EXPECT_EQ(translationCollision(plate, block, {0, 0, 1}).kind, WitnessKind::VertexOfStatic);
}

TEST(Oracle, CrossedBarsMeetOnlyEdgeToEdge)
{
    // Bar A along x above bar B along y: no vertex of either lies over the other's faces.
    const OracleSolid a = solid(shapes::box({-2, -0.2, 1}, {2, 0.2, 1.4}));
    const OracleSolid b = solid(shapes::box({-0.2, -2, 0}, {0.2, 2, 0.4}));
    const Eigen::Vector3d down(0, 0, -1);
    EXPECT_FALSE(movingVertexRays(a, b, down));
    EXPECT_FALSE(staticVertexRays(a, b, down));
    EXPECT_EQ(translationCollision(a, b, down).kind, WitnessKind::EdgeEdge);
    EXPECT_FALSE(translationCollision(a, b, -down));
}

TEST(Oracle, PinInAHoleIsFreeOnlyAlongTheAxis)
{
    const OracleSolid ring = solid(shapes::holedBox());
    const OracleSolid pin = solid(shapes::prism(8, 0.3, -0.5, 1.3), {0.7, 0.75, 0});
    EXPECT_FALSE(translationCollision(pin, ring, {0, 0, 1}));
    EXPECT_FALSE(translationCollision(pin, ring, {0, 0, -1}));
    EXPECT_FALSE(translationCollision(pin, ring, Eigen::Vector3d(0.01, 0, 1).normalized()));
    EXPECT_TRUE(translationCollision(pin, ring, Eigen::Vector3d(0.2, 0, 1).normalized()));
    EXPECT_TRUE(translationCollision(pin, ring, {1, 0, 0}));
    EXPECT_TRUE(translationCollision(ring, pin, {-1, 0, 0}));
    EXPECT_TRUE(translationCollision(ring, pin, {0, 1, 0}));
}

TEST(Oracle, ShapesAreClosedAndOutward)
{
    for (const gpu::TriangleMesh& mesh :
         {shapes::lBlock(), shapes::holedBox(), shapes::slotBlock(), shapes::box({0, 0, 0}, {1, 2, 3}),
          shapes::prism(7, 1, 0, 1), shapes::tube(9, 1, 0.5, 0, 1)}) {
        EXPECT_TRUE(gpu::isClosedManifold(mesh));
        EXPECT_GT(gpu::signedVolume(mesh), 0);
    }
}

}  // namespace
}  // namespace unbolt::oracle
