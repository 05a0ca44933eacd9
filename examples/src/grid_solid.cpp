// GridSolid: faces between solid and empty cells, hole walls, annulus and blind caps, with
// every lattice edge split the same way on both of its faces so the result is watertight.
#include "unbolt/examples/grid_solid.h"

#include "unbolt/examples/mesh_builder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace unbolt::examples {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Triangle = std::array<std::uint32_t, 3>;

class GridMeshWriter {
public:
    explicit GridMeshWriter(Mesh& mesh) : m_mesh(mesh) {}

    std::uint32_t vertex(const Eigen::Vector3d& p)
    {
        const std::array<double, 3> key{p.x(), p.y(), p.z()};
        const auto [it, inserted] = m_index.emplace(key, std::uint32_t(m_mesh.vertices.size()));
        if (inserted)
            m_mesh.vertices.push_back(p);
        return it->second;
    }

    // Adds the triangle turned so that its normal points along `outward`.
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, const Eigen::Vector3d& outward)
    {
        const auto& pa = m_mesh.vertices[a];
        const Eigen::Vector3d n = (m_mesh.vertices[b] - pa).cross(m_mesh.vertices[c] - pa);
        if (n.dot(outward) >= 0)
            m_mesh.triangles.push_back({a, b, c});
        else
            m_mesh.triangles.push_back({a, c, b});
    }

private:
    Mesh& m_mesh;
    std::map<std::array<double, 3>, std::uint32_t> m_index;
};

}  // namespace

GridSolid::GridSolid(std::vector<double> xs, std::vector<double> ys, std::vector<double> zs, int holeSegments)
    : m_holeSegments(holeSegments)
{
    if (holeSegments < 4 || holeSegments % 4 != 0)
        throw std::logic_error("GridSolid: hole segments must be a multiple of 4");
    m_lines = {std::move(xs), std::move(ys), std::move(zs)};
    for (auto& lines : m_lines) {
        std::sort(lines.begin(), lines.end());
        // Lines computed two ways (0.03 and 0.07 - 0.04) must not leave a sliver cell.
        const double merge = 1e-9 * (lines.back() - lines.front());
        lines.erase(std::unique(lines.begin(), lines.end(), [&](double a, double b) { return b - a <= merge; }),
                    lines.end());
        if (lines.size() < 2)
            throw std::logic_error("GridSolid: each axis needs two lines");
    }
    m_cells.resize(std::size_t(cellCount(0) * cellCount(1) * cellCount(2)));
}

const GridSolid::Cell* GridSolid::cellAt(int i, int j, int k) const
{
    if (i < 0 || j < 0 || k < 0 || i >= cellCount(0) || j >= cellCount(1) || k >= cellCount(2))
        return nullptr;
    return &m_cells[std::size_t((k * cellCount(1) + j) * cellCount(0) + i)];
}

GridSolid::Cell& GridSolid::cellAt(int i, int j, int k)
{
    return m_cells[std::size_t((k * cellCount(1) + j) * cellCount(0) + i)];
}

std::array<int, 2> GridSolid::cellRange(int axis, double lo, double hi) const
{
    const auto& lines = m_lines[std::size_t(axis)];
    std::array<int, 2> range{int(lines.size()), -1};
    for (int c = 0; c + 1 < int(lines.size()); ++c) {
        const double centre = 0.5 * (lines[std::size_t(c)] + lines[std::size_t(c + 1)]);
        if (centre >= lo && centre <= hi) {
            range[0] = std::min(range[0], c);
            range[1] = std::max(range[1], c);
        }
    }
    return range;
}

void GridSolid::fill(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, bool solid)
{
    const auto rx = cellRange(0, lo.x(), hi.x());
    const auto ry = cellRange(1, lo.y(), hi.y());
    const auto rz = cellRange(2, lo.z(), hi.z());
    for (int k = rz[0]; k <= rz[1]; ++k)
        for (int j = ry[0]; j <= ry[1]; ++j)
            for (int i = rx[0]; i <= rx[1]; ++i) {
                Cell& cell = cellAt(i, j, k);
                cell.solid = solid;
                if (!solid)
                    cell.holeAxis = -1;
            }
}

