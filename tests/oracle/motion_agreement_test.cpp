// The exact oracle against every dense, depth and dual sample of randomized cases (issue 6):
// cone samples are straight translations, a depth is where a finite translation starts to
// collide, a dual sample is the translation to its midpoint along vα followed by the one along vβ.
#include "agreement.h"
#include "oracle.h"
#include "shapes.h"

#include "unbolt/gpu/blocking_engine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace unbolt::oracle {
namespace {

// Non-convex parts at random places and rotations with boxes kept apart (no overlaps).
gpu::Scene randomScene(std::mt19937& random, int parts)
{
    gpu::Scene scene;
    scene.geometries = {shapes::lBlock(), shapes::holedBox(), shapes::slotBlock(),
                        shapes::box({-0.5, -0.3, -0.2}, {0.5, 0.3, 0.2})};
    std::uniform_real_distribution<double> position(-1.4, 1.4);
    while (int(scene.parts.size()) < parts) {
        gpu::ScenePart part;
        part.geometry = std::uint32_t(random() % scene.geometries.size());
        part.rotation = shapes::randomRotation(random);
        part.translation = {position(random), position(random), position(random)};
        scene.parts.push_back(part);
        const gpu::BoundingBox box = gpu::worldBoundingBox(scene, scene.parts.size() - 1);
        for (std::size_t other = 0; other + 1 < scene.parts.size(); ++other) {
            const gpu::BoundingBox o = gpu::worldBoundingBox(scene, other);
            if (((box.min.array() - 0.02) <= o.max.array()).all() &&
                ((o.min.array() - 0.02) <= box.max.array()).all()) {
                scene.parts.pop_back();
                break;
            }
        }
    }
    return scene;
}

bool contains(const std::vector<std::uint32_t>& list, std::uint32_t x)
{
    return std::find(list.begin(), list.end(), x) != list.end();
}

TEST(MotionSamplesAgreeWithOracle, DenseDepthAndDualOfRandomPlacements)
{
    std::size_t compared = 0, mismatches = 0, firstLegBlocked = 0;
    for (unsigned seed : {3u, 8u}) {
        std::mt19937 random(seed);
        const gpu::Scene scene = randomScene(random, 5);
        gpu::BlockingSettings settings;
        settings.broadResolution = 0;
        settings.denseResolution = 7;
        settings.coneAngle = 0.2;  // wide cones, so their samples spread over the silhouettes
        settings.dualMidpoints = 8;
        settings.backend = gpu::BackendRequest::Cpu;
        const gpu::BlockingModel model = gpu::preprocess(scene, settings);
        const std::vector<OracleSolid> solids = placedSolids(scene, model);
        const gpu::MotionLayout& layout = model.store.motionLayout();
        for (std::uint32_t a = 0; a < scene.parts.size(); ++a) {
            const gpu::MotionQueries queries = model.store.motions(a);
            for (std::uint32_t b = 0; b < scene.parts.size(); ++b) {
                if (a == b)
                    continue;
                std::vector<char> present(scene.parts.size(), 0);
                present[a] = present[b] = 1;
                for (int axis = 0; axis < 6; ++axis) {
                    // Dense: every cone sample is a straight translation.
                    for (std::uint32_t s = 0; s < layout.cone.sampleCount(); ++s) {
                        const gpu::ConeMotion motion = queries.coneSample(axis, s);
                        const bool engine = contains(queries.coneBlockers(axis, s, present), b);
                        const bool exact =
                            bool(translationCollision(solids[a], solids[b], motion.direction.normalized()));
                        ++compared;
                        if (engine != exact) {
                            ++mismatches;
                            ADD_FAILURE() << "dense: part " << a << " vs " << b << " axis " << axis << " sample " << s
                                          << " engine " << engine << " oracle " << exact;
                        }
                    }
                    // Depth: free just before the first hit, blocked just after it.
                    const Eigen::Vector3d axisDirection = queries.axes().direction(axis).normalized();
                    const double depth = queries.primaryDepth(axis, present);
                    ++compared;
                    if (std::isinf(depth)) {
                        if (translationCollision(solids[a], solids[b], axisDirection)) {
                            ++mismatches;
                            ADD_FAILURE() << "depth: part " << a << " vs " << b << " axis " << axis
                                          << " engine free, oracle blocked";
                        }
                    } else {
                        const double margin = 1e-6 * layout.diameter;
                        const bool before = bool(
                            translationCollision(solids[a], solids[b], axisDirection, std::max(depth - margin, 0.0)));
                        const bool after =
                            bool(translationCollision(solids[a], solids[b], axisDirection, depth + margin));
                        if ((depth > margin && before) || !after) {
                            ++mismatches;
                            ADD_FAILURE() << "depth: part " << a << " vs " << b << " axis " << axis << " depth "
                                          << depth << " oracle before " << before << " after " << after;
                        }
                    }
                    // Dual: the part moved to midpoint i, then translated along vβ.
                    for (int axisB = 0; axisB < 6; ++axisB) {
                        if (axisB / 2 == axis / 2)
                            continue;
                        for (int i = 0; i < layout.dualMidpoints; ++i) {
                            const gpu::DualMotion dual = queries.dualSample(axis, axisB, i);
                            // The motion is blocked by B when its first leg (a segment up to
                            // the midpoint) or its second leg collides; the store answers for
                            // the whole motion (primary depth and secondary mask).
                            const bool engine = contains(queries.dualBlockers(axis, axisB, i, present), b);
                            bool exact =
                                bool(translationCollision(solids[a], solids[b], dual.first.normalized(), dual.length));
                            if (exact) {
                                ++firstLegBlocked;
                            } else {
                                const gpu::ScenePart& part = scene.parts[a];
                                const OracleSolid shifted(placeMesh(model.geometries[part.geometry].mesh, part.rotation,
                                                                    part.translation + dual.length * dual.first));
                                exact = bool(translationCollision(shifted, solids[b], dual.second.normalized()));
                            }
                            ++compared;
                            if (engine != exact) {
                                ++mismatches;
                                ADD_FAILURE() << "dual: part " << a << " vs " << b << " axes " << axis << "," << axisB
                                              << " midpoint " << i << " engine " << engine << " oracle " << exact
                                              << " length " << dual.length << " depth " << depth;
                            }
                        }
                    }
                }
            }
        }
    }
    RecordProperty("compared", int(compared));
    RecordProperty("dual_first_leg_blocked", int(firstLegBlocked));
    EXPECT_EQ(mismatches, 0u) << "of " << compared;
    EXPECT_GT(compared, 1000u);
    EXPECT_GT(firstLegBlocked, 0u);  // both kinds of dual blocking are exercised
}

}  // namespace
}  // namespace unbolt::oracle
