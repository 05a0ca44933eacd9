// Mesh-building toolkit: primitives, extrusions (ear-clipped caps), lathes, merging, transforms.
#include "unbolt/examples/mesh_builder.h"

#include "unbolt/examples/grid_solid.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace unbolt::examples {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Triangle = std::array<std::uint32_t, 3>;

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
{
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

double loopArea(const std::vector<Eigen::Vector2d>& loop)
{
    double area = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const auto& a = loop[i];
        const auto& b = loop[(i + 1) % loop.size()];
        area += a.x() * b.y() - a.y() * b.x();
    }
    return 0.5 * area;
}

// Ear clipping of a counter-clockwise simple polygon; returns index triples into `loop`.
std::vector<std::array<int, 3>> earClip(const std::vector<Eigen::Vector2d>& loop)
{
    std::vector<int> remaining(loop.size());
    for (std::size_t i = 0; i < loop.size(); ++i)
        remaining[i] = int(i);
    double scale = 0;
    for (const auto& p : loop)
        scale = std::max(scale, p.cwiseAbs().maxCoeff());
    const double areaTolerance = 1e-12 * scale * scale;
    std::vector<std::array<int, 3>> triangles;
    while (remaining.size() > 3) {
        bool clipped = false;
        const std::size_t n = remaining.size();
        for (std::size_t i = 0; i < n && !clipped; ++i) {
            const int ia = remaining[(i + n - 1) % n];
            const int ib = remaining[i];
            const int ic = remaining[(i + 1) % n];
            const auto& a = loop[std::size_t(ia)];
            const auto& b = loop[std::size_t(ib)];
            const auto& c = loop[std::size_t(ic)];
            if (cross2(a, b, c) <= areaTolerance)
                continue;
            bool blocked = false;
            for (const int other : remaining) {
                if (other == ia || other == ib || other == ic)
                    continue;
                const auto& p = loop[std::size_t(other)];
                if (p == a || p == b || p == c)
                    continue;
                // Inside or on the ear (inclusive): such an ear would cut the polygon.
                if (cross2(a, b, p) >= -areaTolerance && cross2(b, c, p) >= -areaTolerance &&
                    cross2(c, a, p) >= -areaTolerance) {
                    blocked = true;
                    break;
                }
            }
            if (blocked)
                continue;
            triangles.push_back({ia, ib, ic});
            remaining.erase(remaining.begin() + std::ptrdiff_t(i));
            clipped = true;
        }
        if (!clipped)
            throw std::logic_error("extrudePolygon: no ear found (polygon not simple?)");
    }
    triangles.push_back({remaining[0], remaining[1], remaining[2]});
    return triangles;
}

// Splits the planar quad a-b-c-d (counter-clockwise in 2D) along a diagonal that keeps both
// halves positively oriented.
void addQuad(std::vector<Triangle>& out, const std::array<std::uint32_t, 4>& q, const std::array<Eigen::Vector2d, 4>& p)
{
    if (cross2(p[0], p[1], p[2]) > 0 && cross2(p[0], p[2], p[3]) > 0) {
        out.push_back({q[0], q[1], q[2]});
        out.push_back({q[0], q[2], q[3]});
    } else {
        out.push_back({q[0], q[1], q[3]});
        out.push_back({q[1], q[2], q[3]});
    }
}

void orientOutwardByVolume(Mesh& mesh)
{
    if (signedVolume(mesh) < 0)
        reverseOrientation(mesh);
}

}  // namespace

Pose Pose::then(const Pose& outer) const
{
    Pose result;
    result.rotation = outer.rotation * rotation;
    result.translation = outer.rotation * translation + outer.translation;
    return result;
}

Pose translation(const Eigen::Vector3d& t)
{
    Pose pose;
    pose.translation = t;
    return pose;
}

Pose rotationAbout(const Eigen::Vector3d& axis, double angle)
{
    Pose pose;
    pose.rotation = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
    return pose;
}

