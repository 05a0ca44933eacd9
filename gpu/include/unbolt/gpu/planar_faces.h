// Planar faces of a tessellated geometry: edge-connected triangles of one plane (DESIGN.md §3).
// Tied pairs of such faces (antiparallel after the catalog rotation) would make the convolution
// quadratic in their triangle counts; generatePrimitives() replaces all their feature pairs by
// a cover of the faces' planar Minkowski sum built from boundaries and one copy of each face,
// and the flat edges inside a face take no part in edge–edge pairs.
#pragma once

#include "unbolt/gpu/mesh.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace unbolt::gpu {

struct EdgeFeature;

struct PlanarFace {
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();    // unit, outward (the seed triangle's)
    std::vector<std::uint32_t> triangles;                // ascending
    std::vector<std::uint32_t> vertices;                 // ascending, unique
    std::vector<std::array<std::uint32_t, 2>> boundary;  // edges with one side off the face
    // One vertex on each connected component of the boundary.
    std::vector<std::uint32_t> boundaryComponents;
};

inline constexpr std::uint32_t kNoPlanarFace = 0xffffffffu;

struct PlanarFaces {
    // Faces of at least two triangles; a triangle in none of them is kNoPlanarFace.
    std::vector<PlanarFace> faces;
    std::vector<std::uint32_t> faceOfTriangle;
    // Per edge of the geometry: both sides in one face. Such a flat edge is no edge of the
    // polyhedron: its edge–edge pairs lie inside what the face's FV and VF pairs and the
    // face's boundary edges already give, so generatePrimitives() never pairs it.
    std::vector<char> interiorEdge;
};

// Flatness: every triangle's normal within kAngle (radians) of the seed's and every vertex
// within kAngle·(the mesh's bounding-box diagonal) of the seed's plane.
inline constexpr double kPlanarFaceAngle = 1e-10;

PlanarFaces findPlanarFaces(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& faceNormals,
                            const std::vector<EdgeFeature>& edges);

}  // namespace unbolt::gpu
