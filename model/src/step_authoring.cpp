// The author's steps (see step_authoring.h).
#include "unbolt/model/step_authoring.h"

#include "unbolt/model/recurrences.h"

#include <QCoreApplication>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

namespace unbolt::model {
namespace {

using Arrangement = std::vector<std::vector<std::size_t>>;  // authored steps as plan-step indices

QString tr(const char* text, int n = -1)
{
    return QCoreApplication::translate("unbolt::model::StepAuthoring", text, nullptr, n);
}

bool sameDirection(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    return a.dot(b) > 1.0 - 1e-9;
}

bool sameLength(double a, double b)
{
    if (std::isinf(a) || std::isinf(b))
        return a == b;
    return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

// The same path, its directions turned by `rotation` (the identity: the same world motion).
bool sameMotion(const Motion& a, const Motion& b, const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity())
{
    if (a.segments.size() != b.segments.size())
        return false;
    for (std::size_t i = 0; i < a.segments.size(); ++i)
        if (!sameDirection(rotation * a.segments[i].direction, b.segments[i].direction) ||
            !sameLength(a.segments[i].length, b.segments[i].length))
            return false;
    return true;
}

std::vector<std::size_t> flatten(const Arrangement& arrangement)
{
    std::vector<std::size_t> order;
    for (const auto& step : arrangement)
        order.insert(order.end(), step.begin(), step.end());
    return order;
}

Arrangement identity(std::size_t n)
{
    Arrangement a(n);
    for (std::size_t i = 0; i < n; ++i)
        a[i] = {i};
    return a;
}

Arrangement arrange(const PlanResult& plan, const StepEdits& edits)
{
    const std::size_t n = plan.steps.size();
    if (edits.empty())
        return identity(n);
    std::map<StepKey, std::size_t> index;
    for (std::size_t i = 0; i < n; ++i)
        index.emplace(plan.steps[i].parts, i);
    Arrangement a;
    std::vector<char> used(n, 0);
    for (const std::vector<StepKey>& step : edits.steps) {
        std::vector<std::size_t> planSteps;
        for (const StepKey& key : step) {
            const auto it = index.find(key);
            if (it != index.end() && !used[it->second]) {
                used[it->second] = 1;
                planSteps.push_back(it->second);
            }
        }
        if (!planSteps.empty())
            a.push_back(std::move(planSteps));
    }
    // The steps the edits do not know: after the one computed before them.
    for (std::size_t i = 0; i < n; ++i) {
        if (used[i])
            continue;
        std::size_t at = 0;
        if (i > 0)
            for (std::size_t r = 0; r < a.size(); ++r)
                if (std::find(a[r].begin(), a[r].end(), i - 1) != a[r].end())
                    at = r + 1;
        a.insert(a.begin() + std::ptrdiff_t(at), std::vector<std::size_t>{i});
        used[i] = 1;
    }
    return a;
}

StepEdits editsOf(const PlanResult& plan, const Arrangement& arrangement)
{
    if (arrangement == identity(plan.steps.size()))
        return {};  // the computed arrangement: no edits, so that a reset compares equal
    StepEdits edits;
    for (const auto& step : arrangement) {
        std::vector<StepKey>& keys = edits.steps.emplace_back();
        for (std::size_t i : step)
            keys.push_back(plan.steps[i].parts);
    }
    return edits;
}

bool hasChildren(const PlanResult& plan, std::size_t step)
{
    return std::any_of(plan.steps.begin(), plan.steps.end(), [&](const PlanStep& s) { return s.parent == int(step); });
}

// Components of the present parts in the contact graph: a label per part, −1 for absent ones.
std::vector<int> components(const gpu::ContactGraph& contacts, const std::vector<char>& present)
{
    std::vector<int> label(present.size(), -1);
    int next = 0;
    std::deque<std::uint32_t> queue;
    for (std::uint32_t start = 0; start < present.size(); ++start) {
        if (!present[start] || label[start] >= 0)
            continue;
        label[start] = next;
        queue.push_back(start);
        while (!queue.empty()) {
            const std::uint32_t p = queue.front();
            queue.pop_front();
            if (p >= contacts.neighbours.size())
                continue;
            for (std::uint32_t q : contacts.neighbours[p])
                if (q < present.size() && present[q] && label[q] < 0) {
                    label[q] = next;
                    queue.push_back(q);
                }
        }
        ++next;
    }
    return label;
}

// The pieces that taking `step` out of its level cuts off: in every component it leaves in
// pieces, all but the piece that holds a part that stays (else the largest).
std::vector<std::uint32_t> floatingAfter(const std::vector<int>& before, const std::vector<int>& after,
                                         const std::vector<char>& stays)
{
    std::map<int, std::map<int, std::vector<std::uint32_t>>> pieces;  // before label → after label → parts
    for (std::uint32_t p = 0; p < after.size(); ++p)
        if (after[p] >= 0)
            pieces[before[p]][after[p]].push_back(p);
    std::vector<std::uint32_t> floating;
    for (auto& [component, split] : pieces) {
        if (split.size() < 2)
            continue;
        int kept = split.begin()->first;
        bool keptStays = false;
        for (const auto& [label, parts] : split) {
            const bool holdsStaying =
                std::any_of(parts.begin(), parts.end(), [&](std::uint32_t p) { return stays[p]; });
            if ((holdsStaying && !keptStays) || (holdsStaying == keptStays && parts.size() > split.at(kept).size())) {
                kept = label;
                keptStays = holdsStaying;
            }
        }
        for (const auto& [label, parts] : split)
            if (label != kept)
                floating.insert(floating.end(), parts.begin(), parts.end());
    }
    std::sort(floating.begin(), floating.end());
    return floating;
}

QString partNames(const Assembly& assembly, const std::vector<std::uint32_t>& parts)
{
    QStringList names;
    const std::size_t shown = std::min<std::size_t>(parts.size(), 3);
    for (std::size_t i = 0; i < shown; ++i)
        names << (parts[i] < assembly.parts.size() ? assembly.parts[parts[i]].name : QString::number(parts[i]));
    QString text = names.join(QStringLiteral(", "));
    if (parts.size() > shown)
        text = tr("%1 and %n more", int(parts.size() - shown)).arg(text);
    return text;
}

const gpu::ContactGraph* contactsOf(const ProjectData& data)
{
    return data.blocking ? &data.blocking->contacts : nullptr;
}

// The problems of running the plan in `order` that its computed order does not have (the
// planner's order may leave a piece floating for a step, as its reverse-assembly order allows).
std::vector<OrderProblem> addedProblems(const PlanResult& plan, const std::vector<std::size_t>& order,
                                        const gpu::ContactGraph* contacts)
{
    std::vector<OrderProblem> problems = orderProblems(plan, order, contacts);
    const std::vector<OrderProblem> computed = orderProblems(plan, flatten(identity(plan.steps.size())), contacts);
    problems.erase(std::remove_if(problems.begin(), problems.end(),
                                  [&](const OrderProblem& p) {
                                      return std::find(computed.begin(), computed.end(), p) != computed.end();
                                  }),
                   problems.end());
    return problems;
}

// An edit's result: refused when it adds a problem the current arrangement does not have.
StepEditOutcome checked(const ProjectData& data, const AuthoredSequence& current, const Arrangement& next)
{
    const PlanResult& plan = *data.sequence;
    const std::vector<OrderProblem>& known = current.problems;
    StepEditOutcome outcome;
    for (const OrderProblem& problem : addedProblems(plan, flatten(next), contactsOf(data))) {
        if (std::find(known.begin(), known.end(), problem) != known.end())
            continue;
        outcome.refusal = describeProblem(data.assembly, problem);
        outcome.offending = problem.parts;
        outcome.offending.insert(outcome.offending.end(), problem.step.begin(), problem.step.end());
        std::sort(outcome.offending.begin(), outcome.offending.end());
        outcome.offending.erase(std::unique(outcome.offending.begin(), outcome.offending.end()),
                                outcome.offending.end());
        return outcome;
    }
    outcome.edits = editsOf(plan, next);
    return outcome;
}

Arrangement arrangementOf(const AuthoredSequence& sequence)
{
    Arrangement a;
    for (const AuthoredStep& s : sequence.steps)
        a.push_back(s.planSteps);
    return a;
}

std::vector<std::size_t> sortedRows(std::vector<std::size_t> rows, std::size_t count)
{
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    rows.erase(std::remove_if(rows.begin(), rows.end(), [&](std::size_t r) { return r >= count; }), rows.end());
    return rows;
}

// `rows` taken out of `a` and put, as one step (`merge`) or as they were, before row `before`
// of `a`.
Arrangement moved(const Arrangement& a, const std::vector<std::size_t>& rows, std::size_t before, bool merge)
{
    Arrangement taken, rest;
    std::size_t at = 0;
    for (std::size_t r = 0; r < a.size(); ++r) {
        if (r == before)
            at = rest.size();
        if (std::binary_search(rows.begin(), rows.end(), r))
            taken.push_back(a[r]);
        else
            rest.push_back(a[r]);
    }
    if (before >= a.size())
        at = rest.size();
    if (merge) {
        std::vector<std::size_t> one;
        for (const auto& s : taken)
            one.insert(one.end(), s.begin(), s.end());
        taken = {std::move(one)};
    }
    rest.insert(rest.begin() + std::ptrdiff_t(at), taken.begin(), taken.end());
    return rest;
}

StepEditOutcome refused(const QString& reason)
{
    StepEditOutcome outcome;
    outcome.refusal = reason;
    return outcome;
}

}  // namespace

std::optional<std::size_t> AuthoredSequence::stepOfPresented(std::size_t presented) const
{
    for (std::size_t r = 0; r < steps.size(); ++r)
        if (presented >= steps[r].presented && presented < steps[r].presented + steps[r].presentedCount)
            return r;
    return std::nullopt;
}

std::vector<OrderProblem> orderProblems(const PlanResult& plan, const std::vector<std::size_t>& order,
                                        const gpu::ContactGraph* contacts)
{
    const std::size_t n = plan.steps.size();
    std::vector<std::size_t> position(n, 0);
    for (std::size_t k = 0; k < order.size(); ++k)
        position[order[k]] = k;
    std::map<std::pair<int, std::uint32_t>, std::size_t> mover;  // (level, part) → the step moving it there
    for (std::size_t i = 0; i < n; ++i)
        for (std::uint32_t p : plan.steps[i].parts)
            mover[{plan.steps[i].parent, p}] = i;
    std::vector<OrderProblem> problems;
    for (std::size_t k = 0; k < order.size(); ++k) {
        const PlanStep& s = plan.steps[order[k]];
        if (s.parent >= 0 && std::size_t(s.parent) < n && position[std::size_t(s.parent)] > k)
            problems.push_back(
                {s.parts, OrderProblem::Kind::BeforeSubAssembly, plan.steps[std::size_t(s.parent)].parts});
        std::vector<std::uint32_t> blocking;
        for (std::uint32_t b : s.blockers) {
            const auto it = mover.find({s.parent, b});
            if (it != mover.end() && position[it->second] > k)
                blocking.push_back(b);
        }
        if (!blocking.empty())
            problems.push_back({s.parts, OrderProblem::Kind::Blocked, std::move(blocking)});
    }
    if (!contacts || contacts->partCount == 0)
        return problems;
    // Floating, level by level: the top level holds every part, a sub-assembly's level the
    // parts of the step that took it out.
    std::map<int, std::vector<std::size_t>> levels;
    for (std::size_t i : order)
        levels[plan.steps[i].parent].push_back(i);
    const std::size_t partCount = contacts->partCount;
    std::vector<char> stays(partCount, 0);
    for (std::uint32_t p : plan.remaining)
        if (p < partCount)
            stays[p] = 1;
    for (const auto& [level, steps] : levels) {
        std::vector<char> present(partCount, level < 0 ? 1 : 0);
        if (level >= 0)
            for (std::uint32_t p : plan.steps[std::size_t(level)].parts)
                if (p < partCount)
                    present[p] = 1;
        std::vector<int> before = components(*contacts, present);
        for (std::size_t i : steps) {
            for (std::uint32_t p : plan.steps[i].parts)
                if (p < partCount)
                    present[p] = 0;
            std::vector<int> after = components(*contacts, present);
            std::vector<std::uint32_t> floating = floatingAfter(before, after, stays);
            if (!floating.empty())
                problems.push_back({plan.steps[i].parts, OrderProblem::Kind::LeavesFloating, std::move(floating)});
            before = std::move(after);
        }
    }
    return problems;
}

AuthoredSequence authoredSequence(const PlanResult& plan, const StepEdits& edits, const gpu::ContactGraph* contacts)
{
    AuthoredSequence result;
    Arrangement a = arrange(plan, edits);
    // The computed order is the planner's own: only an arrangement needs the check (which costs
    // a pass over the contact graph per step).
    if (!edits.empty())
        result.problems = addedProblems(plan, flatten(a), contacts);
    const bool nested = std::any_of(result.problems.begin(), result.problems.end(), [](const OrderProblem& p) {
        return p.kind == OrderProblem::Kind::BeforeSubAssembly;
    });
    if (nested)
        a = identity(plan.steps.size());  // a sub-assembly's steps before it is out: no picture can show that
    result.plan = plan;
    result.plan.steps.clear();
    std::vector<std::size_t> presentedOf(plan.steps.size(), 0);
    for (const std::vector<std::size_t>& planSteps : a) {
        AuthoredStep step;
        step.planSteps = planSteps;
        for (std::size_t i : planSteps)
            step.key.insert(step.key.end(), plan.steps[i].parts.begin(), plan.steps[i].parts.end());
        std::sort(step.key.begin(), step.key.end());
        step.presented = result.plan.steps.size();
        const PlanStep& first = plan.steps[planSteps.front()];
        const bool asOne = planSteps.size() > 1 && std::all_of(planSteps.begin(), planSteps.end(), [&](std::size_t i) {
                               return plan.steps[i].parent == first.parent &&
                                      sameMotion(plan.steps[i].motion, first.motion) && !hasChildren(plan, i);
                           });
        if (asOne) {
            PlanStep merged = first;
            merged.parts = step.key;
            merged.blockers.clear();
            for (std::size_t i : planSteps)
                for (std::uint32_t b : plan.steps[i].blockers)
                    if (!std::binary_search(step.key.begin(), step.key.end(), b))
                        merged.blockers.push_back(b);
            std::sort(merged.blockers.begin(), merged.blockers.end());
            merged.blockers.erase(std::unique(merged.blockers.begin(), merged.blockers.end()), merged.blockers.end());
            for (std::size_t i : planSteps)
                presentedOf[i] = result.plan.steps.size();
            result.plan.steps.push_back(std::move(merged));
        } else {
            for (std::size_t i : planSteps) {
                presentedOf[i] = result.plan.steps.size();
                result.plan.steps.push_back(plan.steps[i]);
            }
        }
        step.presentedCount = result.plan.steps.size() - step.presented;
        result.steps.push_back(std::move(step));
    }
    for (PlanStep& s : result.plan.steps)
        if (s.parent >= 0)
            s.parent = int(presentedOf[std::size_t(s.parent)]);
    return result;
}

AuthoredSequence authoredSequence(const ProjectData& data)
{
    if (!data.sequence)
        return {};
    return authoredSequence(*data.sequence, data.stepEdits, contactsOf(data));
}

QString describeProblem(const Assembly& assembly, const OrderProblem& problem)
{
    const QString step = partNames(assembly, problem.step);
    const QString parts = partNames(assembly, problem.parts);
    switch (problem.kind) {
    case OrderProblem::Kind::Blocked:
        return tr("%1 cannot come out there: %2 still blocks its motion.").arg(step, parts);
    case OrderProblem::Kind::LeavesFloating:
        return tr("Taking out %1 there leaves %2 floating.").arg(step, parts);
    case OrderProblem::Kind::BeforeSubAssembly:
        return tr("%1 belongs to %2, which is not taken out yet.").arg(step, parts);
    }
    return {};
}

StepEditOutcome moveSteps(const ProjectData& data, std::vector<std::size_t> rows, std::size_t before)
{
    if (!data.sequence)
        return refused(tr("There is no sequence yet."));
    const AuthoredSequence current = authoredSequence(data);
    const Arrangement a = arrangementOf(current);
    rows = sortedRows(std::move(rows), a.size());
    if (rows.empty())
        return refused(tr("No step to move."));
    const Arrangement next = moved(a, rows, before, false);
    if (next == a)
        return refused(tr("The steps are already there."));
    return checked(data, current, next);
}

StepEditOutcome mergeSteps(const ProjectData& data, std::vector<std::size_t> rows)
{
    if (!data.sequence)
        return refused(tr("There is no sequence yet."));
    const AuthoredSequence current = authoredSequence(data);
    const Arrangement a = arrangementOf(current);
    rows = sortedRows(std::move(rows), a.size());
    if (rows.size() < 2)
        return refused(tr("Select two or more steps to merge."));
    const int parent = data.sequence->steps[a[rows.front()].front()].parent;
    for (std::size_t r : rows)
        for (std::size_t i : a[r])
            if (data.sequence->steps[i].parent != parent)
                return refused(tr("Steps of different sub-assemblies cannot be merged."));
    return checked(data, current, moved(a, rows, rows.front(), true));
}

StepEditOutcome splitStep(const ProjectData& data, std::size_t row)
{
    if (!data.sequence)
        return refused(tr("There is no sequence yet."));
    const AuthoredSequence current = authoredSequence(data);
    Arrangement a = arrangementOf(current);
    if (row >= a.size())
        return refused(tr("No step to split."));
    if (a[row].size() < 2)
        return refused(tr("The step is one motion of one unit: there is nothing to split."));
    std::vector<std::size_t> planSteps = a[row];
    a.erase(a.begin() + std::ptrdiff_t(row));
    for (std::size_t k = 0; k < planSteps.size(); ++k)
        a.insert(a.begin() + std::ptrdiff_t(row + k), std::vector<std::size_t>{planSteps[k]});
    return checked(data, current, a);
}

StepEditOutcome groupIdenticalSteps(const ProjectData& data, int* groups)
{
    if (groups)
        *groups = 0;
    if (!data.sequence || !data.blocking)
        return refused(tr("There is no sequence yet."));
    const PlanResult& plan = *data.sequence;
    const gpu::ContactGraph& contacts = data.blocking->contacts;
    const AuthoredSequence current = authoredSequence(data);
    Arrangement work = arrangementOf(current);
    std::map<StepKey, std::size_t> index;
    for (std::size_t i = 0; i < plan.steps.size(); ++i)
        index.emplace(plan.steps[i].parts, i);
    auto rowOf = [&](std::size_t planStep) {
        for (std::size_t r = 0; r < work.size(); ++r)
            if (work[r].size() == 1 && work[r].front() == planStep)
                return std::optional<std::size_t>(r);
        return std::optional<std::size_t>();
    };
    const std::vector<OrderProblem>& known = current.problems;
    auto acceptable = [&](const Arrangement& candidate) {
        for (const OrderProblem& problem : addedProblems(plan, flatten(candidate), &contacts))
            if (std::find(known.begin(), known.end(), problem) == known.end())
                return false;
        return true;
    };
    std::vector<char> done(plan.steps.size(), 0);
    int made = 0;
    for (std::size_t r = 0; r < work.size(); ++r) {
        if (work[r].size() != 1 || done[work[r].front()])
            continue;
        const std::size_t seed = work[r].front();
        done[seed] = 1;
        const PlanStep& s = plan.steps[seed];
        if (hasChildren(plan, seed))
            continue;
        Recurrences found;
        try {
            found = findRecurrences(data.assembly, contacts, s.parts);
        } catch (const RecurrenceError&) {
            continue;
        }
        std::vector<std::size_t> rows{r};
        for (std::size_t k = 1; k < found.instances.size(); ++k) {
            const Recurrence& instance = found.instances[k];
            const auto it = index.find(instance.parts);
            if (it == index.end() || done[it->second] || hasChildren(plan, it->second))
                continue;
            const PlanStep& t = plan.steps[it->second];
            if (t.parent != s.parent ||
                !(sameMotion(s.motion, t.motion) || sameMotion(s.motion, t.motion, instance.motion.rotation)))
                continue;
            if (const std::optional<std::size_t> row = rowOf(it->second)) {
                rows.push_back(*row);
                done[it->second] = 1;
            }
        }
        if (rows.size() < 2)
            continue;
        std::sort(rows.begin(), rows.end());
        const Arrangement atFirst = moved(work, rows, rows.front(), true);
        const Arrangement atLast = moved(work, rows, rows.back() + 1, true);
        if (acceptable(atFirst)) {
            work = atFirst;
            ++made;
        } else if (acceptable(atLast)) {
            work = atLast;
            ++made;
            --r;  // the rows after the seed moved up by one: look at this row again (++r undoes a wrap)
        } else {
            // Each run of consecutive rows: merging them changes no order.
            for (std::size_t k = rows.size(); k-- > 0;) {
                std::size_t first = k;
                while (first > 0 && rows[first - 1] + 1 == rows[first])
                    --first;
                if (first < k) {
                    std::vector<std::size_t> run(rows.begin() + std::ptrdiff_t(first),
                                                 rows.begin() + std::ptrdiff_t(k + 1));
                    work = moved(work, run, run.front(), true);
                    ++made;
                }
                k = first;
            }
        }
    }
    if (groups)
        *groups = made;
    if (made == 0)
        return refused(tr("No identical steps to group."));
    return checked(data, current, work);
}

QString stepPartsLabel(const Assembly& assembly, const StepKey& parts, std::size_t planSteps)
{
    QStringList names;
    for (std::uint32_t p : parts)
        names << (p < assembly.parts.size() ? assembly.parts[p].name : QString::number(p));
    // Instances of one geometry: their count and what their names share ("washer.001" and
    // "washer.front.002" are "washer"), else the geometry's name.
    const bool oneGeometry =
        planSteps > 1 && planSteps == parts.size() && std::all_of(parts.begin(), parts.end(), [&](std::uint32_t p) {
            return p < assembly.parts.size() && assembly.parts[p].geometry == assembly.parts[parts.front()].geometry;
        });
    if (!oneGeometry)
        return names.join(QStringLiteral(", "));
    QString stem = names.front();
    for (const QString& name : names) {
        qsizetype common = 0;
        while (common < stem.size() && common < name.size() && stem[common] == name[common])
            ++common;
        stem.truncate(common);
    }
    static const QRegularExpression trailing(QStringLiteral("[\\s_#.:-]*\\d*[\\s_#.:-]*$"));
    stem.remove(trailing);
    const int geometry = assembly.parts[parts.front()].geometry;
    if (stem.isEmpty() && geometry >= 0 && std::size_t(geometry) < assembly.geometries.size())
        stem = assembly.geometries[std::size_t(geometry)].name;
    if (stem.isEmpty())
        stem = names.front();
    return tr("%1 × %2").arg(parts.size()).arg(stem);
}

std::vector<StepSheet> stepSheets(const ProjectData& data, const AuthoredSequence& sequence)
{
    std::vector<StepSheet> sheets;
    for (std::size_t r = 0; r < sequence.steps.size(); ++r) {
        const AuthoredStep& s = sequence.steps[r];
        StepSheet sheet;
        sheet.number = r + 1;
        sheet.parts = s.key;
        sheet.presented = s.presented;
        sheet.presentedCount = s.presentedCount;
        const auto annotation = data.annotations.find(s.key);
        if (annotation != data.annotations.end()) {
            sheet.title = annotation->second.title;
            sheet.notes = annotation->second.notes;
        }
        const auto tools = data.stepTools.find(s.key);
        if (tools != data.stepTools.end())
            sheet.tools = tools->second.uses;
        if (sheet.title.isEmpty())
            sheet.title = stepPartsLabel(data.assembly, s.key, s.planSteps.size());
        sheets.push_back(std::move(sheet));
    }
    return sheets;
}

}  // namespace unbolt::model
