// unbolt-bench plan: T_plan of the examples and of towers up to 4,193 parts (issue 9): the full
// sequence, and a re-plan after one constraint edit that reuses the PlanCache of the plan
// before it (checked to equal a full plan of the edited constraints). Planning runs on one
// thread. Preprocessing (on the backend --backend picks) is cached as blocking snapshots
// (default /tmp/unbolt-plan-bench), so reruns skip it, which is not what this measures; the
// GPU machine writes snapshots that a small CPU plans from. No Qt: it runs there too.
#include "bench_table.h"
#include "blocking_snapshot.h"
#include "example_scene.h"

#include "unbolt/examples/generators.h"
#include "unbolt/model/planner.h"
#include "unbolt/model/planning_core.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace unbolt::bench {
namespace {

struct PlanCase {
    std::string label;
    std::string kind;
    examples::Parameters parameters;
    gpu::BlockingSettings settings;
};

gpu::BlockingSettings defaults()
{
    return {};
}

// The paper's parameters for the Leaning Tower: broad off, dense r = 255 at 2°, dual N = 9.
gpu::BlockingSettings paperTower()
{
    gpu::BlockingSettings s;
    s.broadResolution = 0;
    s.denseResolution = 255;
    s.dualMidpoints = 9;
    return s;
}

// What finishes for bigger towers on a small CPU: the paper's, with dense r = 33 (or 3).
gpu::BlockingSettings reducedTower(int denseResolution = 33)
{
    gpu::BlockingSettings s = paperTower();
    s.denseResolution = denseResolution;
    return s;
}

std::string settingsText(const gpu::BlockingSettings& s)
{
    char text[96];
    std::snprintf(text, sizeof text, "broad %s, dense %d, a %g, dual %d",
                  s.broadResolution > 0 ? std::to_string(s.broadResolution).c_str() : "off", s.denseResolution,
                  s.coneAngle * 180 / M_PI, s.dualMidpoints);
    return text;
}

std::string cacheName(const PlanCase& c)
{
    std::string name = c.kind;
    for (const auto& [key, value] : c.parameters)
        name += "_" + key + std::to_string(int(std::lround(value * 100)));
    char suffix[96];
    std::snprintf(suffix, sizeof suffix, "_b%d_d%d_a%d_n%d.snapshot", c.settings.broadResolution,
                  c.settings.denseResolution, int(std::lround(c.settings.coneAngle * 180 / M_PI * 100)),
                  c.settings.dualMidpoints);
    return name + suffix;
}

// Every example at its defaults (studs and engine smaller: their default sizes take too long
// to preprocess on a small CPU), then towers: 449 parts at the defaults and at the paper's
// parameters with dense r = 33, 113 parts at the paper's parameters, and 1,281 and 4,193
// parts at the paper's parameters with dense r = 3 (what finishes here in minutes).
std::vector<PlanCase> defaultCases()
{
    std::vector<PlanCase> cases;
    for (const char* kind : {"container", "press", "valve", "wall", "radial", "interlock"})
        cases.push_back({kind, kind, {}, defaults()});
    cases.push_back({"studs layers=5", "studs", {{"layers", 5}}, defaults()});
    cases.push_back({"engine cylinders=2", "engine", {{"cylinders", 2}}, defaults()});
    cases.push_back({"tower levels=1", "tower", {{"levels", 1}}, defaults()});
    cases.push_back({"tower levels=1", "tower", {{"levels", 1}}, reducedTower()});
    cases.push_back({"tower levels=1 bays=8", "tower", {{"levels", 1}, {"bays", 8}}, paperTower()});
    cases.push_back({"tower levels=3", "tower", {{"levels", 3}}, reducedTower(3)});
    cases.push_back({"tower (4,193 parts)", "tower", {}, reducedTower(3)});
    return cases;
}

// The cached preprocessing of `c`, made (and written) when missing unless `onlyCached`.
std::optional<gpu::BlockingModel> preprocessed(const PlanCase& c, const std::filesystem::path& directory,
                                               bool onlyCached, const gpu::Scene& scene)
{
    const std::filesystem::path path = directory / cacheName(c);
    if (std::filesystem::exists(path))
        return readBlockingSnapshot(path.string());
    if (onlyCached)
        return std::nullopt;
    std::fprintf(stderr, "preprocessing %s (%s) into %s ...\n", c.label.c_str(), settingsText(c.settings).c_str(),
                 path.c_str());
    gpu::TaskControl control;
    int reported = -1;
    control.setProgressCallback([&](double fraction, std::string_view stage) {
        if (int(fraction * 20) != reported) {
            reported = int(fraction * 20);
            std::fprintf(stderr, "  %3.0f%% %.*s\n", 100 * fraction, int(stage.size()), stage.data());
        }
    });
    gpu::BlockingModel blocking = gpu::preprocess(scene, c.settings, &control);
    if (!blocking.backendNotice.empty())
        std::fprintf(stderr, "  %s\n", blocking.backendNotice.c_str());
    std::fprintf(stderr, "  %.1f s\n", blocking.statistics.secondsTotal);
    std::filesystem::create_directories(directory);
    writeBlockingSnapshot(path.string(), blocking);
    return blocking;
}

bool sameSequence(const model::PlanResult& a, const model::PlanResult& b)
{
    if (a.steps.size() != b.steps.size() || a.remaining != b.remaining || a.stuck.size() != b.stuck.size())
        return false;
    for (std::size_t i = 0; i < a.steps.size(); ++i)
        if (a.steps[i].parts != b.steps[i].parts || !(a.steps[i].motion == b.steps[i].motion) ||
            a.steps[i].parent != b.steps[i].parent || a.steps[i].blockers != b.steps[i].blockers)
            return false;
    for (std::size_t i = 0; i < a.stuck.size(); ++i)
        if (a.stuck[i].parts != b.stuck[i].parts || a.stuck[i].blockedBy != b.stuck[i].blockedBy)
            return false;
    return true;
}

double median(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

// The constraints a user would start from, and one edit of the kind the paper counts as an
// interaction: the tower's lamps (interlocked pairs) are fused but for the last, which the
// edit fuses; elsewhere the edit fuses the first interlocked pair, or else the part removed
// halfway through the sequence with a neighbour that touches it.
struct Scenario {
    model::PlanConstraints before, after;
    std::string edit;
};

Scenario scenario(const examples::Assembly& example, const model::Planner& planner, const gpu::ContactGraph& contacts,
                  bool fuseTowerLamps)
{
    Scenario s;
    if (example.facts.basePart >= 0)
        s.before.base = std::uint32_t(example.facts.basePart);
    const auto& pairs = example.facts.interlockingPairs;
    s.after = s.before;
    if (example.kind == "tower" && !pairs.empty() && fuseTowerLamps) {
        for (const auto& pair : pairs)
            s.before.partitions.push_back({std::uint32_t(pair[0]), std::uint32_t(pair[1])});
        s.after = s.before;
        s.before.partitions.pop_back();
        s.edit = "fuse last lamp";
        return s;
    }
    if (!pairs.empty()) {
        s.after.partitions.push_back({std::uint32_t(pairs[0][0]), std::uint32_t(pairs[0][1])});
        s.edit = "fuse interlocked pair";
        return s;
    }
    const model::PlanResult r = planner.plan(s.before);
    std::vector<std::uint32_t> single;
    for (const model::PlanStep& step : r.steps)
        if (step.parent < 0 && step.parts.size() == 1)
            single.push_back(step.parts[0]);
    for (std::size_t k = single.size() / 2; k < single.size(); ++k) {
        const std::uint32_t p = single[k];
        for (std::uint32_t q : contacts.neighbours[p])
            if (std::find(single.begin(), single.end(), q) != single.end()) {
                s.after.partitions.push_back({std::min(p, q), std::max(p, q)});
                s.edit = "fuse " + std::to_string(std::min(p, q)) + "+" + std::to_string(std::max(p, q));
                return s;
            }
    }
    s.edit = "none";
    return s;
}

int runPlan(const std::vector<std::string>& arguments)
{
    std::filesystem::path directory = "/tmp/unbolt-plan-bench";
    bool onlyCached = false, preprocessOnly = false, fuseTowerLamps = true, shareBvhs = true;
    int repeats = 5;
    std::vector<PlanCase> cases;
    std::optional<gpu::BlockingSettings> settings;
    std::optional<gpu::BackendRequest> backend;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& a = arguments[i];
        const bool hasValue = i + 1 < arguments.size();
        if (a == "--cache" && hasValue) {
            directory = arguments[++i];
        } else if (a == "--backend" && hasValue) {
            backend = gpu::parseBackendRequest(arguments[++i]);
            if (!backend)
                return std::fprintf(stderr, "unbolt-bench plan: --backend auto|cpu|cuda\n"), 2;
        } else if (a == "--only-cached") {
            onlyCached = true;
        } else if (a == "--no-sharing") {
            shareBvhs = false;
        } else if (a == "--unfused") {
            fuseTowerLamps = false;
        } else if (a == "--preprocess-only") {
            preprocessOnly = true;
        } else if (a == "--repeat" && hasValue) {
            repeats = std::max(1, std::atoi(arguments[++i].c_str()));
        } else if (a == "--settings" && hasValue) {
            const std::string v = arguments[++i];
            settings = v == "paper"     ? paperTower()
                       : v == "reduced" ? reducedTower()
                       : v == "coarse"  ? reducedTower(3)
                                        : defaults();
        } else if (a == "--case" && hasValue) {
            const std::string v = arguments[++i];
            const std::size_t colon = v.find(':');
            PlanCase c{v, v.substr(0, colon), {}, settings.value_or(defaults())};
            for (std::size_t start = colon == std::string::npos ? v.size() : colon + 1; start < v.size();) {
                const std::size_t comma = std::min(v.find(',', start), v.size());
                const std::string item = v.substr(start, comma - start);
                const std::size_t equals = item.find('=');
                if (equals != std::string::npos)
                    c.parameters[item.substr(0, equals)] = std::atof(item.c_str() + equals + 1);
                start = comma + 1;
            }
            cases.push_back(std::move(c));
        } else {
            std::fprintf(
                stderr,
                "unbolt-bench plan [--cache DIR] [--only-cached] [--preprocess-only] [--repeat N] [--unfused] "
                "[--no-sharing] [--backend auto|cpu|cuda]\n"
                "                  [--settings default|paper|reduced|coarse] [--case KIND[:NAME=VALUE,...]]...\n");
            return 2;
        }
    }
    if (cases.empty())
        cases = defaultCases();
    if (backend)
        for (PlanCase& c : cases)
            c.settings.backend = *backend;

    // Before the edit: T_plan of the starting constraints (and the first plan, which also
    // samples fused groups on demand). After it: T_plan from scratch, and T_replan with the
    // cache of the plan before the edit; `same` checks that the two agree exactly.
    Table table({"case", "parts", "preprocessed with", "T_prep", "constraints", "steps/stuck", "T_plan", "first plan",
                 "edit", "after: steps/stuck", "T_plan after", "T_replan after", "reused", "same"});
    for (const PlanCase& c : cases) {
        examples::Assembly example;
        std::optional<gpu::Scene> scene;
        std::optional<gpu::BlockingModel> blocking;
        try {
            example = examples::generate(c.kind, c.parameters);
            scene = sceneFromExample(example);
            blocking = preprocessed(c, directory, onlyCached, *scene);
        } catch (const std::exception& error) {
            std::fprintf(stderr, "%s: %s\n", c.label.c_str(), error.what());
            continue;
        }
        if (!blocking || preprocessOnly)
            continue;
        const std::size_t parts = scene->parts.size();
        const model::PlanningCore context(std::move(*scene), example.up, model::PreprocessedBlocking::of(*blocking),
                                          shareBvhs);
        const model::StoreUnitMotions& motions = context.motions();
        const model::Planner& planner = context.planner();
        const Scenario s = scenario(example, planner, blocking->contacts, fuseTowerLamps);

        // The first plan samples the fused groups on demand (cached by `motions` from then on).
        Stopwatch first;
        const model::PlanResult full = planner.plan(s.before);
        const double firstSeconds = first.seconds();
        std::fprintf(stderr, "first plan: %.2f s\n", firstSeconds);  // profilers may attach from here
        if (std::getenv("UNBOLT_BENCH_VERBOSE")) {
            for (const model::StuckUnit& u : full.stuck) {
                std::fprintf(stderr, "  stuck {");
                for (std::uint32_t p : u.parts)
                    std::fprintf(stderr, " %u", p);
                std::fprintf(stderr, " } in step %d, blocked by", u.parent);
                for (std::uint32_t p : u.blockedBy)
                    std::fprintf(stderr, " %u", p);
                std::fprintf(stderr, "\n");
            }
            for (const model::PlannerNote& note : full.notes)
                std::fprintf(stderr, "  note: %s\n", note.text.c_str());
        }
        std::vector<double> fullTimes, replanTimes;
        for (int r = 0; r < repeats; ++r) {
            Stopwatch watch;
            planner.plan(s.before);
            fullTimes.push_back(watch.seconds());
        }
        // The edit's new group is sampled before timing: that is on-demand preprocessing.
        for (const std::vector<std::uint32_t>& p : s.after.partitions)
            motions.potentialBlockers(p, {});
        const model::PlanResult reference = planner.plan(s.after);
        std::vector<double> editedTimes;
        for (int r = 0; r < repeats; ++r) {
            Stopwatch watch;
            planner.plan(s.after);
            editedTimes.push_back(watch.seconds());
        }
        model::PlanResult replanned;
        std::size_t reused = 0, asked = 0;
        for (int r = 0; r < repeats; ++r) {
            model::PlanCache cache;
            model::PlanOptions options;
            options.cache = &cache;
            planner.plan(s.before, nullptr, options);
            Stopwatch watch;
            replanned = planner.plan(s.after, nullptr, options);
            replanTimes.push_back(watch.seconds());
            reused = replanned.statistics.cachedAnswers;
            asked = replanned.statistics.motionQueries;
        }
        char reuse[32];
        std::snprintf(reuse, sizeof reuse, "%.0f%%", asked ? 100.0 * double(reused) / double(asked) : 0.0);
        table.addRow({c.label, std::to_string(parts), settingsText(blocking->settings),
                      formatSeconds(blocking->statistics.secondsTotal),
                      std::to_string(s.before.partitions.size() + (s.before.base ? 1 : 0)),
                      std::to_string(full.steps.size()) + "/" + std::to_string(full.stuck.size()),
                      formatSeconds(median(fullTimes)), formatSeconds(firstSeconds), s.edit,
                      std::to_string(reference.steps.size()) + "/" + std::to_string(reference.stuck.size()),
                      formatSeconds(median(editedTimes)), formatSeconds(median(replanTimes)), reuse,
                      sameSequence(replanned, reference) ? "yes" : "NO"});
        std::fprintf(stderr, "done: %s (%s)\n", c.label.c_str(), settingsText(blocking->settings).c_str());
    }
    if (!preprocessOnly)
        std::printf("%s", table.toString().c_str());
    return 0;
}

const bool registered = [] {
    benchmarks().push_back(
        {"plan", "[options]  T_plan and re-plan after one edit for every example (see --help)", &runPlan});
    return true;
}();

}  // namespace
}  // namespace unbolt::bench
