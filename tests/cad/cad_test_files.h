// Writers of B-rep files for the import tests, through Open CASCADE itself (built only with OCCT):
// a small STEP/IGES assembly with repeated instances, a colour and a nested sub-assembly, and
// BREP files of several solids.
#pragma once

#include <QString>

#include <Eigen/Core>

#include <vector>

namespace unbolt::model::test {

// The bench assembly, in mm: root "bench" holds "plate" (a 100 × 60 × 5 box at the origin,
// coloured benchColour) and two instances of the sub-assembly "bracket-assembly", the first
// moved by (10, 20, 5), the second turned 90° about +z and moved by (80, 10, 5). The
// sub-assembly holds "bracket" (a 20 × 10 × 30 box) and two "bolt"s (cylinders of radius 3 and
// height 40 along +z) at (5, 5, -10) and (15, 5, -10). In pre-order: plate, bracket, bolt,
// bolt, bracket, bolt, bolt. With `emptyProduct`, the root also holds "nothing", a product
// whose shape is an empty compound.
struct BenchOptions {
    bool emptyProduct = false;
};
inline constexpr float benchColour[3] = {0.9f, 0.5f, 0.1f};
// Writes the bench as STEP AP214 (.step/.stp) or IGES (.iges/.igs), by the path's suffix.
void writeBench(const QString& path, const BenchOptions& options = {});

// A BREP file of a compound of axis-aligned boxes (min, max corners), and with
// `unboundedFace` also a face on the infinite plane z = 0 that belongs to no solid.
struct BoxSpec {
    Eigen::Vector3d min, max;
};
void writeBrepBoxes(const QString& path, const std::vector<BoxSpec>& boxes, bool unboundedFace = false);

// A BREP file of one cylinder about +z through the origin.
void writeBrepCylinder(const QString& path, double radius, double height);

}  // namespace unbolt::model::test
