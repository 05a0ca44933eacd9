// What the viewport uploads once per geometry: vertices with normals that are smooth across
// shallow angles and split at creases, the triangles, and the feature edges (creases by
// dihedral angle, open boundaries and non-manifold edges) drawn as lines. Plain CPU data, no GL.
#pragma once

#include "unbolt/gpu/mesh.h"

#include <cstdint>
#include <vector>

namespace unbolt::views {

struct RenderVertex {
    float position[3];
    float normal[3];
};

struct RenderMesh {
    std::vector<RenderVertex> vertices;
    std::vector<std::uint32_t> triangles;  // three indices into vertices a triangle
    std::vector<std::uint32_t> edges;      // two indices into vertices a feature edge
};

// Faces meeting at more than this angle show an edge and a crease in the shading; below it a
// tessellated curved surface (a cylinder of 16 or more facets) reads smooth.
constexpr double kDefaultFeatureAngleDegrees = 35.0;

RenderMesh buildRenderMesh(const gpu::TriangleMesh& mesh, double featureAngleDegrees = kDefaultFeatureAngleDegrees);

}  // namespace unbolt::views
