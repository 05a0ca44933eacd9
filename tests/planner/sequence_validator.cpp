// The sequence validator (see sequence_validator.h).
#include "sequence_validator.h"

#include "agreement.h"

#include <algorithm>
#include <sstream>

namespace unbolt::planner_tests {
namespace {

std::string list(const std::vector<std::uint32_t>& parts)
{
    std::ostringstream out;
    out << '{';
    for (std::size_t i = 0; i < parts.size(); ++i)
        out << (i ? ", " : "") << parts[i];
    out << '}';
    return out.str();
}

// Component id per part of `inside` (−1 elsewhere).
std::vector<int> components(const gpu::ContactGraph& contacts, const std::vector<char>& inside)
{
    std::vector<int> id(inside.size(), -1);
    int next = 0;
    for (std::uint32_t seed = 0; seed < inside.size(); ++seed) {
        if (!inside[seed] || id[seed] >= 0)
            continue;
        std::vector<std::uint32_t> stack{seed};
        id[seed] = next;
        while (!stack.empty()) {
            const std::uint32_t p = stack.back();
            stack.pop_back();
            for (std::uint32_t q : contacts.neighbours[p])
                if (inside[q] && id[q] < 0) {
                    id[q] = next;
                    stack.push_back(q);
                }
        }
        ++next;
    }
    return id;
}

}  // namespace

std::string ValidationReport::summary() const
{
    std::ostringstream out;
    out << collisions.size() << " collisions, " << floating.size() << " floating, " << malformed.size()
        << " malformed (" << checkedPairs << " oracle checks)";
    for (const auto* group : {&collisions, &floating, &malformed})
        for (std::size_t i = 0; i < group->size() && i < 8; ++i)
            out << "\n  " << (*group)[i];
    return out.str();
}

SequenceValidator::SequenceValidator(const gpu::Scene& scene, const gpu::BlockingModel& model)
    : m_scene(&scene), m_model(&model), m_solids(oracle::placedSolids(scene, model))
{
    gpu::ContactOptions options;
    options.delta = model.contactDelta;
    m_contacts = gpu::buildContactGraph(scene, options);
}

const oracle::OracleSolid& SequenceValidator::solid(std::uint32_t part, const Eigen::Vector3d& offset) const
{
    if (offset.isZero(0))
        return m_solids[part];
    const auto key = std::make_pair(part, std::array<double, 3>{offset.x(), offset.y(), offset.z()});
    auto it = m_displaced.find(key);
    if (it == m_displaced.end()) {
        const gpu::ScenePart& p = m_scene->parts[part];
        it = m_displaced
                 .emplace(key, oracle::OracleSolid(oracle::placeMesh(m_model->geometries[p.geometry].mesh, p.rotation,
                                                                     p.translation + offset)))
                 .first;
    }
    return it->second;
}

ValidationReport SequenceValidator::validate(const model::PlanResult& result) const
{
    ValidationReport report;
    const std::size_t n = m_scene->parts.size();
    // Parts already moved within each sub-assembly (by the step that separated it; −1: top).
    std::map<int, std::vector<char>> moved;
    for (std::size_t i = 0; i < result.steps.size(); ++i) {
        const model::PlanStep& step = result.steps[i];
        std::vector<char> context(n, 0);
        if (step.parent < 0) {
            std::fill(context.begin(), context.end(), 1);
        } else if (std::size_t(step.parent) < i) {
            for (std::uint32_t p : result.steps[std::size_t(step.parent)].parts)
                context[p] = 1;
        } else {
            report.malformed.push_back("step " + std::to_string(i) + " names a later parent step");
            continue;
        }
        std::vector<char>& done = moved.try_emplace(step.parent, std::vector<char>(n, 0)).first->second;
        std::vector<char> present(n, 0), before(n, 0);
        for (std::size_t p = 0; p < n; ++p)
            before[p] = context[p] && !done[p];
        bool bad = step.parts.empty();
        for (std::uint32_t p : step.parts)
            if (p >= n || !before[p])
                bad = true;
        if (bad) {
            report.malformed.push_back("step " + std::to_string(i) + " moves " + list(step.parts) +
                                       ", not all of them still in place in its sub-assembly");
            continue;
        }
        present = before;
        for (std::uint32_t p : step.parts)
            present[p] = 0;

        // Collisions along the recorded motion, segment by segment.
        for (std::uint32_t m : step.parts) {
            Eigen::Vector3d offset = Eigen::Vector3d::Zero();
            for (std::size_t k = 0; k < step.motion.segments.size(); ++k) {
                const gpu::PathSegment& segment = step.motion.segments[k];
                const Eigen::Vector3d d = segment.direction.normalized();
                const oracle::OracleSolid& moving = solid(m, offset);
                for (std::uint32_t q = 0; q < n; ++q) {
                    if (!present[q])
                        continue;
                    ++report.checkedPairs;
                    const oracle::Witness w = oracle::translationCollision(moving, m_solids[q], d, segment.length);
                    if (w)
                        report.collisions.push_back("step " + std::to_string(i) + ": part " + std::to_string(m) +
                                                    " segment " + std::to_string(k) + " meets part " +
                                                    std::to_string(q) + ": " + oracle::describe(w));
                }
                if (std::isfinite(segment.length))
                    offset += segment.length * d;
            }
        }
        // Floating: every component of `before` that held a moving part must stay in one piece.
        const std::vector<int> was = components(m_contacts, before);
        const std::vector<int> now = components(m_contacts, present);
        std::map<int, std::vector<int>> pieces;
        for (std::size_t p = 0; p < n; ++p)
            if (present[p]) {
                auto& v = pieces[was[p]];
                if (std::find(v.begin(), v.end(), now[p]) == v.end())
                    v.push_back(now[p]);
            }
        for (std::uint32_t m : step.parts) {
            auto it = pieces.find(was[m]);
            if (it != pieces.end() && it->second.size() > 1) {
                report.floating.push_back("step " + std::to_string(i) + " (" + list(step.parts) +
                                          ") splits what remains into " + std::to_string(it->second.size()) +
                                          " pieces");
                it->second.resize(1);  // report once
            }
        }
        for (std::uint32_t p : step.parts)
            done[p] = 1;
    }
    return report;
}

}  // namespace unbolt::planner_tests
