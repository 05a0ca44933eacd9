// AssemblyBuilder, part names and parameter resolution.
#include "assembly_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace unbolt::examples {

std::string numbered(std::string_view stem, int number)
{
    char digits[16];
    std::snprintf(digits, sizeof digits, "%03d", number);
    return std::string(stem) + "." + digits;
}

AssemblyBuilder::AssemblyBuilder(std::string kind)
{
    m_assembly.kind = std::move(kind);
}

int AssemblyBuilder::addMesh(Mesh mesh)
{
    m_assembly.meshes.push_back(std::move(mesh));
    return int(m_assembly.meshes.size()) - 1;
}

int AssemblyBuilder::addPart(std::string name, int mesh, const Pose& pose, const Colour& colour, std::string group)
{
    Part part;
    part.name = std::move(name);
    part.mesh = mesh;
    part.rotation = pose.rotation;
    part.translation = pose.translation;
    part.colour = colour;
    part.group = std::move(group);
    m_assembly.parts.push_back(std::move(part));
    return int(m_assembly.parts.size()) - 1;
}

void AssemblyBuilder::addContact(int a, int b)
{
    if (a == b)
        return;
    m_assembly.facts.contacts.push_back({std::min(a, b), std::max(a, b)});
}

void AssemblyBuilder::scaleAll(double factor)
{
    if (factor == 1.0)
        return;
    for (auto& mesh : m_assembly.meshes)
        for (auto& v : mesh.vertices)
            v *= factor;
    for (auto& part : m_assembly.parts)
        part.translation *= factor;
}

Assembly AssemblyBuilder::finish()
{
    Facts& facts = m_assembly.facts;
    auto& contacts = facts.contacts;
    std::sort(contacts.begin(), contacts.end());
    contacts.erase(std::unique(contacts.begin(), contacts.end()), contacts.end());
    facts.partCount = int(m_assembly.parts.size());
    std::vector<bool> used(m_assembly.meshes.size(), false);
    for (const auto& part : m_assembly.parts)
        used[std::size_t(part.mesh)] = true;
    facts.uniqueMeshCount = int(std::count(used.begin(), used.end(), true));
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (const auto& part : m_assembly.parts)
        for (const auto& v : m_assembly.meshes[std::size_t(part.mesh)].vertices) {
            const Eigen::Vector3d w = part.rotation * v + part.translation;
            lo = lo.cwiseMin(w);
            hi = hi.cwiseMax(w);
        }
    facts.bboxMin = lo;
    facts.bboxMax = hi;
    return std::move(m_assembly);
}

ResolvedParameters::ResolvedParameters(const GeneratorSpec& spec, const Parameters& given)
{
    for (const auto& [name, value] : given) {
        const auto found = std::find_if(spec.parameters.begin(), spec.parameters.end(),
                                        [&](const ParameterSpec& p) { return p.name == name; });
        if (found == spec.parameters.end())
            throw GeneratorError("generator '" + spec.kind + "' has no parameter '" + name + "'");
        if (!std::isfinite(value) || value < found->minValue || value > found->maxValue)
            throw GeneratorError("parameter '" + name + "' of '" + spec.kind + "' is out of range");
        if (found->integer && value != std::floor(value))
            throw GeneratorError("parameter '" + name + "' of '" + spec.kind + "' must be an integer");
    }
    for (const auto& p : spec.parameters) {
        const auto found = given.find(p.name);
        m_values[p.name] = found == given.end() ? p.defaultValue : found->second;
    }
}

double ResolvedParameters::value(std::string_view name) const
{
    const auto found = m_values.find(name);
    if (found == m_values.end())
        throw std::logic_error("undeclared generator parameter");
    return found->second;
}

}  // namespace unbolt::examples
