// A solid assembled from the cells of a rectilinear grid, some of them drilled with a round hole
// along a grid axis: plates with bolt holes, blind tapped holes, pockets, hollow covers and
// sockets all come out as one closed, outward-oriented, watertight mesh.
#pragma once

#include "unbolt/examples/assembly.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace unbolt::examples {

class GridSolid {
public:
    // Cell boundaries per axis (sorted and deduplicated here). Hole polygons have
    // holeSegments sides (a multiple of 4) starting at kRoundPhase in the plane of the two
    // other axes, taken in cyclic order (axis y: z then x), so they match lathe(…) pins.
    GridSolid(std::vector<double> xs, std::vector<double> ys, std::vector<double> zs, int holeSegments = 16);

    // Sets the cells whose centres lie in the box [lo, hi] solid or empty (all start empty).
    void fill(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, bool solid = true);
    // Drills a hole of `radius` along `axis` (0, 1, 2) through the solid cells whose centres lie
    // in [lo, hi]; each such cell must be centred on the hole axis: put grid lines at
    // centre ± half-width. The hole is open where it meets an empty cell and blind where it
    // meets a solid undrilled one.
    void drill(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int axis, double radius);

    Mesh build(std::string name) const;

    int cellCount(int axis) const { return int(m_lines[std::size_t(axis)].size()) - 1; }

private:
    struct Cell {
        bool solid = false;
        int holeAxis = -1;
        double holeRadius = 0;
    };

    const Cell* cellAt(int i, int j, int k) const;  // nullptr outside the grid
    Cell& cellAt(int i, int j, int k);
    std::array<int, 2> cellRange(int axis, double lo, double hi) const;

    std::array<std::vector<double>, 3> m_lines;
    std::vector<Cell> m_cells;
    int m_holeSegments;
};

}  // namespace unbolt::examples
