// glTF output: a written assembly imports back with the same parts, instancing and placement;
// an animated one (the sequence as translation and scale channels) imports back with one
// animation whose channels move the stepped parts along their paths.
#include "test_files.h"
#include "test_meshes.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/gltf_writer.h"

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <set>
#include <string>

namespace unbolt::model {
namespace {

Assembly sampleAssembly()
{
    Assembly assembly;
    for (const gpu::TriangleMesh& mesh : {test::lShape(), gpu::test::cylinder(0.25, 0, 1, 12)}) {
        Geometry geometry;
        geometry.name = QStringLiteral("geometry");
        gpu::PreparedMesh prepared = gpu::prepareMesh(mesh);
        geometry.mesh = prepared.mesh;
        geometry.preparation = prepared.report;
        assembly.geometries.push_back(geometry);
    }
    for (int i = 0; i < 5; ++i) {
        Part part;
        part.name = QStringLiteral("part.%1").arg(i);
        part.nodePath = i < 3 ? part.name : QStringLiteral("group/sub/") + part.name;
        part.geometry = i % 2;
        part.transform.rotation = Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
        part.transform.translation = Eigen::Vector3d(i, 2.0 * i, -i);
        part.colour = {0.1f * float(i), 0.5f, 0.2f, 1.0f};
        assembly.parts.push_back(part);
    }
    return assembly;
}

TEST(GltfWriter, RoundTripKeepsPartsInstancingAndPlacement)
{
    const Assembly original = sampleAssembly();
    QTemporaryDir dir;
    for (const char* name : {"round.glb", "round.gltf"}) {
        const QString path = dir.filePath(QLatin1String(name));
        writeGltf(original, path);
        const Assembly back = importAssembly(path);
        ASSERT_EQ(back.parts.size(), original.parts.size()) << name;
        EXPECT_EQ(back.geometries.size(), 2u) << name;
        for (std::size_t p = 0; p < original.parts.size(); ++p) {
            EXPECT_EQ(back.parts[p].name, original.parts[p].name);
            EXPECT_EQ(back.parts[p].nodePath, original.parts[p].nodePath);
            const gpu::BoundingBox a = worldBoundingBox(original, original.parts[p]);
            const gpu::BoundingBox b = worldBoundingBox(back, back.parts[p]);
            EXPECT_TRUE(a.min.isApprox(b.min, 1e-5)) << p;
            EXPECT_TRUE(a.max.isApprox(b.max, 1e-5)) << p;
            EXPECT_NEAR(back.parts[p].colour[0], original.parts[p].colour[0], 1e-6);
        }
    }
}

// Part 4 leaves upward, then part 3 sideways, two straight steps.
PlanResult samplePlan()
{
    PlanResult plan;
    for (auto [part, direction] : {std::pair{4u, Eigen::Vector3d::UnitY()}, std::pair{3u, Eigen::Vector3d::UnitX()}}) {
        PlanStep step;
        step.parts = {part};
        step.motion = translationMotion(MotionSource::WorldAxis, 0, direction);
        plan.steps.push_back(step);
    }
    plan.remaining = {0, 1, 2};
    return plan;
}

const aiNodeAnim* channelOf(const aiAnimation& animation, const std::string& node)
{
    for (unsigned c = 0; c < animation.mNumChannels; ++c)
        if (node == animation.mChannels[c]->mNodeName.C_Str())
            return animation.mChannels[c];
    return nullptr;
}

TEST(GltfWriter, AnimatedSequenceImportsWithOneChannelPerSteppedPart)
{
    const Assembly assembly = sampleAssembly();
    const PlanResult plan = samplePlan();
    QTemporaryDir dir;
    for (const PresentationOrder order : {PresentationOrder::Disassembly, PresentationOrder::Assembly}) {
        const StepPresentation presentation(assembly, plan, order);
        const QString path = dir.filePath(QStringLiteral("animated.glb"));
        writeAnimatedGltf(assembly, presentation, path, {1.0, 0.5});
        // Still the same parts and instancing.
        const Assembly back = importAssembly(path);
        ASSERT_EQ(back.parts.size(), assembly.parts.size());
        EXPECT_EQ(back.geometries.size(), 2u);

        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path.toStdString(), 0);
        ASSERT_TRUE(scene) << importer.GetErrorString();
        ASSERT_EQ(scene->mNumAnimations, 1u);
        const aiAnimation& animation = *scene->mAnimations[0];
        // The two stepped parts move; the rest stays at rest, unanimated.
        EXPECT_EQ(animation.mNumChannels, 2u);
        std::set<std::string> animated;
        for (unsigned c = 0; c < animation.mNumChannels; ++c)
            animated.insert(animation.mChannels[c]->mNodeName.C_Str());
        EXPECT_EQ(animated, (std::set<std::string>{"part.3", "part.4"}));

        // Part 4's step is the first taken apart: at rest until its step starts, at the separated
        // pose when it ends.
        const std::size_t first = order == PresentationOrder::Disassembly ? 0 : 1;
        const PresentedStep& step4 = presentation.step(*presentation.stepMoving(4));
        const aiNodeAnim* part4 = channelOf(animation, "part.4");
        ASSERT_TRUE(part4);
        ASSERT_GE(part4->mNumPositionKeys, 4u);
        const Eigen::Vector3d base = assembly.parts[4].transform.translation;
        const auto position = [&](unsigned key) {
            const aiVector3D& v = part4->mPositionKeys[key].mValue;
            return Eigen::Vector3d(v.x, v.y, v.z);
        };
        const unsigned lastKey = part4->mNumPositionKeys - 1;
        const Eigen::Vector3d separated = base + step4.separated;
        if (order == PresentationOrder::Disassembly) {
            EXPECT_TRUE(position(0).isApprox(base, 1e-5));
            EXPECT_TRUE(position(lastKey).isApprox(separated, 1e-5));
        } else {
            EXPECT_TRUE(position(0).isApprox(separated, 1e-5));
            EXPECT_TRUE(position(lastKey).isApprox(base, 1e-5));
        }
        EXPECT_GT(step4.separated.y(), 0.0);
        // Key times run through the steps at the timing given: 1 s of motion, 0.5 s of pause.
        const double ticks = animation.mTicksPerSecond > 0 ? animation.mTicksPerSecond : 1.0;
        EXPECT_NEAR(animation.mDuration / ticks, 2.5, 1e-3);
        // Removed parts leave the picture (scale 0) and assembled ones enter it.
        ASSERT_GE(part4->mNumScalingKeys, 2u);
        const float firstScale = part4->mScalingKeys[0].mValue.x;
        const float lastScale = part4->mScalingKeys[part4->mNumScalingKeys - 1].mValue.x;
        EXPECT_EQ(firstScale, first == 0 ? 1.0f : 0.0f);
        EXPECT_EQ(lastScale, first == 0 ? 0.0f : 1.0f);
    }
}

TEST(GltfWriter, RefusesOtherSuffixesAndUnwritablePaths)
{
    EXPECT_THROW(writeGltf(sampleAssembly(), QStringLiteral("/tmp/x.obj")), ExportError);
    EXPECT_THROW(writeGltf(sampleAssembly(), QStringLiteral("/nonexistent/dir/x.glb")), ExportError);
}

}  // namespace
}  // namespace unbolt::model
