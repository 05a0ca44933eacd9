// Mesh-building toolkit for the example generators: boxes, extrusions, lathes, cups, merging and
// rigid transforms. Every function returns a closed, outward-oriented mesh (or several disjoint
// shells), so generators only have to place parts so that they touch but never overlap.
#pragma once

#include "unbolt/examples/assembly.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace unbolt::examples {

// Round features (lathes, annulus holes, grid-solid holes) put their first vertex at this angle,
// so a pin and a hole with the same segment count (a multiple of 4) have coinciding polygons in
// any axis-aligned orientation.
inline constexpr double kRoundPhase = 0.78539816339744830962;  // pi / 4

// A rigid placement x' = rotation * x + translation.
struct Pose {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();

    Pose then(const Pose& outer) const;  // outer ∘ this
    Eigen::Vector3d apply(const Eigen::Vector3d& p) const { return rotation * p + translation; }
};

Pose translation(const Eigen::Vector3d& t);
// Rotation by angle (radians) about a unit axis through the origin.
Pose rotationAbout(const Eigen::Vector3d& axis, double angle);
// Exact quarter turns (k * 90 degrees, right-handed) about the x, y or z axis: no rounding, so
// instanced parts turned by quarter turns keep their faces exactly coplanar.
Eigen::Matrix3d quarterTurnX(int k);
Eigen::Matrix3d quarterTurnY(int k);
Eigen::Matrix3d quarterTurnZ(int k);

// Axis-aligned box [lo, hi]: 8 vertices, 12 triangles.
Mesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::string name = "box");

// A simple polygon in the xy plane (either winding) extruded along z from z0 to z1; the caps are
// ear-clipped, collinear vertices are kept so that neighbouring parts can share them.
Mesh extrudePolygon(const std::vector<Eigen::Vector2d>& outline, double z0, double z1, std::string name = "prism");

// The region between an outer and an inner loop (equal vertex counts, same winding, inner inside
// outer, vertex i of each roughly at the same angle) extruded along z from z0 to z1.
Mesh extrudeAnnulus(const std::vector<Eigen::Vector2d>& outer, const std::vector<Eigen::Vector2d>& inner, double z0,
                    double z1, std::string name = "ring");

// Revolves a profile of (radius, y) points about the y axis with `segments` sides starting at
// `phase`. An open profile starts and ends on the axis (radius 0: a pole); a closed profile
// (closed = true, every radius > 0) gives a ring. A 4-segment lathe gives square cups and pockets.
Mesh lathe(const std::vector<Eigen::Vector2d>& profile, int segments, double phase = kRoundPhase, bool closed = false,
           std::string name = "lathe");

// Cylinder about the y axis from y0 to y1 (a lathe of a rectangle).
Mesh cylinderY(double radius, double y0, double y1, int segments, double phase = kRoundPhase,
               std::string name = "cylinder");

// Tube about the y axis (outer and inner radius) from y0 to y1.
Mesh tubeY(double outerRadius, double innerRadius, double y0, double y1, int segments, double phase = kRoundPhase,
           std::string name = "tube");

// Open-topped rectangular cup: outer box [lo, hi], walls `wall` thick, floor `floor` thick.
Mesh rectangularCup(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double wall, double floor,
                    std::string name = "cup");

// Loops for the extrusions (counter-clockwise in the xy plane).
std::vector<Eigen::Vector2d> circleLoop(const Eigen::Vector2d& centre, double radius, int segments,
                                        double phase = kRoundPhase);
// The rectangle [lo, hi] with `perSide` points per side (4 * perSide in all), starting at the
// corner (hi.x, hi.y) so that it pairs with circleLoop(…, 4 * perSide, pi/4).
std::vector<Eigen::Vector2d> rectangleLoop(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int perSide);
// A regular polygon with `sides` corners on a circle (corner 0 at `phase`), each side split into
// `perSide` pieces: pairs with circleLoop(…, sides * perSide, phase).
std::vector<Eigen::Vector2d> regularPolygonLoop(const Eigen::Vector2d& centre, double circumradius, int sides,
                                                int perSide, double phase = kRoundPhase);

// Every shell of each mesh, in order, as one mesh (the shells must not share vertices).
Mesh merged(const std::vector<Mesh>& meshes, std::string name);
// The mesh with every vertex moved by `pose` (a proper rotation keeps the orientation).
Mesh transformed(const Mesh& mesh, const Pose& pose);
// Flips every triangle.
void reverseOrientation(Mesh& mesh);
// Signed volume (positive for an outward-oriented closed mesh).
double signedVolume(const Mesh& mesh);
// Axis-aligned bounds of the vertices.
void meshBounds(const Mesh& mesh, Eigen::Vector3d& lo, Eigen::Vector3d& hi);

}  // namespace unbolt::examples