void GridSolid::drill(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int axis, double radius)
{
    const std::array<std::array<int, 2>, 3> r{cellRange(0, lo.x(), hi.x()), cellRange(1, lo.y(), hi.y()),
                                              cellRange(2, lo.z(), hi.z())};
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    bool any = false;
    for (int k = r[2][0]; k <= r[2][1]; ++k)
        for (int j = r[1][0]; j <= r[1][1]; ++j)
            for (int i = r[0][0]; i <= r[0][1]; ++i) {
                Cell& cell = cellAt(i, j, k);
                if (!cell.solid)
                    throw std::logic_error("GridSolid: drilling an empty cell");
                const int idx[3] = {i, j, k};
                const double su =
                    m_lines[std::size_t(u)][std::size_t(idx[u] + 1)] - m_lines[std::size_t(u)][std::size_t(idx[u])];
                const double sv =
                    m_lines[std::size_t(v)][std::size_t(idx[v] + 1)] - m_lines[std::size_t(v)][std::size_t(idx[v])];
                if (2 * radius >= std::min(su, sv))
                    throw std::logic_error("GridSolid: hole wider than its cell");
                cell.holeAxis = axis;
                cell.holeRadius = radius;
                any = true;
            }
    if (!any)
        throw std::logic_error("GridSolid: drill region holds no cell");
}

