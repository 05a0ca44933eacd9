// Principal frames: ordered by extent, right-handed, snapped for symmetric parts, rigid-covariant.
#include "test_meshes.h"

#include "unbolt/gpu/principal_frame.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace unbolt::gpu {
namespace {

TriangleMesh transformed(TriangleMesh mesh, const Eigen::Matrix3d& r, const Eigen::Vector3d& t)
{
    for (Eigen::Vector3d& v : mesh.vertices)
        v = r * v + t;
    return mesh;
}

TEST(PrincipalFrame, BoxAxesFollowItsExtents)
{
    const PrincipalFrame frame = principalFrame(test::box({0, 0, 0}, {1, 3, 2}));
    EXPECT_TRUE(frame.centroid.isApprox(Eigen::Vector3d(0.5, 1.5, 1.0), 1e-12));
    EXPECT_NEAR(std::abs(frame.axes.col(0).y()), 1.0, 1e-9);
    EXPECT_NEAR(std::abs(frame.axes.col(1).z()), 1.0, 1e-9);
    EXPECT_NEAR(std::abs(frame.axes.col(2).x()), 1.0, 1e-9);
    EXPECT_NEAR(frame.axes.determinant(), 1.0, 1e-12);
    EXPECT_NEAR(frame.extent()[0], 3.0, 1e-12);
    EXPECT_NEAR(frame.extent()[2], 1.0, 1e-12);
    EXPECT_NEAR(frame.area, 2 * (3 + 2 + 6), 1e-12);
}

TEST(PrincipalFrame, CylinderAxisIsFirstAndTheTiedPlaneSnapsToLocalAxes)
{
    const PrincipalFrame frame = principalFrame(test::cylinder(0.2, 0, 3, 32));
    EXPECT_NEAR(std::abs(frame.axes.col(0).z()), 1.0, 1e-9);
    // The two equal variances across the axis snap to local x and y.
    EXPECT_NEAR(std::abs(frame.axes.col(1).x()) + std::abs(frame.axes.col(1).y()), 1.0, 1e-9);
    EXPECT_NEAR(frame.axes.col(1).cwiseAbs().maxCoeff(), 1.0, 1e-9);
    EXPECT_NEAR(frame.axes.determinant(), 1.0, 1e-12);
}

TEST(PrincipalFrame, CubeGetsTheLocalAxes)
{
    const PrincipalFrame frame = principalFrame(test::box({-1, -1, -1}, {1, 1, 1}));
    EXPECT_TRUE(frame.axes.cwiseAbs().isApprox(Eigen::Matrix3d::Identity(), 1e-9));
    EXPECT_NEAR(frame.axes.determinant(), 1.0, 1e-12);
}

TEST(PrincipalFrame, DistinctAxesMoveWithTheGeometry)
{
    // An L-shaped pair of boxes has three distinct variances and a skew on each axis.
    TriangleMesh shape = test::box({0, 0, 0}, {4, 1, 0.5});
    const TriangleMesh arm = test::box({0, 1, 0}, {1, 2.5, 0.5});
    const std::uint32_t base = std::uint32_t(shape.vertices.size());
    shape.vertices.insert(shape.vertices.end(), arm.vertices.begin(), arm.vertices.end());
    for (Triangle t : arm.triangles)
        shape.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    const PrincipalFrame reference = principalFrame(shape);

    std::mt19937 random(11);
    std::uniform_real_distribution<double> uniform(-1, 1);
    for (int trial = 0; trial < 10; ++trial) {
        const Eigen::Matrix3d r =
            Eigen::Quaterniond(
                Eigen::Vector4d(uniform(random), uniform(random), uniform(random), uniform(random)).normalized())
                .toRotationMatrix();
        const Eigen::Vector3d t(uniform(random) * 10, uniform(random) * 10, uniform(random) * 10);
        const PrincipalFrame moved = principalFrame(transformed(shape, r, t));
        EXPECT_TRUE(moved.centroid.isApprox(r * reference.centroid + t, 1e-9));
        EXPECT_TRUE(moved.axes.isApprox(r * reference.axes, 1e-6)) << trial;
        EXPECT_TRUE(moved.extent().isApprox(reference.extent(), 1e-9));
    }
}

TEST(PrincipalFrame, DirectionsFollowTheCliConvention)
{
    const PrincipalFrame frame = principalFrame(test::box({0, 0, 0}, {1, 3, 2}));
    EXPECT_TRUE(frame.direction(0).isApprox(frame.axes.col(0)));
    EXPECT_TRUE(frame.direction(1).isApprox(-frame.axes.col(0)));
    EXPECT_TRUE(frame.direction(5).isApprox(-frame.axes.col(2)));
}

}  // namespace
}  // namespace unbolt::gpu
