// Generated examples as blocking scenes, for benchmarks that run without Qt or assimp.
#pragma once

#include "unbolt/examples/assembly.h"
#include "unbolt/examples/generators.h"
#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/scene.h"

#include <cstdlib>
#include <string>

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

// Example parameters written NAME=VALUE,NAME=VALUE (the text after KIND: of a --case).
inline examples::Parameters exampleParameters(const std::string& text)
{
    examples::Parameters parameters;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t comma = text.find(',', start);
        const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const std::size_t equals = item.find('=');
        if (equals != std::string::npos)
            parameters[item.substr(0, equals)] = std::atof(item.c_str() + equals + 1);
        start = comma == std::string::npos ? text.size() : comma + 1;
    }
    return parameters;
}

}  // namespace unbolt::bench
