// Everything the C-space obstacles of one geometry are built from: the eroded mesh, its face
// normals, its edges with their in-face directions and convexity, vertex neighbourhoods, the
// principal frame, a bounding sphere and the Gauss-map index of its features.
#pragma once

#include "unbolt/gpu/erosion.h"
#include "unbolt/gpu/planar_faces.h"
#include "unbolt/gpu/principal_frame.h"
#include "unbolt/gpu/solid_core.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace unbolt::gpu {

class GaussMapIndex;

inline constexpr std::uint32_t kNoFace = 0xffffffffu;

struct EdgeFeature {
    std::uint32_t v0 = 0, v1 = 0;
    std::uint32_t faces[2] = {kNoFace, kNoFace};  // the first two adjacent triangles
    // Unit directions in each adjacent face, perpendicular to the edge, pointing into the face.
    Eigen::Vector3d inFace[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    bool reflex = false;     // the faces meet at an interior angle above 180°
    bool irregular = false;  // a boundary or non-manifold edge (not exactly two faces)
};

struct PreparedGeometry {
    TriangleMesh mesh;                         // eroded (or the input when not eroded)
    std::vector<Eigen::Vector3d> faceNormals;  // unit, outward
    std::vector<EdgeFeature> edges;
    std::vector<std::vector<std::uint32_t>> neighbours;  // vertex → adjacent vertices
    std::vector<char> irregularVertex;                   // touches a boundary or non-manifold edge
    PrincipalFrame frame;                                // of the uneroded geometry
    ErosionReport erosion;
    bool closed = false;
    Eigen::Vector3d boundingCentre = Eigen::Vector3d::Zero();  // sphere around the eroded mesh
    double boundingRadius = 0;
    PlanarFaces planarFaces;      // tied coplanar triangles, grouped (DESIGN.md §3)
    std::optional<CoreBox> core;  // inside the eroded mesh; closed meshes only
    // Built once by prepareGeometry() for generatePrimitives(); shared by copies (immutable).
    std::shared_ptr<const GaussMapIndex> gaussMap;
};

// Erodes `mesh` (from prepareMesh) by `epsilon` (0: no erosion) and derives its features.
PreparedGeometry prepareGeometry(const TriangleMesh& mesh, bool closed, double epsilon);

}  // namespace unbolt::gpu
