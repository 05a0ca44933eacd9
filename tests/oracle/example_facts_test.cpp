// Documented facts of the example generators that the broad samples alone decide: the container's
// block is globally but not locally blocked upwards; interlocked chain links block each other in
// every broad sample. Both assemblies are also checked against the oracle, sample by sample.
#include "agreement.h"

#include "unbolt/examples/generators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <optional>
#include <string>

namespace unbolt::oracle {
namespace {

// Odd, so that the centre of each cube face is a world axis exactly.
constexpr int kResolution = 15;

std::optional<examples::Assembly> tryGenerate(const char* kind, std::string& problem)
{
    try {
        return examples::generate(kind);
    } catch (const std::exception& e) {
        problem = e.what();
        return std::nullopt;
    }
}

gpu::BlockingSettings broadOnly()
{
    gpu::BlockingSettings settings;
    settings.broadResolution = kResolution;
    return settings;
}

TEST(ExampleFacts, ContainerBlockIsLocallyFreeButGloballyBlocked)
{
    std::string problem;
    const auto assembly = tryGenerate("container", problem);
    if (!assembly)
        GTEST_SKIP() << "container example not available: " << problem;
    if (assembly->facts.locallyFreeGloballyBlocked.empty())
        GTEST_SKIP() << "the container example lists no locally-free, globally-blocked part";
    const gpu::Scene scene = sceneFromAssembly(*assembly);
    const gpu::BlockingModel model = gpu::preprocess(scene, broadOnly());
    ASSERT_TRUE(model.overlaps.empty());
    const gpu::CubeMapSampler& sampler = model.store.broadSampler();
    const auto partCount = std::uint32_t(scene.parts.size());
    for (const examples::LocallyFreeGloballyBlocked& fact : assembly->facts.locallyFreeGloballyBlocked) {
        const auto part = std::uint32_t(fact.part);
        const std::uint32_t s = sampler.nearest(fact.direction);
        std::vector<std::uint32_t> expected(fact.globalBlockers.begin(), fact.globalBlockers.end());
        std::sort(expected.begin(), expected.end());
        for (std::uint32_t blocker : expected)
            EXPECT_TRUE(model.store.broadBlocked(part, blocker, s)) << "part " << part << " blocker " << blocker;
        // Along that sample exactly the listed blockers, and none of them (nor anything else)
        // blocks it locally.
        std::vector<std::uint32_t> blockers = model.store.broadBlockers(part, s);
        std::sort(blockers.begin(), blockers.end());
        EXPECT_EQ(blockers, expected) << "part " << part;
        bool touchesSomething = false;
        for (std::uint32_t other = 0; other < partCount; ++other) {
            if (other == part)
                continue;
            EXPECT_FALSE(model.contacts.locallyBlocks(part, other, fact.direction))
                << "part " << part << " by " << other;
            touchesSomething = touchesSomething || model.contacts.find(std::min(part, other), std::max(part, other));
        }
        // The local check means something: the part has contacts, and they block the opposite way.
        EXPECT_TRUE(touchesSomething) << "part " << part;
        bool blockedBackwards = false;
        for (std::uint32_t other = 0; other < partCount; ++other)
            blockedBackwards =
                blockedBackwards || (other != part && model.contacts.locallyBlocks(part, other, -fact.direction));
        EXPECT_TRUE(blockedBackwards) << "part " << part;
    }
}

TEST(ExampleFacts, InterlockedLinksBlockEachOtherInEveryBroadSample)
{
    std::string problem;
    const auto assembly = tryGenerate("interlock", problem);
    if (!assembly)
        GTEST_SKIP() << "interlock example not available: " << problem;
    if (assembly->facts.interlockingPairs.empty())
        GTEST_SKIP() << "the interlock example lists no interlocking pair";
    const gpu::Scene scene = sceneFromAssembly(*assembly);
    const gpu::BlockingModel model = gpu::preprocess(scene, broadOnly());
    ASSERT_TRUE(model.overlaps.empty());
    const std::uint32_t all = model.store.broadSampler().sampleCount();
    for (const auto& [i, j] : assembly->facts.interlockingPairs) {
        EXPECT_EQ(model.store.broadMask(std::uint32_t(i), std::uint32_t(j)).count(), all)
            << i << " moving against " << j;
        EXPECT_EQ(model.store.broadMask(std::uint32_t(j), std::uint32_t(i)).count(), all)
            << j << " moving against " << i;
    }
}

// The axis-aligned examples hit the sample directions exactly along faces and edges: ties the
// random placements avoid. The store must still agree with the oracle there.
TEST(ExampleFacts, ContainerAndInterlockAgreeWithOracle)
{
    for (const char* kind : {"container", "interlock"}) {
        std::string problem;
        const auto assembly = tryGenerate(kind, problem);
        if (!assembly) {
            std::cout << "  " << kind << " example not available: " << problem << "\n";
            continue;
        }
        const gpu::Scene scene = sceneFromAssembly(*assembly);
        const gpu::BlockingModel model = gpu::preprocess(scene, broadOnly());
        const Agreement agreement = compareStoreWithOracle(scene, model);
        std::cout << "  " << kind << " (ε = " << model.epsilon << "): " << agreement.summary() << "\n";
        EXPECT_EQ(agreement.mismatches, 0u) << kind << ": " << agreement.summary() << "\n" << agreement.report;
    }
}

}  // namespace
}  // namespace unbolt::oracle
