// The sampled motions of DESIGN.md §4. Broad: a cube map of 6 × r × r pixel centres,
// d = normalize(F·(u, v, 1)), where opposite faces use negated bases so that the antipode of a
// pixel is the same pixel on the opposite face. Dense: gnomonic cones around the principal
// directions. Dual: midpoints along one principal direction, then a perpendicular one.
// Plain arithmetic, so the CUDA backend can lay out its samples identically.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace unbolt::gpu {

class CubeMapSampler {
public:
    explicit CubeMapSampler(int resolution = 45);  // 0: no broad samples (broad sampling off)

    int resolution() const { return m_resolution; }
    std::uint32_t sampleCount() const { return std::uint32_t(6 * m_resolution * m_resolution); }

    // Sample index = face·r² + row·r + column.
    Eigen::Vector3d direction(std::uint32_t sample) const { return m_directions[sample]; }
    const std::vector<Eigen::Vector3d>& directions() const { return m_directions; }
    // The same pixel on the opposite face: direction(antipode(s)) == −direction(s).
    std::uint32_t antipode(std::uint32_t sample) const
    {
        const std::uint32_t perFace = std::uint32_t(m_resolution * m_resolution);
        const std::uint32_t face = sample / perFace;
        return (face ^ 1u) * perFace + sample % perFace;
    }
    // The sample whose direction is nearest to `d` (the pixel d falls in).
    std::uint32_t nearest(const Eigen::Vector3d& d) const;

    // Samples whose direction lies within `halfAngle` of the unit `axis` (conservatively: a
    // few more may come back, never fewer). halfAngle ≥ π returns every sample.
    void samplesInCone(const Eigen::Vector3d& axis, double halfAngle, std::vector<std::uint32_t>& out) const;

    // Face basis F = (U, V, N) as columns.
    static Eigen::Matrix3d faceBasis(int face);

private:
    int m_resolution;
    std::vector<Eigen::Vector3d> m_directions;
};

// The principal directions of a unit (a part or a fused group) in the world frame: columns
// e1, e2, e3 (right-handed) and the unit's vertex extent along each.
struct MotionAxes {
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    Eigen::Vector3d extent = Eigen::Vector3d::Zero();

    // Principal direction K in 0–5: +e1, −e1, +e2, −e2, +e3, −e3 (DESIGN.md §7).
    Eigen::Vector3d direction(int k) const { return (k % 2 == 0 ? 1.0 : -1.0) * axes.col(k / 2); }
    // The cone's tangent basis (p, q) for direction K: p = e_{i+1}, q = direction(K) × p.
    Eigen::Vector3d tangentU(int k) const { return axes.col((k / 2 + 1) % 3); }
    Eigen::Vector3d tangentV(int k) const { return (k % 2 == 0 ? 1.0 : -1.0) * axes.col((k / 2 + 2) % 3); }
};

// Dense samples around one axis: an r × r grid of cell centres over the square
// [−tan α, tan α]² of the axis's tangent plane (u along tangentU, v along tangentV), cells with
// u² + v² > tan² α (outside the cone) absent; direction = normalize(axis + u·p + v·q).
// Sample ids number the kept cells in row-major order (row = v index, column = u index). With
// r odd the centre cell ((r−1)/2, (r−1)/2) has u = v = 0: that sample is the axis itself.
class ConeSampler {
public:
    explicit ConeSampler(int resolution = 33, double halfAngle = 2.0 * M_PI / 180.0);

    int resolution() const { return m_resolution; }
    double halfAngle() const { return m_halfAngle; }
    std::uint32_t sampleCount() const { return std::uint32_t(m_cells.size()); }
    std::uint32_t gridCell(std::uint32_t sample) const { return m_cells[sample]; }  // row·r + column
    // Tangent-plane coordinates (u, v) of a sample.
    double u(std::uint32_t sample) const { return m_u[sample]; }
    double v(std::uint32_t sample) const { return m_v[sample]; }
    const std::vector<double>& uValues() const { return m_u; }
    const std::vector<double>& vValues() const { return m_v; }
    // The sample at the axis (r odd), else the one nearest to it.
    std::uint32_t centre() const { return m_byDistance.empty() ? 0 : m_byDistance.front(); }
    // Samples ordered by distance from the axis (u² + v²), ties by id: the motion preference.
    const std::vector<std::uint32_t>& byDistance() const { return m_byDistance; }

    Eigen::Vector3d direction(const MotionAxes& axes, int k, std::uint32_t sample) const
    {
        if (m_u[sample] == 0 && m_v[sample] == 0)
            return axes.direction(k);
        return (axes.direction(k) + m_u[sample] * axes.tangentU(k) + m_v[sample] * axes.tangentV(k)).normalized();
    }

private:
    int m_resolution;
    double m_halfAngle;
    std::vector<std::uint32_t> m_cells;
    std::vector<double> m_u, m_v;
    std::vector<std::uint32_t> m_byDistance;
};

// Dual translations: 24 ordered pairs (Kα, Kβ) of perpendicular principal directions, pair
// index j = 4·Kα + (rank of Kβ among the four directions perpendicular to Kα, ascending), and
// N midpoints m_i = s_i·vα per pair. Dual sample id = j·N + i.
inline constexpr int kDualPairs = 24;
inline int dualPairIndex(int axisA, int axisB)
{
    const int rank = axisB - (axisB / 2 > axisA / 2 ? 2 : 0);
    return 4 * axisA + rank;
}
inline std::array<int, 2> dualPairAxes(int pair)
{
    const int axisA = pair / 4, rank = pair % 4;
    return {axisA, rank + (rank / 2 >= axisA / 2 ? 2 : 0)};
}
inline bool perpendicularAxes(int axisA, int axisB)
{
    return axisA >= 0 && axisA < 6 && axisB >= 0 && axisB < 6 && axisA / 2 != axisB / 2;
}

// Midpoint distance s_i (0 ≤ i < N) along vα: h = ⌊N/2⌋ of them evenly over the unit's own
// extent L along vα, s_i = (i+1)·L/h for i < h (where pockets are); the rest evenly from L up
// to the assembly's bounding-sphere diameter D, s_i = L + (i−h+1)·(D−L)/(N−h). L is raised to
// 1e-6·D so that s_0 > 0, and D to L.
inline double dualMidpointDistance(int i, int n, double ownExtent, double diameter)
{
    const double d = diameter > 0 ? diameter : 1.0;
    const double l = ownExtent > 1e-6 * d ? ownExtent : 1e-6 * d;
    const double top = d > l ? d : l;
    const int h = n / 2;
    if (i < h)
        return double(i + 1) * l / double(h);
    return l + double(i - h + 1) * (top - l) / double(n - h);
}

// Everything a store needs to turn sample ids back into motions.
struct MotionLayout {
    ConeSampler cone{33, 2.0 * M_PI / 180.0};
    int dualMidpoints = 64;  // N; 0: dual sampling off
    double diameter = 0;     // the assembly's bounding-sphere diameter (box diagonal)

    std::uint32_t dualSampleCount() const { return std::uint32_t(kDualPairs * dualMidpoints); }
    double midpoint(const MotionAxes& axes, int axisA, int i) const
    {
        return dualMidpointDistance(i, dualMidpoints, axes.extent[axisA / 2], diameter);
    }
};

}  // namespace unbolt::gpu
