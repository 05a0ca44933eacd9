// Small LDraw models the import and blocking tests write themselves: a cube and a stud
// primitive, and a 2 x 2 brick built from them the way LDraw parts are (separate surface pieces
// that overlap and meet in T-junctions), origin at the top of the body, −Y up.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QFile>
#include <QString>
#include <QStringList>

#include <cmath>
#include <vector>

namespace unbolt::model::test {

inline QString ldrawNumber(double x)
{
    return QString::number(x, 'g', 10);
}

// A face (type 3 or 4 line) wound counter-clockwise seen from the `outward` side.
inline QString ldrawFace(std::vector<Eigen::Vector3d> points, const Eigen::Vector3d& outward, int colour = 16)
{
    const Eigen::Vector3d normal = (points[1] - points[0]).cross(points[2] - points[0]);
    if (normal.dot(outward) < 0)
        std::reverse(points.begin(), points.end());
    QString line = QString::number(points.size()) + QLatin1Char(' ') + QString::number(colour);
    for (const Eigen::Vector3d& p : points)
        line += QStringLiteral(" %1 %2 %3").arg(ldrawNumber(p.x()), ldrawNumber(p.y()), ldrawNumber(p.z()));
    return line + QLatin1Char('\n');
}

// A type-1 reference: `file` placed by x = rotation · x_file + position.
inline QString ldrawReference(int colour, const Eigen::Vector3d& position, const Eigen::Matrix3d& matrix,
                              const QString& file)
{
    QString line = QStringLiteral("1 %1 %2 %3 %4")
                       .arg(colour)
                       .arg(ldrawNumber(position.x()), ldrawNumber(position.y()), ldrawNumber(position.z()));
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            line += QLatin1Char(' ') + ldrawNumber(matrix(r, c));
    return line + QLatin1Char(' ') + file + QLatin1Char('\n');
}

inline QString ldrawHeader(const QString& name, const QString& kind, const QString& winding = QStringLiteral("CCW"))
{
    return QStringLiteral("0 FILE %1\n0 %1 test geometry\n0 Name: %1\n0 !LDRAW_ORG %2\n0 BFC CERTIFY %3\n")
        .arg(name, kind, winding);
}

// "box.dat": the cube [−1, 1]³, outward, certified CCW.
inline QString ldrawBoxPrimitive()
{
    QString text = ldrawHeader(QStringLiteral("box.dat"), QStringLiteral("Primitive"));
    for (int axis = 0; axis < 3; ++axis)
        for (double sign : {-1.0, 1.0}) {
            const Eigen::Vector3d n = sign * Eigen::Vector3d::Unit(axis);
            const Eigen::Vector3d u = Eigen::Vector3d::Unit((axis + 1) % 3), v = Eigen::Vector3d::Unit((axis + 2) % 3);
            text += ldrawFace({n - u - v, n + u - v, n + u + v, n - u + v}, n);
        }
    return text + QStringLiteral("0 NOFILE\n");
}

// "stud.dat": a 16-sided cylinder of radius 1 from y = 0 up to y = −1, with its top cap and no
// bottom (it stands on a face of the part, as LDraw's stud.dat does).
inline QString ldrawStudPrimitive()
{
    QString text = ldrawHeader(QStringLiteral("stud.dat"), QStringLiteral("Primitive"));
    constexpr int n = 16;
    auto at = [](int i, double y) {
        const double a = 2 * M_PI * i / n;
        return Eigen::Vector3d(std::cos(a), y, std::sin(a));
    };
    for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d mid = 0.5 * (at(i, 0) + at(i + 1, 0));
        text += ldrawFace({at(i, 0), at(i + 1, 0), at(i + 1, -1), at(i, -1)}, Eigen::Vector3d(mid.x(), 0, mid.z()));
        text += ldrawFace({Eigen::Vector3d(0, -1, 0), at(i, -1), at(i + 1, -1)}, -Eigen::Vector3d::UnitY());
    }
    return text + QStringLiteral("0 NOFILE\n");
}

inline Eigen::Matrix3d ldrawScale(double x, double y, double z)
{
    return Eigen::Vector3d(x, y, z).asDiagonal();
}