namespace {
Eigen::Matrix3d quarterTurn(int axis, int k)
{
    const int turns = ((k % 4) + 4) % 4;
    const int c[4] = {1, 0, -1, 0};
    const int s[4] = {0, 1, 0, -1};
    const double cs = c[turns];
    const double sn = s[turns];
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    m(u, u) = cs;
    m(u, v) = -sn;
    m(v, u) = sn;
    m(v, v) = cs;
    return m;
}
}  // namespace

Eigen::Matrix3d quarterTurnX(int k)
{
    return quarterTurn(0, k);
}
Eigen::Matrix3d quarterTurnY(int k)
{
    return quarterTurn(1, k);
}
Eigen::Matrix3d quarterTurnZ(int k)
{
    return quarterTurn(2, k);
}

Mesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::string name)
{
    Mesh mesh;
    mesh.name = std::move(name);
    for (int i = 0; i < 8; ++i)
        mesh.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        mesh.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
        mesh.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
    }
    return mesh;
}

Mesh extrudePolygon(const std::vector<Eigen::Vector2d>& outline, double z0, double z1, std::string name)
{
    std::vector<Eigen::Vector2d> loop = outline;
    if (loopArea(loop) < 0)
        std::reverse(loop.begin(), loop.end());
    const auto n = std::uint32_t(loop.size());
    Mesh mesh;
    mesh.name = std::move(name);
    for (const auto& p : loop)
        mesh.vertices.emplace_back(p.x(), p.y(), z0);
    for (const auto& p : loop)
        mesh.vertices.emplace_back(p.x(), p.y(), z1);
    for (const auto& t : earClip(loop)) {
        const auto a = std::uint32_t(t[0]), b = std::uint32_t(t[1]), c = std::uint32_t(t[2]);
        mesh.triangles.push_back({n + a, n + b, n + c});
        mesh.triangles.push_back({a, c, b});
    }
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t j = (i + 1) % n;
        mesh.triangles.push_back({i, j, n + j});
        mesh.triangles.push_back({i, n + j, n + i});
    }
    orientOutwardByVolume(mesh);
    return mesh;
}

Mesh extrudeAnnulus(const std::vector<Eigen::Vector2d>& outerLoop, const std::vector<Eigen::Vector2d>& innerLoop,
                    double z0, double z1, std::string name)
{
    if (outerLoop.size() != innerLoop.size() || outerLoop.size() < 3)
        throw std::logic_error("extrudeAnnulus: loops need equal vertex counts");
    std::vector<Eigen::Vector2d> outer = outerLoop;
    std::vector<Eigen::Vector2d> inner = innerLoop;
    if (loopArea(outer) < 0) {
        std::reverse(outer.begin(), outer.end());
        std::reverse(inner.begin(), inner.end());
    }
    // Start the inner loop at the vertex angularly closest to outer[0], so the cap quads between
    // vertex i of each loop do not fold.
    {
        Eigen::Vector2d centre = Eigen::Vector2d::Zero();
        for (const auto& q : inner)
            centre += q;
        centre /= double(inner.size());
        const Eigen::Vector2d d0 = (outer[0] - centre).normalized();
        std::size_t best = 0;
        double bestDot = -2;
        for (std::size_t i = 0; i < inner.size(); ++i) {
            const double d = (inner[i] - centre).normalized().dot(d0);
            if (d > bestDot + 1e-12) {
                bestDot = d;
                best = i;
            }
        }
        std::rotate(inner.begin(), inner.begin() + std::ptrdiff_t(best), inner.end());
    }
    const auto n = std::uint32_t(outer.size());
    Mesh mesh;
    mesh.name = std::move(name);
    for (const auto* loop : {&outer, &inner})
        for (const double z : {z0, z1})
            for (const auto& p : *loop)
                mesh.vertices.emplace_back(p.x(), p.y(), z);
    const std::uint32_t ob = 0, ot = n, ib = 2 * n, it = 3 * n;
    std::vector<Triangle> caps;
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t j = (i + 1) % n;
        mesh.triangles.push_back({ob + i, ob + j, ot + j});
        mesh.triangles.push_back({ob + i, ot + j, ot + i});
        mesh.triangles.push_back({ib + i, it + j, ib + j});
        mesh.triangles.push_back({ib + i, it + i, it + j});
        const std::array<Eigen::Vector2d, 4> p{outer[i], outer[j], inner[j], inner[i]};
        std::vector<Triangle> top;
        addQuad(top, {ot + i, ot + j, it + j, it + i}, p);
        for (const auto& t : top) {
            mesh.triangles.push_back(t);
            // The bottom cap is the same split, reversed, on the z0 vertices.
            mesh.triangles.push_back({t[0] - n, t[2] - n, t[1] - n});
        }
    }
    orientOutwardByVolume(mesh);
    return mesh;
}

