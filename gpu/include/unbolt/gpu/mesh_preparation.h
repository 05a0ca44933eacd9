// Mesh preparation every later stage relies on: weld, drop degenerate triangles, orient
// consistently (outward for closed shells, cavities inward), and classify closed or open.
#pragma once

#include "unbolt/gpu/mesh.h"

#include <cstddef>

namespace unbolt::gpu {

class TriangleBvh;

struct MeshPreparationOptions {
    // Vertices closer than this fraction of the mesh's bounding-box diagonal are welded.
    double weldTolerance = 1e-7;
    // Triangles with less area than this fraction of diagonal² are degenerate.
    double degenerateAreaTolerance = 1e-14;
};

struct MeshPreparationReport {
    std::size_t inputVertices = 0;
    std::size_t inputTriangles = 0;
    std::size_t weldedVertices = 0;       // vertices merged into another one
    std::size_t nonFiniteTriangles = 0;   // dropped: a NaN or infinite coordinate
    std::size_t degenerateTriangles = 0;  // dropped: repeated vertex or (near) zero area
    std::size_t splitNeedles = 0;         // collinear slivers removed by splitting a neighbour
    std::size_t duplicateTriangles = 0;   // dropped: same three vertices as another
    std::size_t flippedTriangles = 0;     // reversed to agree with their neighbours
    std::size_t shells = 0;               // edge-connected components
    std::size_t boundaryEdges = 0;        // edges used by one triangle
    std::size_t nonManifoldEdges = 0;     // edges used by more than two triangles
    std::size_t nonOrientableShells = 0;
    bool closed = false;  // every edge shared by exactly two, consistently
};

struct PreparedMesh {
    TriangleMesh mesh;
    MeshPreparationReport report;
};

PreparedMesh prepareMesh(const TriangleMesh& input, const MeshPreparationOptions& options = {});

// Ray-parity point-in-mesh test for a closed mesh (a ray along a fixed generic direction).
bool isInsideClosedMesh(const TriangleMesh& mesh, const Eigen::Vector3d& point);
// The same test through a BVH of the mesh (the same ray, the same triangle test).
bool isInsideClosedMesh(const TriangleBvh& tree, const Eigen::Vector3d& point);

}  // namespace unbolt::gpu

namespace unbolt::gpu {

// True when every edge is shared by exactly two triangles traversing it in opposite directions.
bool isClosedManifold(const TriangleMesh& mesh);

}  // namespace unbolt::gpu
