// Generated examples as assemblies.
#include "unbolt/model/example_assembly.h"

#include <algorithm>

namespace unbolt::model {

Assembly assemblyFromExample(const examples::Assembly& example)
{
    Assembly assembly;
    assembly.format = QStringLiteral("generated");
    assembly.sourcePath = QString::fromStdString(example.kind);
    assembly.units = QString::fromStdString(example.units);
    assembly.up = example.up;
    for (const examples::Mesh& mesh : example.meshes) {
        gpu::TriangleMesh input;
        input.vertices = mesh.vertices;
        input.triangles.assign(mesh.triangles.begin(), mesh.triangles.end());
        gpu::PreparedMesh prepared = gpu::prepareMesh(input);
        Geometry& geometry = assembly.geometries.emplace_back();
        geometry.name = QString::fromStdString(mesh.name);
        geometry.mesh = std::move(prepared.mesh);
        geometry.preparation = prepared.report;
    }
    for (const examples::Part& source : example.parts) {
        Part part;
        part.name = QString::fromStdString(source.name);
        part.nodePath =
            source.group.empty() ? part.name : QString::fromStdString(source.group) + QLatin1Char('/') + part.name;
        part.geometry = source.mesh;
        part.transform.rotation = source.rotation;
        part.transform.translation = source.translation;
        part.colour = source.colour;
        assembly.parts.push_back(std::move(part));
    }
    return assembly;
}

gpu::ContactGraph documentedContacts(const examples::Assembly& example)
{
    gpu::ContactGraph graph;
    graph.partCount = example.parts.size();
    graph.neighbours.resize(example.parts.size());
    std::vector<std::array<int, 2>> pairs = example.facts.contacts;
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    for (const auto& [a, b] : pairs) {
        graph.contacts.push_back({std::uint32_t(a), std::uint32_t(b), 0, 0, {}});
        graph.neighbours[std::size_t(a)].push_back(std::uint32_t(b));
        graph.neighbours[std::size_t(b)].push_back(std::uint32_t(a));
    }
    for (std::vector<std::uint32_t>& list : graph.neighbours)
        std::sort(list.begin(), list.end());
    return graph;
}

}  // namespace unbolt::model
