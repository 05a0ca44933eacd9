// The sampled directions of DESIGN.md §4. Broad: a cube map of 6 × r × r pixel centres,
// d = normalize(F·(u, v, 1)), where opposite faces use negated bases so that the antipode of a
// pixel is the same pixel on the opposite face.
#pragma once

#include <Eigen/Core>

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

}  // namespace unbolt::gpu
