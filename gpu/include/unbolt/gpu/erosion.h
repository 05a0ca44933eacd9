// Erosion by ε (DESIGN.md §2): every vertex moves inward so that each of its distinct face
// planes moves by at least ε (a mitered offset), then the result is verified. A vertex that no
// inward move exists for stays where it is.
#pragma once

#include "unbolt/gpu/mesh.h"

#include <string>
#include <vector>

namespace unbolt::gpu {

struct ErosionOptions {
    double epsilon = 0;
    // Face normals closer than this angle (radians) at a vertex count as one plane.
    double planeAngleTolerance = 1e-5;
    bool checkSelfIntersection = true;
};

enum class ErosionStatus {
    Eroded,                 // verified: every face moved ≥ ε (but at kept vertices), nothing inverted or crossing
    NeedsVolumetricRepair,  // open or non-manifold input: model/ repairs it volumetrically
    Failed,                 // the offset does not exist or folds over (thinner than 2ε)
};

struct ErosionReport {
    ErosionStatus status = ErosionStatus::Eroded;
    double epsilon = 0;
    // No inward move satisfies all their planes (saddles): kept in place, so their faces move
    // less than ε there, never outward; the result still lies inside the part.
    std::size_t infeasibleVertices = 0;
    std::size_t facesBelowEpsilon = 0;  // triangles whose plane moved less than ε somewhere
    std::size_t bentPlanarFaces = 0;    // multi-triangle flat faces that did not stay flat
    std::size_t invertedTriangles = 0;  // normal turned around: locally thinner than 2ε
    std::size_t selfIntersections = 0;  // pairs of non-adjacent triangles that cross
    double minimumFaceOffset = 0;       // smallest inward move of a face plane at a vertex
    bool thinnerThanTwoEpsilon = false;
    std::string problem;  // one line when status is not Eroded
};

struct ErodedMesh {
    TriangleMesh mesh;  // same topology as the input, vertices moved
    ErosionReport report;
};

// `mesh` must come from prepareMesh(); open meshes are returned unchanged and flagged.
ErodedMesh erodeMesh(const TriangleMesh& mesh, bool closed, const ErosionOptions& options);

// Groups triangles into planar faces: edge-connected, same normal within `angleTolerance`,
// same plane within `distanceTolerance`. Returns a face id per triangle.
std::vector<std::uint32_t> planarFaces(const TriangleMesh& mesh, double angleTolerance, double distanceTolerance);

// The vertex displacement d with minimal |d| such that n·d ≤ −ε for every plane normal n
// (unit vectors): exact miter for up to three independent planes, least squares where that
// already satisfies the rest, else the minimum-norm point of the inequality system. Returns
// false when the system is infeasible.
bool miteredDisplacement(const std::vector<Eigen::Vector3d>& normals, double epsilon, Eigen::Vector3d& d);

}  // namespace unbolt::gpu

namespace unbolt::gpu {

// How the default ε is chosen (DESIGN.md §4): a fraction of the assembly diagonal, raised to
// cover the tessellation sagitta of curved regions, capped per part by its own thickness.
struct ErosionDefaults {
    double relativeToDiagonal = 1e-4;
    double sagittaFactor = 1.5;
    double curvedAngleLimit = 0.6;  // radians: sharper edges are features, not tessellation
    double partCapFraction = 0.1;   // ε of a part ≤ this fraction of its smallest extent
    double wallCapFraction = 0.25;  // … and ≤ this fraction of its wall thickness
    double wallPercentile = 0.05;   // the share of the surface (by area) allowed to be thinner
};

// Largest sagitta estimate chord·θ/8 over edges whose dihedral angle θ is below the limit,
// the chord being the adjacent triangles' width across the edge.
double tessellationSagitta(const TriangleMesh& mesh, double curvedAngleLimit);

// The assembly-wide ε: max(relative·diagonal, factor·max sagitta of the geometries).
double defaultEpsilon(double assemblyDiagonal, const std::vector<const TriangleMesh*>& geometries,
                      const ErosionDefaults& defaults = {});

// The distance across the solid below which `percentile` of the surface lies (by area),
// measured from face centres along the inward normal to the surface beyond: the thickness of a
// housing's walls, which its principal extents do not see. Infinity when no ray meets the mesh.
// `closed`: a closed, outward-oriented mesh (prepareMesh).
double wallThickness(const TriangleMesh& closed, double percentile);

// The per-part cap: the fractions of the geometry's smallest principal extent and of its wall
// thickness, whichever is smaller (so that the eroded walls keep half their thickness).
double epsilonCap(const TriangleMesh& mesh, const ErosionDefaults& defaults = {});

// The ε a part's own tessellation needs (factor × its sagitta): a pin and a hole of equal nominal
// size overlap by the concave side's sagitta, which that side's erosion must cover.
double ownEpsilon(const TriangleMesh& mesh, const ErosionDefaults& defaults = {});

}  // namespace unbolt::gpu