Mesh lathe(const std::vector<Eigen::Vector2d>& profile, int segments, double phase, bool closed, std::string name)
{
    if (segments < 3 || profile.size() < 2)
        throw std::logic_error("lathe: needs 3 segments and 2 profile points");
    Mesh mesh;
    mesh.name = std::move(name);
    const auto seg = std::uint32_t(segments);
    // Each profile point becomes a ring of `segments` vertices or, on the axis, one pole.
    std::vector<std::uint32_t> firstVertex;
    std::vector<bool> isPole;
    for (const auto& p : profile) {
        firstVertex.push_back(std::uint32_t(mesh.vertices.size()));
        const bool pole = p.x() == 0.0;
        isPole.push_back(pole);
        if (pole) {
            if (closed)
                throw std::logic_error("lathe: closed profiles must stay off the axis");
            mesh.vertices.emplace_back(0.0, p.y(), 0.0);
            continue;
        }
        for (int a = 0; a < segments; ++a) {
            const double angle = phase + 2 * kPi * a / segments;
            mesh.vertices.emplace_back(p.x() * std::cos(angle), p.y(), p.x() * std::sin(angle));
        }
    }
    const std::size_t bands = closed ? profile.size() : profile.size() - 1;
    for (std::size_t b = 0; b < bands; ++b) {
        const std::size_t i0 = b;
        const std::size_t i1 = (b + 1) % profile.size();
        for (std::uint32_t a = 0; a < seg; ++a) {
            const std::uint32_t a1 = (a + 1) % seg;
            const std::uint32_t p00 = isPole[i0] ? firstVertex[i0] : firstVertex[i0] + a;
            const std::uint32_t p01 = isPole[i0] ? firstVertex[i0] : firstVertex[i0] + a1;
            const std::uint32_t p10 = isPole[i1] ? firstVertex[i1] : firstVertex[i1] + a;
            const std::uint32_t p11 = isPole[i1] ? firstVertex[i1] : firstVertex[i1] + a1;
            if (isPole[i0] && isPole[i1])
                throw std::logic_error("lathe: two consecutive points on the axis");
            if (isPole[i0]) {
                mesh.triangles.push_back({p00, p11, p10});
            } else if (isPole[i1]) {
                mesh.triangles.push_back({p00, p01, p10});
            } else {
                mesh.triangles.push_back({p00, p01, p11});
                mesh.triangles.push_back({p00, p11, p10});
            }
        }
    }
    orientOutwardByVolume(mesh);
    return mesh;
}

Mesh cylinderY(double radius, double y0, double y1, int segments, double phase, std::string name)
{
    return lathe({{0, y0}, {radius, y0}, {radius, y1}, {0, y1}}, segments, phase, false, std::move(name));
}

Mesh tubeY(double outerRadius, double innerRadius, double y0, double y1, int segments, double phase, std::string name)
{
    return lathe({{innerRadius, y0}, {outerRadius, y0}, {outerRadius, y1}, {innerRadius, y1}}, segments, phase, true,
                 std::move(name));
}

