// Generated examples as assemblies.
#include "unbolt/model/example_assembly.h"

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
        assembly.geometries.push_back({QString::fromStdString(mesh.name), std::move(prepared.mesh), prepared.report});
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

}  // namespace unbolt::model
