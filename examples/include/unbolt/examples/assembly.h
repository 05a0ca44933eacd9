// In-memory example assemblies with known answers, built by the generators of examples.h.
// Plain data only (C++20 and Eigen): the GPU machine builds these without Qt or assimp.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace unbolt::examples {

// A closed, consistently outward-oriented (counter-clockwise seen from outside) triangle mesh
// in the part's local frame. It may hold several disjoint shells; shells never share vertices.
struct Mesh {
    std::string name;
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

// One placed part: x_world = rotation * x_local + translation (rotation proper, det = +1).
struct Part {
    std::string name;
    int mesh = -1;  // index into Assembly::meshes; parts may share a mesh
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    std::array<float, 4> colour{0.7f, 0.7f, 0.7f, 1.0f};  // linear RGBA
    std::string group;                                    // optional sub-assembly path ("frame/left"), "" for top level
};

// A removal that a naive peel may choose and that would leave `floating` unsupported.
struct FloatingRemoval {
    std::vector<int> removed;
    std::vector<int> floating;
};

// A part that local (contact-only) blocking calls free along `direction` although another,
// non-touching part blocks that straight motion globally.
struct LocallyFreeGloballyBlocked {
    int part = -1;
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
    std::vector<int> globalBlockers;
};

// The documented facts of a generated assembly. Part indices refer to Assembly::parts.
struct Facts {
    int partCount = 0;
    int uniqueMeshCount = 0;
    std::vector<std::array<int, 2>> contacts;           // pairs i < j touching by construction
    std::vector<int> needsDualMove;                     // parts with no free straight removal
                                                        // that a two-step translation frees
    std::vector<std::array<int, 2>> interlockingPairs;  // pairs no translation separates
    std::vector<FloatingRemoval> floatingRemovals;
    std::vector<LocallyFreeGloballyBlocked> locallyFreeGloballyBlocked;
    std::vector<std::vector<int>> recurringGroups;      // generated repeats of constellations:
                                                        // groups with the same sequence of meshes
                                                        // repeat one constellation (same relative
                                                        // transforms, member by member)
    int basePart = -1;                                  // the natural base (the ground part)
    Eigen::Vector3d bboxMin = Eigen::Vector3d::Zero();  // world bounding box of all parts
    Eigen::Vector3d bboxMax = Eigen::Vector3d::Zero();
};

struct Assembly {
    std::string kind;
    std::string units = "m";
    Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    std::vector<Mesh> meshes;
    std::vector<Part> parts;
    Facts facts;
};

}  // namespace unbolt::examples
