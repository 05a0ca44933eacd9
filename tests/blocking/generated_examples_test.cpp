// The generators' assemblies through the engine's preparation: every part erodes properly
// (each face moves by at least ε, flat faces stay flat) and the contact graph finds exactly the
// contacts the generators built.
#include "../../bench/example_scene.h"

#include "unbolt/examples/generators.h"
#include "unbolt/gpu/contact_graph.h"
#include "unbolt/gpu/erosion.h"

#include <gtest/gtest.h>

#include <set>

namespace unbolt::gpu {
namespace {

class GeneratedExample : public ::testing::TestWithParam<const char*> {};

TEST_P(GeneratedExample, EveryPartErodesProperly)
{
    const examples::Assembly example = examples::generate(GetParam());
    const Scene scene = bench::sceneFromExample(example);
    const double epsilon = 1e-4 * worldBoundingBox(scene).diagonal();
    for (std::size_t g = 0; g < scene.geometries.size(); ++g) {
        const TriangleMesh& mesh = scene.geometries[g];
        const double e = std::min(epsilon, epsilonCap(mesh));
        const ErodedMesh eroded = erodeMesh(mesh, true, {e});
        EXPECT_EQ(eroded.report.status, ErosionStatus::Eroded)
            << example.meshes[g].name << ": " << eroded.report.problem;
        EXPECT_EQ(eroded.report.facesBelowEpsilon, 0u) << example.meshes[g].name;
        EXPECT_EQ(eroded.report.bentPlanarFaces, 0u) << example.meshes[g].name;
        EXPECT_GE(eroded.report.minimumFaceOffset, e * (1 - 1e-6)) << example.meshes[g].name;
    }
}

TEST_P(GeneratedExample, ContactsAreThoseItWasBuiltWith)
{
    const examples::Assembly example = examples::generate(GetParam());
    const Scene scene = bench::sceneFromExample(example);
    const double diagonal = worldBoundingBox(scene).diagonal();
    const ContactGraph graph = buildContactGraph(scene, {defaultContactDelta(1e-4 * diagonal, diagonal)});
    std::set<std::array<int, 2>> found, expected(example.facts.contacts.begin(), example.facts.contacts.end());
    for (const Contact& c : graph.contacts)
        found.insert({int(c.a), int(c.b)});
    for (const auto& pair : expected)
        EXPECT_TRUE(found.count(pair)) << "missing contact " << example.parts[std::size_t(pair[0])].name << " – "
                                       << example.parts[std::size_t(pair[1])].name;
    for (const auto& pair : found)
        EXPECT_TRUE(expected.count(pair)) << "unexpected contact " << example.parts[std::size_t(pair[0])].name << " – "
                                          << example.parts[std::size_t(pair[1])].name;
}

INSTANTIATE_TEST_SUITE_P(Examples, GeneratedExample,
                         ::testing::Values("container", "press", "valve", "wall", "radial", "interlock"));

}  // namespace
}  // namespace unbolt::gpu
