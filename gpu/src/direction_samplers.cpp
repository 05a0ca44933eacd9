// Direction samplers (see direction_samplers.h).
#include "unbolt/gpu/direction_samplers.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace unbolt::gpu {

Eigen::Matrix3d CubeMapSampler::faceBasis(int face)
{
    // Faces 0/1: ±x, 2/3: ±y, 4/5: ±z; the odd face's basis is the even one's negated.
    static const int axes[3][3] = {{1, 2, 0}, {2, 0, 1}, {0, 1, 2}};
    Eigen::Matrix3d f = Eigen::Matrix3d::Zero();
    for (int c = 0; c < 3; ++c)
        f(axes[face / 2][c], c) = 1;
    return face % 2 ? Eigen::Matrix3d(-f) : f;
}

CubeMapSampler::CubeMapSampler(int resolution) : m_resolution(std::max(resolution, 0))
{
    m_directions.resize(sampleCount());
    const int r = m_resolution;
    for (int face = 0; face < 6; ++face) {
        const Eigen::Matrix3d f = faceBasis(face);
        for (int row = 0; row < r; ++row)
            for (int column = 0; column < r; ++column) {
                const double u = 2.0 * (column + 0.5) / r - 1.0;
                const double v = 2.0 * (row + 0.5) / r - 1.0;
                m_directions[std::size_t((face * r + row) * r + column)] =
                    (f * Eigen::Vector3d(u, v, 1.0)).normalized();
            }
    }
}

std::uint32_t CubeMapSampler::nearest(const Eigen::Vector3d& d) const
{
    int best = 0;
    double bestN = -1;
    for (int face = 0; face < 6; ++face) {
        const double n = faceBasis(face).col(2).dot(d);
        if (n > bestN) {
            bestN = n;
            best = face;
        }
    }
    const Eigen::Matrix3d f = faceBasis(best);
    const double u = f.col(0).dot(d) / bestN, v = f.col(1).dot(d) / bestN;
    const int r = m_resolution;
    const int column = std::clamp(int(std::floor((u + 1) * 0.5 * r)), 0, r - 1);
    const int row = std::clamp(int(std::floor((v + 1) * 0.5 * r)), 0, r - 1);
    return std::uint32_t((best * r + row) * r + column);
}

ConeSampler::ConeSampler(int resolution, double halfAngle)
    : m_resolution(std::max(resolution, 1)), m_halfAngle(halfAngle)
{
    const int r = m_resolution;
    const double half = std::tan(halfAngle);
    const double limit = half * half * (1 + 1e-12);
    for (int row = 0; row < r; ++row)
        for (int column = 0; column < r; ++column) {
            // Centred integer offsets keep the centre cell exactly at (0, 0).
            const double u = half * double(2 * column - (r - 1)) / double(r);
            const double v = half * double(2 * row - (r - 1)) / double(r);
            if (u * u + v * v > limit)
                continue;
            m_cells.push_back(std::uint32_t(row * r + column));
            m_u.push_back(u);
            m_v.push_back(v);
        }
    m_byDistance.resize(m_cells.size());
    for (std::uint32_t s = 0; s < m_byDistance.size(); ++s)
        m_byDistance[s] = s;
    std::stable_sort(m_byDistance.begin(), m_byDistance.end(), [this](std::uint32_t a, std::uint32_t b) {
        return m_u[a] * m_u[a] + m_v[a] * m_v[a] < m_u[b] * m_u[b] + m_v[b] * m_v[b];
    });
}

void CubeMapSampler::samplesInCone(const Eigen::Vector3d& axis, double halfAngle, std::vector<std::uint32_t>& out) const
{
    out.clear();
    const int r = m_resolution;
    if (halfAngle >= 1.2) {  // wide cones: test every sample
        const double c = std::cos(std::min(halfAngle, M_PI));
        for (std::uint32_t s = 0; s < sampleCount(); ++s)
            if (m_directions[s].dot(axis) >= c - 1e-12)
                out.push_back(s);
        return;
    }
    const double cosine = std::cos(halfAngle);
    // Points on the cone's boundary circle, projected onto each face that the cone reaches.
    Eigen::Vector3d p = axis.unitOrthogonal();
    const Eigen::Vector3d q = axis.cross(p);
    constexpr int kBoundaryPoints = 32;
    Eigen::Vector3d boundary[kBoundaryPoints];
    for (int i = 0; i < kBoundaryPoints; ++i) {
        const double a = 2 * M_PI * i / kBoundaryPoints;
        boundary[i] = std::cos(halfAngle) * axis + std::sin(halfAngle) * (std::cos(a) * p + std::sin(a) * q);
    }
    for (int face = 0; face < 6; ++face) {
        const Eigen::Matrix3d f = faceBasis(face);
        const Eigen::Vector3d n = f.col(2);
        // The cap reaches this face's pyramid only if it comes within 54.74° (the corner) of n.
        if (std::acos(std::clamp(axis.dot(n), -1.0, 1.0)) > halfAngle + 0.9553 + 1e-9)
            continue;
        double uLo = -1, uHi = 1, vLo = -1, vHi = 1;
        // Where the cap stays well in front of the face plane, bound its projection.
        bool bounded = axis.dot(n) > std::sin(halfAngle) + 0.05;
        if (bounded) {
            double ulo = 1e300, uhi = -1e300, vlo = 1e300, vhi = -1e300;
            auto include = [&](const Eigen::Vector3d& d) {
                const double w = n.dot(d);
                const double u = f.col(0).dot(d) / w, v = f.col(1).dot(d) / w;
                ulo = std::min(ulo, u);
                uhi = std::max(uhi, u);
                vlo = std::min(vlo, v);
                vhi = std::max(vhi, v);
            };
            include(axis);
            for (const Eigen::Vector3d& b : boundary)
                include(b);
            // The inscribed polygon misses at most the sagitta: widen generously.
            const double widen = 0.02 * std::max(uhi - ulo, vhi - vlo) + 2.0 / r;
            uLo = std::max(uLo, ulo - widen);
            uHi = std::min(uHi, uhi + widen);
            vLo = std::max(vLo, vlo - widen);
            vHi = std::min(vHi, vhi + widen);
            if (uLo > uHi || vLo > vHi)
                continue;
        }
        const int c0 = std::clamp(int(std::floor((uLo + 1) * 0.5 * r)), 0, r - 1);
        const int c1 = std::clamp(int(std::floor((uHi + 1) * 0.5 * r)), 0, r - 1);
        const int r0 = std::clamp(int(std::floor((vLo + 1) * 0.5 * r)), 0, r - 1);
        const int r1 = std::clamp(int(std::floor((vHi + 1) * 0.5 * r)), 0, r - 1);
        for (int row = r0; row <= r1; ++row)
            for (int column = c0; column <= c1; ++column) {
                const std::uint32_t s = std::uint32_t((face * r + row) * r + column);
                if (m_directions[s].dot(axis) >= cosine - 1e-12)
                    out.push_back(s);
            }
    }
}

}  // namespace unbolt::gpu
