// Canonical-form geometry identity: rigid copies match, mirror images and near misses do not.
#include "test_files.h"
#include "test_meshes.h"

#include "unbolt/model/geometry_identity.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace unbolt::model {
namespace {

Eigen::Matrix3d randomRotation(std::mt19937& random)
{
    std::normal_distribution<double> normal;
    return Eigen::Quaterniond(
               Eigen::Vector4d(normal(random), normal(random), normal(random), normal(random)).normalized())
        .toRotationMatrix();
}

TEST(GeometryIdentity, RigidCopiesMatchWithTheirMotion)
{
    std::mt19937 random(5);
    for (const gpu::TriangleMesh& shape :
         {test::lShape(), gpu::test::cylinder(0.3, 0, 2, 16), gpu::test::box({0, 0, 0}, {1, 1, 1})}) {
        for (int trial = 0; trial < 8; ++trial) {
            const Eigen::Matrix3d r = randomRotation(random);
            const Eigen::Vector3d t(random() % 100, random() % 100, -double(random() % 100));
            // Shuffle the vertex order too: files need not list vertices alike.
            gpu::TriangleMesh copy = test::transformed(shape, r, t);
            std::vector<std::uint32_t> permutation(copy.vertices.size());
            std::iota(permutation.begin(), permutation.end(), 0u);
            std::shuffle(permutation.begin(), permutation.end(), random);
            gpu::TriangleMesh shuffled = copy;
            for (std::size_t i = 0; i < permutation.size(); ++i)
                shuffled.vertices[permutation[i]] = copy.vertices[i];
            for (gpu::Triangle& tri : shuffled.triangles)
                for (std::uint32_t& v : tri)
                    v = permutation[v];
            const auto match = matchGeometry(shape, shuffled, 1e-7);
            ASSERT_TRUE(match.has_value()) << trial;
            for (const Eigen::Vector3d& v : shape.vertices) {
                const Eigen::Vector3d image = match->apply(v);
                double best = 1e30;
                for (const Eigen::Vector3d& w : shuffled.vertices)
                    best = std::min(best, (w - image).norm());
                EXPECT_LT(best, 1e-6);
            }
            EXPECT_NEAR(match->rotation.determinant(), 1.0, 1e-9);
        }
    }
}

TEST(GeometryIdentity, MirrorImagesAndNearMissesDoNotMatch)
{
    const gpu::TriangleMesh shape = test::lShape();
    Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
    mirror(1, 1) = -1;
    gpu::TriangleMesh mirrored = test::transformed(shape, mirror, Eigen::Vector3d::Zero());
    for (gpu::Triangle& t : mirrored.triangles)
        std::swap(t[1], t[2]);
    EXPECT_FALSE(matchGeometry(shape, mirrored, 1e-7).has_value());

    gpu::TriangleMesh moved = shape;
    moved.vertices[5].x() += 1e-3;
    EXPECT_FALSE(matchGeometry(shape, moved, 1e-7).has_value());

    gpu::TriangleMesh rewired = shape;
    std::swap(rewired.triangles[0][1], rewired.triangles[1][2]);
    EXPECT_FALSE(matchGeometry(shape, rewired, 1e-7).has_value());
}

}  // namespace
}  // namespace unbolt::model