// "brick2x2.dat": a 40 × 24 × 40 LDU brick, hollow underneath (4 LDU walls and top), with four
// studs of radius 6 and height 4 at (±10, ±10) that touch the inner walls of a brick above.
inline QString ldrawBrick2x2()
{
    QString text = ldrawHeader(QStringLiteral("brick2x2.dat"), QStringLiteral("Part"));
    const QString box = QStringLiteral("box.dat");
    text += ldrawReference(16, {0, 2, 0}, ldrawScale(20, 2, 20), box);
    text += ldrawReference(16, {-18, 14, 0}, ldrawScale(2, 10, 20), box);
    text += ldrawReference(16, {18, 14, 0}, ldrawScale(2, 10, 20), box);
    text += ldrawReference(16, {0, 14, -18}, ldrawScale(16, 10, 2), box);
    text += ldrawReference(16, {0, 14, 18}, ldrawScale(16, 10, 2), box);
    for (double x : {-10.0, 10.0})
        for (double z : {-10.0, 10.0})
            text += ldrawReference(16, {x, 0, z}, ldrawScale(6, 4, 6), QStringLiteral("stud.dat"));
    return text + QStringLiteral("0 NOFILE\n");
}

// A point of the 16-gon of radius r around (centre.x, centre.z) at height y (stud.dat's vertices).
inline Eigen::Vector3d ldrawCirclePoint(const Eigen::Vector2d& centre, double r, int i, double y)
{
    const double a = 2 * M_PI * i / 16;
    return {centre.x() + r * std::cos(a), y, centre.y() + r * std::sin(a)};
}

// "knob.dat": a 20 × 16 × 20 LDU block (box.dat, top at y = 0) with one stud of radius 6 and
// height 4 standing on its top at `stud`, off the voxel grid, like a minifigure head's stud.
inline QString ldrawKnob(const Eigen::Vector2d& stud)
{
    QString text = ldrawHeader(QStringLiteral("knob.dat"), QStringLiteral("Part"));
    text += ldrawReference(16, {0, 8, 0}, ldrawScale(10, 8, 10), QStringLiteral("box.dat"));
    text += ldrawReference(16, {stud.x(), 0, stud.y()}, ldrawScale(6, 4, 6), QStringLiteral("stud.dat"));
    return text + QStringLiteral("0 NOFILE\n");
}

// "cap.dat": a 20 × 12 × 20 LDU block (bottom at y = 0) around `socket`, off the voxel grid, with
// a round socket of radius 6 and depth 4 in its underside: it fits on knob.dat's stud as a
// minifigure cap on a head. The bottom meets the sides in T-junctions, so the import repairs it.
inline QString ldrawCap(const Eigen::Vector2d& socket)
{
    QString text = ldrawHeader(QStringLiteral("cap.dat"), QStringLiteral("Part"));
    const Eigen::Vector3d down(0, 1, 0), centre(socket.x(), 0, socket.y());
    const double half = 10, height = 12, depth = 4;
    for (int axis : {0, 2})
        for (double sign : {-1.0, 1.0}) {
            const Eigen::Vector3d n = sign * Eigen::Vector3d::Unit(axis);
            const Eigen::Vector3d t = Eigen::Vector3d::Unit(2 - axis) * half, c = centre + n * half;
            text += ldrawFace({c - t, c + t, c + t - height * down, c - t - height * down}, n);
        }
    const Eigen::Vector3d top = centre - height * down, x(half, 0, 0), z(0, 0, half);
    text += ldrawFace({top - x - z, top + x - z, top + x + z, top - x + z}, -down);
    // Where the ray from the socket's axis through rim point k leaves the block's bottom square.
    auto onEdge = [&](int k) {
        const double a = 2 * M_PI * k / 16, c = std::cos(a), s = std::sin(a);
        const double t = half / std::max(std::abs(c), std::abs(s));
        return Eigen::Vector3d(centre.x() + t * c, 0, centre.z() + t * s);
    };
    for (int i = 0; i < 16; ++i) {
        const Eigen::Vector3d p0 = ldrawCirclePoint(socket, 6, i, 0), p1 = ldrawCirclePoint(socket, 6, i + 1, 0);
        const Eigen::Vector3d q0 = ldrawCirclePoint(socket, 6, i, -depth),
                              q1 = ldrawCirclePoint(socket, 6, i + 1, -depth);
        text += ldrawFace({p0, p1, onEdge(i + 1), onEdge(i)}, down);
        text += ldrawFace({p0, p1, q1, q0}, centre - 0.5 * (p0 + p1));
        text += ldrawFace({centre - depth * down, q0, q1}, down);
    }
    return text + QStringLiteral("0 NOFILE\n");
}

inline void writeLDraw(const QString& path, const QString& text)
{
    QFile out(path);
    if (out.open(QIODevice::WriteOnly | QIODevice::Truncate))
        out.write(text.toUtf8());
}

}  // namespace unbolt::model::test
