// Geometric oracles for the example-assembly tests: mesh validity (closed, 2-manifold, oriented),
// distances between placed parts, robust point-in-mesh and surface-crossing tests.
#pragma once

#include "unbolt/examples/assembly.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace unbolt::examples::test {

struct MeshReport {
    bool closedManifold = true;  // every directed edge once, its reverse once
    bool consistentlyOriented = true;
    int degenerateTriangles = 0;
    int unusedVertices = 0;
    int shells = 0;
    double minShellVolume = 0;  // smallest signed shell volume
    std::string problem;        // first problem found, for messages
};

MeshReport inspectMesh(const examples::Mesh& mesh);

// A part's triangles in world coordinates with bounds.
struct PlacedPart {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<std::array<std::uint32_t, 2>> edges;  // unique undirected edges
    std::vector<Eigen::Vector3d> triangleLo, triangleHi;
    Eigen::Vector3d lo, hi;
    // For rays along each axis: triangles binned on a grid over the two other axes, in
    // coordinates relative to lo (so moving the part keeps the bins valid).
    struct AxisBins {
        int size = 1;
        double cellU = 1, cellV = 1;
        std::vector<std::vector<std::uint32_t>> cells;
    };
    std::array<AxisBins, 3> bins;
};

std::vector<PlacedPart> placeParts(const examples::Assembly& assembly);
std::vector<PlacedPart> placeParts(const examples::Assembly& assembly, const std::vector<Eigen::Vector3d>& offsets);

bool boxesOverlap(const PlacedPart& a, const PlacedPart& b, double margin);

// True iff some triangle of a and some triangle of b come within `distance`.
bool comeWithin(const PlacedPart& a, const PlacedPart& b, double distance);

// True iff a and b interpenetrate by more than `tolerance`: a vertex of one strictly inside the
// other (farther than tolerance from its surface), or an edge of one crossing a face of the other
// transversally (both ends farther than tolerance from the face's plane, crossing point inside).
bool interpenetrate(const PlacedPart& a, const PlacedPart& b, double tolerance);

// Moves a part rigidly by `offset`.
PlacedPart moved(const PlacedPart& part, const Eigen::Vector3d& offset);

double modelDiagonal(const examples::Assembly& assembly);

}  // namespace unbolt::examples::test
