// Re-planning after an edit (issue 9): with the PlanCache of earlier plans the planner gives
// exactly the sequence of a fresh full plan, over chains of random constraint edits; the split
// check agrees with a plain search; a PlanJob plans off the calling thread and can be
// cancelled; reopened projects get their prepared geometry back for on-demand queries.
#include "planned_example.h"

#include "planner_graph.h"
#include "planner_order.h"

#include "unbolt/examples/generators.h"
#include "unbolt/model/plan_job.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <random>
#include <sstream>

namespace unbolt::planner_tests {
namespace {

// Everything a plan says, as text, so that two plans compare in one assertion.
std::string fingerprint(const model::PlanResult& r)
{
    std::ostringstream out;
    out.precision(17);
    out << describe(r) << "\n";
    for (const model::PlanStep& s : r.steps) {
        out << s.depth << ' ' << s.motion.sample << ' ' << int(s.motion.source);
        for (const gpu::PathSegment& seg : s.motion.segments)
            out << ' ' << seg.direction.transpose() << ' ' << seg.length;
        out << '\n';
    }
    for (const model::StuckUnit& u : r.stuck)
        out << "stuck " << int(u.reason) << ' ' << u.parent << '\n';
    for (const model::KeptTogether& k : r.keptTogether)
        out << "together " << k.parent << ':' << partList(k.parts) << '\n';
    out << "added:" << partList(r.addedForStability) << "\nnotes:";
    for (const model::PlannerNote& note : r.notes)
        out << ' ' << note.text;
    return out.str();
}

// One random edit of the kinds a user makes: fuse two touching parts, collapse a partition,
// designate a sampled motion, exclude a direction, change the targets or the base.
void randomEdit(std::mt19937& random, const PlannedExample& e, model::PlanConstraints& c)
{
    const auto parts = std::uint32_t(e.scene.parts.size());
    std::uniform_int_distribution<std::uint32_t> anyPart(0, parts - 1);
    const gpu::CubeMapSampler& sampler = e.model.store.broadSampler();
    switch (std::uniform_int_distribution<int>(0, 6)(random)) {
    case 0:
    case 1: {  // fuse
        const std::uint32_t p = anyPart(random);
        const std::vector<std::uint32_t>& next = e.model.contacts.neighbours[p];
        if (next.empty())
            break;
        const std::uint32_t q = next[std::uniform_int_distribution<std::size_t>(0, next.size() - 1)(random)];
        for (const std::vector<std::uint32_t>& group : c.partitions)
            if (std::count(group.begin(), group.end(), p) || std::count(group.begin(), group.end(), q))
                return;
        c.partitions.push_back({std::min(p, q), std::max(p, q)});
        break;
    }
    case 2:  // collapse
        if (!c.partitions.empty())
            c.partitions.erase(c.partitions.begin() + std::uniform_int_distribution<std::ptrdiff_t>(
                                                          0, std::ptrdiff_t(c.partitions.size()) - 1)(random));
        break;
    case 3: {  // designate a broad sample (or clear the designations)
        if (!c.designated.empty() && random() % 2) {
            c.designated.clear();
            break;
        }
        const std::uint32_t s = std::uniform_int_distribution<std::uint32_t>(0, sampler.sampleCount() - 1)(random);
        c.designated.push_back(
            {{anyPart(random)}, model::translationMotion(model::MotionSource::Broad, s, sampler.direction(s))});
        break;
    }
    case 4: {  // exclude a world axis
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[int(random() % 3)] = random() % 2 ? 1.0 : -1.0;
        if (c.excluded.size() < 2)
            c.excluded.push_back({d, 0.2});
        else
            c.excluded.clear();
        break;
    }
    case 5:  // targets
        if (c.targets.empty())
            c.targets = {anyPart(random)};
        else
            c.targets.clear();
        break;
    case 6:  // base
        if (c.base && random() % 2)
            c.base.reset();
        else
            c.base = anyPart(random);
        break;
    }
}

void expectReplansMatchFullPlans(const PlannedExample& e, unsigned seed, int edits)
{
    std::mt19937 random(seed);
    model::PlanConstraints c;
    model::PlanCache cache;
    model::PlanOptions options;
    options.cache = &cache;
    std::size_t reused = 0;
    for (int k = 0; k < edits; ++k) {
        SCOPED_TRACE("edit " + std::to_string(k));
        const model::PlanResult replanned = e.planner->plan(c, nullptr, options);
        const model::PlanResult full = e.planner->plan(c);
        ASSERT_EQ(fingerprint(replanned), fingerprint(full));
        EXPECT_EQ(full.statistics.cachedAnswers, 0u);
        reused += replanned.statistics.cachedAnswers;
        randomEdit(random, e, c);
    }
    EXPECT_GT(reused, 0u) << "the cache was never used";
}

TEST(PlannerIncremental, ReplanAfterRandomEditsEqualsFullPlan)
{
    for (const char* kind : {"container", "wall", "press"}) {
        SCOPED_TRACE(kind);
        const auto e = planExample(examples::generate(kind));
        expectReplansMatchFullPlans(*e, 7, 16);
    }
}

TEST(PlannerIncremental, SecondPlanIsAnsweredFromTheCache)
{
    const auto e = planExample(examples::generate("wall"));
    model::PlanCache cache;
    model::PlanOptions options;
    options.cache = &cache;
    const model::PlanResult first = e->planner->plan({}, nullptr, options);
    const model::PlanResult second = e->planner->plan({}, nullptr, options);
    EXPECT_EQ(fingerprint(first), fingerprint(second));
    EXPECT_EQ(second.statistics.cachedAnswers, second.statistics.motionQueries);
    EXPECT_GT(cache.answers(), 0u);
}

// The ordering's k-d tree against the plain pass over the candidates it replaces: touching
// candidates first, then the squared distance to the mean, then the lower index; points on a
// coarse grid make exact ties common.
TEST(PlannerOrder, NearestCandidateAgreesWithAScan)
{
    std::mt19937 random(17);
    for (int trial = 0; trial < 40; ++trial) {
        const int n = 1 + int(random() % 300);
        std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(n));
        for (Eigen::Vector3d& p : points)
            p = Eigen::Vector3d(double(random() % 7), double(random() % 5), double(random() % 3)) * 0.25;
        model::NearestCandidate tree(points);
        std::vector<int> kind(std::size_t(n), -1);  // −1 not a candidate, 0, 1 touching
        for (int step = 0; step < 4 * n; ++step) {
            const int u = int(random() % std::uint32_t(n));
            switch (random() % 3) {
            case 0:
                if (kind[std::size_t(u)] < 0) {
                    kind[std::size_t(u)] = int(random() % 2);
                    tree.insert(u, kind[std::size_t(u)] == 1);
                }
                break;
            case 1:
                if (kind[std::size_t(u)] == 0) {
                    kind[std::size_t(u)] = 1;
                    tree.setTouching(u);
                }
                break;
            default:
                kind[std::size_t(u)] = -1;
                tree.erase(u);
            }
            const bool any = std::any_of(kind.begin(), kind.end(), [](int k) { return k >= 0; });
            ASSERT_EQ(tree.empty(), !any);
            if (!any)
                continue;
            const Eigen::Vector3d mean(double(random() % 9) * 0.25, double(random() % 9) * 0.125, 0.5);
            int best = -1;
            double bestKey = 0;
            bool bestTouches = false;
            for (int x = 0; x < n; ++x) {
                if (kind[std::size_t(x)] < 0)
                    continue;
                const double key = (points[std::size_t(x)] - mean).squaredNorm();
                const bool t = kind[std::size_t(x)] == 1;
                if (best < 0 || (t && !bestTouches) ||
                    (t == bestTouches && (key < bestKey || (key == bestKey && x < best)))) {
                    best = x;
                    bestKey = key;
                    bestTouches = t;
                }
            }
            ASSERT_EQ(tree.best(mean), best) << "trial " << trial << " step " << step;
        }
    }
}

// The split check against a plain search: removing u splits what it touches iff its present
// neighbours fall into more than one component of what remains.
TEST(PlannerGraph, SplitCheckAgreesWithSearch)
{
    std::mt19937 random(11);
    for (int trial = 0; trial < 60; ++trial) {
        const int n = 4 + int(random() % 40);
        gpu::ContactGraph contacts;
        contacts.partCount = std::size_t(n);
        contacts.neighbours.assign(std::size_t(n), {});
        const double density = 1.5 + double(random() % 30) / 10.0;
        for (int k = 0; k < int(density * n); ++k) {
            const auto a = std::uint32_t(random() % std::uint32_t(n)), b = std::uint32_t(random() % std::uint32_t(n));
            if (a == b || std::count(contacts.neighbours[a].begin(), contacts.neighbours[a].end(), b))
                continue;
            contacts.neighbours[a].push_back(b);
            contacts.neighbours[b].push_back(a);
        }
        std::vector<std::vector<std::uint32_t>> units;
        std::vector<int> unitOf(units.size() + std::size_t(n));
        for (int p = 0; p < n; ++p) {
            units.push_back({std::uint32_t(p)});
            unitOf[std::size_t(p)] = p;
        }
        const model::UnitGraph graph(contacts, units, unitOf);
        model::SplitCheck check(n);
        for (int query = 0; query < 20; ++query) {
            std::vector<char> alive(unitOf.size());
            for (char& a : alive)
                a = random() % 5 != 0;
            const int u = int(random() % std::uint32_t(n));
            alive[std::size_t(u)] = 1;
            std::vector<char> rest = alive;
            rest[std::size_t(u)] = 0;
            const std::vector<int> component = graph.components(rest);
            std::vector<int> touched;
            for (int v : graph.neighbours(u))
                if (alive[std::size_t(v)])
                    touched.push_back(component[std::size_t(v)]);
            std::sort(touched.begin(), touched.end());
            const bool expected = std::unique(touched.begin(), touched.end()) - touched.begin() > 1;
            ASSERT_EQ(check.splits(graph, u, alive), expected) << "trial " << trial << " unit " << u;
        }
    }
}

TEST(PlanJob, PlansOnAWorkerThread)
{
    const auto e = planExample(examples::generate("container"));
    std::atomic<bool> finished{false};
    model::PlanJob job(*e->planner, {}, {}, {}, [&] { finished = true; });
    const model::PlanResult r = job.wait();
    EXPECT_TRUE(finished);
    EXPECT_TRUE(job.isFinished());
    EXPECT_DOUBLE_EQ(job.progress(), 1.0);
    EXPECT_EQ(fingerprint(r), fingerprint(e->plan()));
}

TEST(PlanJob, CanBeCancelled)
{
    const auto e = planExample(examples::generate("container"));
    std::atomic<bool> released{false};
    // The first progress report holds the worker until the test has cancelled.
    model::PlanJob job(*e->planner, {}, {}, [&](double, std::string_view) {
        while (!released)
            std::this_thread::yield();
    });
    job.cancel();
    released = true;
    EXPECT_THROW(job.wait(), gpu::Cancelled);
}

TEST(PlanJob, ReportsConstraintErrors)
{
    const auto e = planExample(examples::generate("container"));
    model::PlanConstraints bad;
    bad.targets = {999};
    model::PlanJob job(*e->planner, bad);
    EXPECT_THROW(job.wait(), model::PlanConstraintError);
}

// A reopened project has no prepared geometry: re-preparing it from the recorded erosion gives
// what preprocessing had, so fused groups sample exactly as before; without it the plan says
// what it could not do.
TEST(PlannerOnDemand, ReopenedProjectsPrepareTheirGeometryAgain)
{
    const auto e = planExample(examples::generate("container"));
    const std::vector<gpu::PreparedGeometry> again = model::preparedGeometries(e->scene, e->model.geometryReports);
    ASSERT_EQ(again.size(), e->model.geometries.size());
    for (std::size_t g = 0; g < again.size(); ++g) {
        EXPECT_EQ(again[g].mesh.vertices, e->model.geometries[g].mesh.vertices) << "geometry " << g;
        EXPECT_EQ(again[g].erosion.status, e->model.geometries[g].erosion.status);
    }
    model::PlanConstraints c;
    const auto lid = std::uint32_t(e->partNamed("lid"));
    const auto left = std::uint32_t(e->partNamed("wall.left"));
    c.partitions = {{std::min(lid, left), std::max(lid, left)}};
    c.base = std::uint32_t(e->example.facts.basePart);
    const model::StoreUnitMotions reopened(e->model.store, e->example.up,
                                           model::OnDemandGeometry{&e->scene, &again, e->model.settings.primitives});
    const model::Planner planner(reopened, e->model.contacts, model::partMasses(e->scene));
    EXPECT_EQ(fingerprint(planner.plan(c)), fingerprint(e->plan(c)));

    const model::StoreUnitMotions bare(e->model.store, e->example.up);
    const model::Planner limited(bare, e->model.contacts, model::partMasses(e->scene));
    const model::PlanResult r = limited.plan(c);
    ASSERT_FALSE(r.notes.empty());
    EXPECT_NE(r.notes.front().text.find("no dense or dual samples of its own"), std::string::npos)
        << r.notes.front().text;
    EXPECT_EQ(r.notes.front().kind, model::NoteKind::FusedOnlyBroad);
    EXPECT_EQ(r.notes.front().parts, c.partitions.front());
    model::PlanConstraints path;
    model::Motion up;
    up.source = model::MotionSource::Path;
    up.segments = {{Eigen::Vector3d::UnitY(), HUGE_VAL}};
    path.designated = {{{lid}, up}};
    EXPECT_THROW(limited.plan(path), model::PlanConstraintError);
}

}  // namespace
}  // namespace unbolt::planner_tests
