// Geometry every generated assembly must satisfy: valid meshes, proper rotations, consistent
// counts and bounds, contacts that touch, non-contacts that keep apart, no interpenetration,
// congruent recurring groups, determinism.
#include "example_cases.h"
#include "geometry_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <set>

namespace unbolt::examples::test {
namespace {

class GeneratedAssembly : public ::testing::TestWithParam<ExampleCase> {
protected:
    const Assembly& assembly() const { return assemblyOf(GetParam()); }
};

std::string pairName(const Assembly& a, int i, int j)
{
    return a.parts[std::size_t(i)].name + " / " + a.parts[std::size_t(j)].name;
}

TEST_P(GeneratedAssembly, MeshesAreClosedOrientedManifolds)
{
    for (const auto& mesh : assembly().meshes) {
        const MeshReport report = inspectMesh(mesh);
        EXPECT_TRUE(report.closedManifold) << mesh.name << ": " << report.problem;
        EXPECT_TRUE(report.consistentlyOriented) << mesh.name << ": " << report.problem;
        EXPECT_EQ(report.degenerateTriangles, 0) << mesh.name;
        EXPECT_EQ(report.unusedVertices, 0) << mesh.name;
        EXPECT_GE(report.shells, 1) << mesh.name;
        EXPECT_GT(report.minShellVolume, 0) << mesh.name;
    }
}

TEST_P(GeneratedAssembly, RotationsAreProper)
{
    for (const auto& part : assembly().parts) {
        EXPECT_NEAR(part.rotation.determinant(), 1.0, 1e-12) << part.name;
        EXPECT_LT((part.rotation.transpose() * part.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12) << part.name;
    }
}

TEST_P(GeneratedAssembly, CountsNamesAndBaseMatch)
{
    const Assembly& a = assembly();
    const Facts& f = a.facts;
    EXPECT_EQ(a.kind, GetParam().kind);
    EXPECT_EQ(a.units, "m");
    EXPECT_EQ(f.partCount, int(a.parts.size()));
    std::set<int> used;
    for (const auto& part : a.parts) {
        ASSERT_GE(part.mesh, 0);
        ASSERT_LT(part.mesh, int(a.meshes.size()));
        used.insert(part.mesh);
    }
    EXPECT_EQ(f.uniqueMeshCount, int(used.size()));
    EXPECT_EQ(f.uniqueMeshCount, int(a.meshes.size())) << "every mesh is used by a part";
    std::set<std::string> names;
    for (const auto& part : a.parts)
        EXPECT_TRUE(names.insert(part.name).second) << "duplicate part name " << part.name;
    EXPECT_GE(f.basePart, 0);
    EXPECT_LT(f.basePart, f.partCount);
}

TEST_P(GeneratedAssembly, BoundsMatchPlacedVertices)
{
    const Assembly& a = assembly();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (const auto& part : a.parts)
        for (const auto& v : a.meshes[std::size_t(part.mesh)].vertices) {
            const Eigen::Vector3d w = part.rotation * v + part.translation;
            lo = lo.cwiseMin(w);
            hi = hi.cwiseMax(w);
        }
    EXPECT_EQ(lo, a.facts.bboxMin);
    EXPECT_EQ(hi, a.facts.bboxMax);
}

TEST_P(GeneratedAssembly, FactIndicesAreValid)
{
    const Assembly& a = assembly();
    const Facts& f = a.facts;
    const auto valid = [&](int i) { return i >= 0 && i < f.partCount; };
    for (std::size_t k = 0; k < f.contacts.size(); ++k) {
        EXPECT_TRUE(valid(f.contacts[k][0]) && valid(f.contacts[k][1]));
        EXPECT_LT(f.contacts[k][0], f.contacts[k][1]);
        if (k > 0) {
            EXPECT_LT(f.contacts[k - 1], f.contacts[k]) << "contacts sorted and unique";
        }
    }
    for (const int i : f.needsDualMove)
        EXPECT_TRUE(valid(i));
    for (const auto& p : f.interlockingPairs)
        EXPECT_TRUE(valid(p[0]) && valid(p[1]) && p[0] != p[1]);
    for (const auto& r : f.floatingRemovals) {
        for (const int i : r.removed)
            EXPECT_TRUE(valid(i));
        for (const int i : r.floating)
            EXPECT_TRUE(valid(i));
    }
    for (const auto& l : f.locallyFreeGloballyBlocked) {
        EXPECT_TRUE(valid(l.part));
        EXPECT_NEAR(l.direction.norm(), 1.0, 1e-12);
        for (const int i : l.globalBlockers)
            EXPECT_TRUE(valid(i));
    }
    for (const auto& g : f.recurringGroups)
        for (const int i : g)
            EXPECT_TRUE(valid(i));
}

TEST_P(GeneratedAssembly, ContactsTouchAndOthersKeepApart)
{
    const Assembly& a = assembly();
    const auto placed = placeParts(a);
    const double diag = modelDiagonal(a);
    const double touch = 1e-9 * diag;
    const double apart = 3e-4 * diag;
    const std::set<std::array<int, 2>> contacts(a.facts.contacts.begin(), a.facts.contacts.end());
    for (const auto& c : a.facts.contacts)
        EXPECT_TRUE(comeWithin(placed[std::size_t(c[0])], placed[std::size_t(c[1])], touch))
            << "documented contact does not touch: " << pairName(a, c[0], c[1]);
    int checked = 0;
    for (int i = 0; i < int(placed.size()); ++i)
        for (int j = i + 1; j < int(placed.size()); ++j) {
            if (contacts.count({i, j}) || !boxesOverlap(placed[std::size_t(i)], placed[std::size_t(j)], apart))
                continue;
            ++checked;
            EXPECT_FALSE(comeWithin(placed[std::size_t(i)], placed[std::size_t(j)], apart))
                << "undocumented near contact: " << pairName(a, i, j);
        }
    RecordProperty("nearPairsChecked", checked);
}

TEST_P(GeneratedAssembly, NoInterpenetration)
{
    const Assembly& a = assembly();
    const auto placed = placeParts(a);
    const double tolerance = 1e-9 * modelDiagonal(a);
    for (int i = 0; i < int(placed.size()); ++i)
        for (int j = i + 1; j < int(placed.size()); ++j)
            EXPECT_FALSE(interpenetrate(placed[std::size_t(i)], placed[std::size_t(j)], tolerance))
                << "parts overlap: " << pairName(a, i, j);
}

TEST_P(GeneratedAssembly, RecurringGroupsAreCongruent)
{
    const Assembly& a = assembly();
    const double diag = modelDiagonal(a);
    // Groups with the same mesh sequence repeat one constellation: compare each with the first.
    std::map<std::vector<int>, std::vector<int>> firstOf;
    for (const auto& g : a.facts.recurringGroups) {
        ASSERT_GE(g.size(), 1u);
        std::vector<int> meshes;
        for (const int i : g)
            meshes.push_back(a.parts[std::size_t(i)].mesh);
        const auto [it, inserted] = firstOf.emplace(meshes, g);
        if (inserted)
            continue;
        const auto& ref = it->second;
        const Part& r0 = a.parts[std::size_t(ref[0])];
        const Part& g0 = a.parts[std::size_t(g[0])];
        for (std::size_t k = 1; k < g.size(); ++k) {
            const Part& rk = a.parts[std::size_t(ref[k])];
            const Part& gk = a.parts[std::size_t(g[k])];
            const Eigen::Matrix3d relRef = r0.rotation.transpose() * rk.rotation;
            const Eigen::Matrix3d relG = g0.rotation.transpose() * gk.rotation;
            EXPECT_LT((relRef - relG).norm(), 1e-9) << gk.name;
            const Eigen::Vector3d tRef = r0.rotation.transpose() * (rk.translation - r0.translation);
            const Eigen::Vector3d tG = g0.rotation.transpose() * (gk.translation - g0.translation);
            EXPECT_LT((tRef - tG).norm(), 1e-9 * diag) << gk.name;
        }
    }
    for (const auto& [meshes, first] : firstOf) {
        int repeats = 0;
        for (const auto& g : a.facts.recurringGroups) {
            std::vector<int> m;
            for (const int i : g)
                m.push_back(a.parts[std::size_t(i)].mesh);
            repeats += m == meshes;
        }
        EXPECT_GE(repeats, 2) << "a recurring constellation occurs at least twice";
    }
}

TEST_P(GeneratedAssembly, IsDeterministic)
{
    const Assembly& a = assembly();
    const Assembly b = generate(GetParam().kind, GetParam().parameters);
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    for (std::size_t m = 0; m < a.meshes.size(); ++m) {
        ASSERT_EQ(a.meshes[m].vertices.size(), b.meshes[m].vertices.size());
        EXPECT_EQ(0, std::memcmp(a.meshes[m].vertices.data(), b.meshes[m].vertices.data(),
                                 a.meshes[m].vertices.size() * sizeof(Eigen::Vector3d)));
        EXPECT_EQ(a.meshes[m].triangles, b.meshes[m].triangles);
        EXPECT_EQ(a.meshes[m].name, b.meshes[m].name);
    }
    ASSERT_EQ(a.parts.size(), b.parts.size());
    for (std::size_t i = 0; i < a.parts.size(); ++i) {
        EXPECT_EQ(a.parts[i].name, b.parts[i].name);
        EXPECT_EQ(a.parts[i].mesh, b.parts[i].mesh);
        EXPECT_EQ(0, std::memcmp(a.parts[i].rotation.data(), b.parts[i].rotation.data(), sizeof(double) * 9));
        EXPECT_EQ(0, std::memcmp(a.parts[i].translation.data(), b.parts[i].translation.data(), sizeof(double) * 3));
        EXPECT_EQ(a.parts[i].colour, b.parts[i].colour);
    }
    EXPECT_EQ(a.facts.contacts, b.facts.contacts);
    EXPECT_EQ(a.facts.recurringGroups, b.facts.recurringGroups);
    EXPECT_EQ(a.facts.needsDualMove, b.facts.needsDualMove);
    EXPECT_EQ(a.facts.interlockingPairs, b.facts.interlockingPairs);
}

INSTANTIATE_TEST_SUITE_P(Examples, GeneratedAssembly, ::testing::ValuesIn(exampleCases()),
                         [](const ::testing::TestParamInfo<ExampleCase>& param) { return param.param.label; });

}  // namespace
}  // namespace unbolt::examples::test