Mesh rectangularCup(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double wall, double floor, std::string name)
{
    GridSolid solid({lo.x(), lo.x() + wall, hi.x() - wall, hi.x()}, {lo.y(), lo.y() + floor, hi.y()},
                    {lo.z(), lo.z() + wall, hi.z() - wall, hi.z()});
    solid.fill(lo, hi, true);
    solid.fill({lo.x() + wall, lo.y() + floor, lo.z() + wall}, {hi.x() - wall, hi.y(), hi.z() - wall}, false);
    return solid.build(std::move(name));
}

std::vector<Eigen::Vector2d> circleLoop(const Eigen::Vector2d& centre, double radius, int segments, double phase)
{
    std::vector<Eigen::Vector2d> loop;
    for (int a = 0; a < segments; ++a) {
        const double angle = phase + 2 * kPi * a / segments;
        loop.emplace_back(centre.x() + radius * std::cos(angle), centre.y() + radius * std::sin(angle));
    }
    return loop;
}

std::vector<Eigen::Vector2d> rectangleLoop(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int perSide)
{
    const Eigen::Vector2d corners[4] = {{hi.x(), hi.y()}, {lo.x(), hi.y()}, {lo.x(), lo.y()}, {hi.x(), lo.y()}};
    std::vector<Eigen::Vector2d> loop;
    for (int c = 0; c < 4; ++c) {
        const Eigen::Vector2d& a = corners[c];
        const Eigen::Vector2d& b = corners[(c + 1) % 4];
        for (int s = 0; s < perSide; ++s) {
            const double t = double(s) / perSide;
            loop.emplace_back(a.x() + (b.x() - a.x()) * t, a.y() + (b.y() - a.y()) * t);
        }
    }
    return loop;
}

std::vector<Eigen::Vector2d> regularPolygonLoop(const Eigen::Vector2d& centre, double circumradius, int sides,
                                                int perSide, double phase)
{
    const auto corners = circleLoop(centre, circumradius, sides, phase);
    std::vector<Eigen::Vector2d> loop;
    for (int c = 0; c < sides; ++c) {
        const Eigen::Vector2d& a = corners[std::size_t(c)];
        const Eigen::Vector2d& b = corners[std::size_t((c + 1) % sides)];
        for (int s = 0; s < perSide; ++s)
            loop.push_back(a + (b - a) * (double(s) / perSide));
    }
    return loop;
}

Mesh merged(const std::vector<Mesh>& meshes, std::string name)
{
    Mesh result;
    result.name = std::move(name);
    for (const auto& m : meshes) {
        const auto offset = std::uint32_t(result.vertices.size());
        result.vertices.insert(result.vertices.end(), m.vertices.begin(), m.vertices.end());
        for (const auto& t : m.triangles)
            result.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    }
    return result;
}

Mesh transformed(const Mesh& mesh, const Pose& pose)
{
    Mesh result = mesh;
    for (auto& v : result.vertices)
        v = pose.apply(v);
    if (pose.rotation.determinant() < 0)
        reverseOrientation(result);
    return result;
}

void reverseOrientation(Mesh& mesh)
{
    for (auto& t : mesh.triangles)
        std::swap(t[1], t[2]);
}

double signedVolume(const Mesh& mesh)
{
    double volume = 0;
    for (const auto& t : mesh.triangles) {
        const auto& a = mesh.vertices[t[0]];
        const auto& b = mesh.vertices[t[1]];
        const auto& c = mesh.vertices[t[2]];
        volume += a.dot(b.cross(c));
    }
    return volume / 6.0;
}

void meshBounds(const Mesh& mesh, Eigen::Vector3d& lo, Eigen::Vector3d& hi)
{
    lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (const auto& v : mesh.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
}

}  // namespace unbolt::examples
