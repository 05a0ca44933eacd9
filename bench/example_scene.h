// Generated examples as blocking scenes, for benchmarks that run without Qt or assimp.
#pragma once

#include "unbolt/examples/assembly.h"
#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/scene.h"

namespace unbolt::bench {

inline gpu::Scene sceneFromExample(const examples::Assembly& example)
{
    gpu::Scene scene;
    for (const examples::Mesh& mesh : example.meshes) {
        gpu::TriangleMesh input;
        input.vertices = mesh.vertices;
        input.triangles.assign(mesh.triangles.begin(), mesh.triangles.end());
        scene.geometries.push_back(gpu::prepareMesh(input).mesh);
    }
    for (const examples::Part& part : example.parts)
        scene.parts.push_back({std::uint32_t(part.mesh), part.rotation, part.translation});
    return scene;
}

}  // namespace unbolt::bench