Mesh GridSolid::build(std::string name) const
{
    Mesh mesh;
    mesh.name = std::move(name);
    GridMeshWriter writer(mesh);
    const int perSide = m_holeSegments / 4;
    const int n[3] = {cellCount(0), cellCount(1), cellCount(2)};

    // Lattice edges that bound a hole cap are split into perSide pieces, everywhere they occur.
    std::map<std::array<int, 4>, int> split;  // (axis, i, j, k of the lower end) -> pieces
    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                const Cell* cell = cellAt(i, j, k);
                if (!cell->solid || cell->holeAxis < 0)
                    continue;
                const int a = cell->holeAxis, u = (a + 1) % 3, v = (a + 2) % 3;
                for (int side = 0; side < 2; ++side) {
                    std::array<int, 3> base{i, j, k};
                    base[std::size_t(a)] += side;
                    for (int dv = 0; dv < 2; ++dv) {
                        std::array<int, 3> p = base;
                        p[std::size_t(v)] += dv;
                        split[{u, p[0], p[1], p[2]}] = perSide;
                    }
                    for (int du = 0; du < 2; ++du) {
                        std::array<int, 3> p = base;
                        p[std::size_t(u)] += du;
                        split[{v, p[0], p[1], p[2]}] = perSide;
                    }
                }
            }

    const auto latticePoint = [&](const std::array<int, 3>& p) {
        return Eigen::Vector3d(m_lines[0][std::size_t(p[0])], m_lines[1][std::size_t(p[1])],
                               m_lines[2][std::size_t(p[2])]);
    };
    // Vertex ids along the lattice edge from `from` to its neighbour along +axis.
    const auto edgePoints = [&](int axis, const std::array<int, 3>& from) {
        const auto found = split.find({axis, from[0], from[1], from[2]});
        const int pieces = found == split.end() ? 1 : found->second;
        std::array<int, 3> to = from;
        to[std::size_t(axis)] += 1;
        const Eigen::Vector3d a = latticePoint(from), b = latticePoint(to);
        std::vector<std::uint32_t> ids;
        for (int s = 0; s <= pieces; ++s) {
            Eigen::Vector3d p = a;
            p[axis] = a[axis] + (b[axis] - a[axis]) * (double(s) / pieces);
            ids.push_back(writer.vertex(s == pieces ? b : p));
        }
        return ids;
    };
    // Boundary of the face at lattice plane `plane` of axis a over cell (cu, cv): starts at the
    // (+u, +v) corner and runs counter-clockwise in (u, v).
    const auto faceLoop = [&](int a, int plane, int cu, int cv) {
        const int u = (a + 1) % 3, v = (a + 2) % 3;
        const auto corner = [&](int du, int dv) {
            std::array<int, 3> p{};
            p[std::size_t(a)] = plane;
            p[std::size_t(u)] = cu + du;
            p[std::size_t(v)] = cv + dv;
            return p;
        };
        std::vector<std::uint32_t> loop;
        const auto append = [&](std::vector<std::uint32_t> ids, bool reversed) {
            if (reversed)
                std::reverse(ids.begin(), ids.end());
            loop.insert(loop.end(), ids.begin(), ids.end() - 1);
        };
        append(edgePoints(u, corner(0, 1)), true);   // (+u,+v) -> (-u,+v)
        append(edgePoints(v, corner(0, 0)), true);   // (-u,+v) -> (-u,-v)
        append(edgePoints(u, corner(0, 0)), false);  // (-u,-v) -> (+u,-v)
        append(edgePoints(v, corner(1, 0)), false);  // (+u,-v) -> (+u,+v)
        return loop;
    };
    const auto circle = [&](int a, int plane, const std::array<int, 3>& cell, double radius) {
        const int u = (a + 1) % 3, v = (a + 2) % 3;
        const double cu = 0.5 * (m_lines[std::size_t(u)][std::size_t(cell[std::size_t(u)])] +
                                 m_lines[std::size_t(u)][std::size_t(cell[std::size_t(u)] + 1)]);
        const double cvv = 0.5 * (m_lines[std::size_t(v)][std::size_t(cell[std::size_t(v)])] +
                                  m_lines[std::size_t(v)][std::size_t(cell[std::size_t(v)] + 1)]);
        std::vector<std::uint32_t> ids;
        for (int s = 0; s < m_holeSegments; ++s) {
            const double angle = kRoundPhase + 2 * kPi * s / m_holeSegments;
            Eigen::Vector3d p;
            p[a] = m_lines[std::size_t(a)][std::size_t(plane)];
            p[u] = cu + radius * std::cos(angle);
            p[v] = cvv + radius * std::sin(angle);
            ids.push_back(writer.vertex(p));
        }
        Eigen::Vector3d centre;
        centre[a] = m_lines[std::size_t(a)][std::size_t(plane)];
        centre[u] = cu;
        centre[v] = cvv;
        return std::make_pair(ids, centre);
    };

    for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
                const Cell* cell = cellAt(i, j, k);
                if (!cell->solid)
                    continue;
                const std::array<int, 3> idx{i, j, k};
                for (int a = 0; a < 3; ++a) {
                    const int u = (a + 1) % 3, v = (a + 2) % 3;
                    for (const int s : {-1, 1}) {
                        std::array<int, 3> nb = idx;
                        nb[std::size_t(a)] += s;
                        const Cell* other = cellAt(nb[0], nb[1], nb[2]);
                        const bool otherSolid = other && other->solid;
                        const int plane = idx[std::size_t(a)] + (s > 0 ? 1 : 0);
                        Eigen::Vector3d normal = Eigen::Vector3d::Zero();
                        normal[a] = s;
                        if (cell->holeAxis == a) {
                            const auto [ring, centre] = circle(a, plane, idx, cell->holeRadius);
                            if (!otherSolid) {
                                const auto loop = faceLoop(a, plane, idx[std::size_t(u)], idx[std::size_t(v)]);
                                if (loop.size() != ring.size())
                                    throw std::logic_error("GridSolid: cap loop mismatch");
                                const std::size_t m = ring.size();
                                for (std::size_t b = 0; b < m; ++b) {
                                    const std::size_t c = (b + 1) % m;
                                    // Split along the shorter diagonal of the planar quad.
                                    const Eigen::Vector3d& p0 = mesh.vertices[loop[b]];
                                    const Eigen::Vector3d& p1 = mesh.vertices[loop[c]];
                                    const Eigen::Vector3d& p2 = mesh.vertices[ring[c]];
                                    const Eigen::Vector3d& p3 = mesh.vertices[ring[b]];
                                    const double d02 = (p2 - p0).squaredNorm();
                                    const double d13 = (p3 - p1).squaredNorm();
                                    if (d02 <= d13) {
                                        writer.triangle(loop[b], loop[c], ring[c], normal);
                                        writer.triangle(loop[b], ring[c], ring[b], normal);
                                    } else {
                                        writer.triangle(loop[b], loop[c], ring[b], normal);
                                        writer.triangle(loop[c], ring[c], ring[b], normal);
                                    }
                                }
                            } else if (other->holeAxis == a) {
                                if (other->holeRadius != cell->holeRadius)
                                    throw std::logic_error("GridSolid: stepped holes are not supported");
                            } else if (other->holeAxis < 0) {
                                const std::uint32_t c0 = writer.vertex(centre);
                                for (std::size_t b = 0; b < ring.size(); ++b)
                                    writer.triangle(c0, ring[b], ring[(b + 1) % ring.size()], -normal);
                            } else {
                                throw std::logic_error("GridSolid: crossing holes are not supported");
                            }
                            continue;
                        }
                        if (otherSolid) {
                            if (other->holeAxis == a && cell->holeAxis >= 0)
                                throw std::logic_error("GridSolid: a hole ends on a cell drilled another way");
                            continue;  // interior, or the neighbour's blind cap
                        }
                        const auto loop = faceLoop(a, plane, idx[std::size_t(u)], idx[std::size_t(v)]);
                        if (loop.size() == 4) {
                            writer.triangle(loop[0], loop[1], loop[2], normal);
                            writer.triangle(loop[0], loop[2], loop[3], normal);
                        } else {
                            Eigen::Vector3d centre = Eigen::Vector3d::Zero();
                            centre[a] = m_lines[std::size_t(a)][std::size_t(plane)];
                            centre[u] = 0.5 * (m_lines[std::size_t(u)][std::size_t(idx[std::size_t(u)])] +
                                               m_lines[std::size_t(u)][std::size_t(idx[std::size_t(u)] + 1)]);
                            centre[v] = 0.5 * (m_lines[std::size_t(v)][std::size_t(idx[std::size_t(v)])] +
                                               m_lines[std::size_t(v)][std::size_t(idx[std::size_t(v)] + 1)]);
                            const std::uint32_t c0 = writer.vertex(centre);
                            for (std::size_t b = 0; b < loop.size(); ++b)
                                writer.triangle(c0, loop[b], loop[(b + 1) % loop.size()], normal);
                        }
                    }
                }
                if (cell->holeAxis >= 0) {
                    const int a = cell->holeAxis;
                    const auto [low, lowCentre] = circle(a, idx[std::size_t(a)], idx, cell->holeRadius);
                    const auto [high, highCentre] = circle(a, idx[std::size_t(a)] + 1, idx, cell->holeRadius);
                    const std::size_t m = low.size();
                    for (std::size_t b = 0; b < m; ++b) {
                        const std::size_t c = (b + 1) % m;
                        const Eigen::Vector3d mid = 0.5 * (mesh.vertices[low[b]] + mesh.vertices[low[c]]);
                        Eigen::Vector3d inward = lowCentre - mid;
                        inward[a] = 0;
                        writer.triangle(low[b], low[c], high[c], inward);
                        writer.triangle(low[b], high[c], high[b], inward);
                    }
                }
            }
    return mesh;
}

}  // namespace unbolt::examples
