// The viewport's camera (see camera.h).
#include "unbolt/views/camera.h"

#include <algorithm>
#include <cmath>

namespace unbolt::views {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A margin around fitted bounds so that edges do not touch the window border.
constexpr double kFitMargin = 1.08;

// The direction toward the viewer in the front view: +Z for a Y-up model (glTF), -Y for a
// Z-up model (most CAD systems), so that "front" means what users of either expect.
Eigen::Vector3d frontAxis(const Eigen::Vector3d& up)
{
    const Eigen::Vector3d a = up.cwiseAbs();
    Eigen::Vector3d front;
    if (a.z() >= a.x() && a.z() >= a.y())
        front = Eigen::Vector3d(0, up.z() > 0 ? -1 : 1, 0);
    else
        front = Eigen::Vector3d::UnitZ();
    front -= front.dot(up) * up;
    return front.normalized();
}

}  // namespace

Camera::Camera() : m_fovY(30.0 * kPi / 180.0)
{
    setStandardView(StandardView::Isometric);
}

void Camera::setWorldUp(const Eigen::Vector3d& up)
{
    m_worldUp = up.norm() > 0 ? up.normalized() : Eigen::Vector3d::UnitY();
}

void Camera::setSceneBounds(const gpu::BoundingBox& bounds)
{
    if (bounds.isEmpty()) {
        m_sceneCentre = Eigen::Vector3d::Zero();
        m_sceneRadius = 1.0;
        return;
    }
    m_sceneCentre = 0.5 * (bounds.min + bounds.max);
    m_sceneRadius = std::max(0.5 * bounds.diagonal(), 1e-9);
}

void Camera::setViewportSize(QSize pixels)
{
    m_viewport = QSize(std::max(pixels.width(), 1), std::max(pixels.height(), 1));
}

Eigen::Vector3d Camera::eye() const
{
    return m_pivot - m_distance * viewDirection();
}

Eigen::Vector3d Camera::viewDirection() const
{
    return -(m_orientation * Eigen::Vector3d::UnitZ());
}

Eigen::Vector3d Camera::upVector() const
{
    return m_orientation * Eigen::Vector3d::UnitY();
}

Eigen::Vector3d Camera::rightVector() const
{
    return m_orientation * Eigen::Vector3d::UnitX();
}

void Camera::setDistance(double distance)
{
    // Far below the scene's size the depth range collapses; keep a floor relative to it.
    m_distance = std::max(distance, m_sceneRadius * 1e-4);
}

void Camera::setOrientation(const Eigen::Vector3d& back, const Eigen::Vector3d& up)
{
    const Eigen::Vector3d z = back.normalized();
    Eigen::Vector3d y = up - up.dot(z) * z;
    if (y.norm() < 1e-9)
        y = z.unitOrthogonal();
    y.normalize();
    Eigen::Matrix3d frame;
    frame.col(0) = y.cross(z);
    frame.col(1) = y;
    frame.col(2) = z;
    m_orientation = Eigen::Quaterniond(frame).normalized();
}

void Camera::setStandardView(StandardView view)
{
    const Eigen::Vector3d up = m_worldUp;
    const Eigen::Vector3d front = frontAxis(up);
    const Eigen::Vector3d right = up.cross(front);
    switch (view) {
    case StandardView::Front:
        setOrientation(front, up);
        break;
    case StandardView::Back:
        setOrientation(-front, up);
        break;
    case StandardView::Right:
        setOrientation(right, up);
        break;
    case StandardView::Left:
        setOrientation(-right, up);
        break;
    case StandardView::Top:
        setOrientation(up, -front);
        break;
    case StandardView::Bottom:
        setOrientation(-up, front);
        break;
    case StandardView::Isometric:
        setOrientation(front + right + up, up);
        break;
    }
}

void Camera::orbit(double yawRadians, double pitchRadians)
{
    const Eigen::AngleAxisd yaw(yawRadians, m_worldUp);
    const Eigen::AngleAxisd pitch(pitchRadians, rightVector());
    m_orientation = (yaw * pitch * m_orientation).normalized();
}

double Camera::aspect() const
{
    return double(m_viewport.width()) / double(m_viewport.height());
}

double Camera::halfHeightAtPivot() const
{
    return m_distance * std::tan(0.5 * m_fovY);
}

void Camera::pan(QPointF pixels)
{
    const double worldPerPixel = 2.0 * halfHeightAtPivot() / m_viewport.height();
    m_pivot += worldPerPixel * (-pixels.x() * rightVector() + pixels.y() * upVector());
}

void Camera::zoomAt(double factor, QPointF pixel)
{
    const double halfHeight = halfHeightAtPivot();
    const double ndcX = 2.0 * pixel.x() / m_viewport.width() - 1.0;
    const double ndcY = 1.0 - 2.0 * pixel.y() / m_viewport.height();
    const Eigen::Vector3d underPointer =
        m_pivot + ndcX * halfHeight * aspect() * rightVector() + ndcY * halfHeight * upVector();
    const double before = m_distance;
    setDistance(m_distance * factor);
    // Scaling the pivot's offset from that point by the same factor keeps it on its pixel,
    // in perspective (same ray from the eye) and orthographic (same fraction of the height).
    const double applied = m_distance / before;
    m_pivot = underPointer + applied * (m_pivot - underPointer);
}

void Camera::fit(const gpu::BoundingBox& bounds)
{
    if (bounds.isEmpty())
        return;
    m_pivot = 0.5 * (bounds.min + bounds.max);
    const double tanY = std::tan(0.5 * m_fovY);
    const double tanX = tanY * aspect();
    // The closest distance at which every corner of the box, in camera coordinates relative
    // to the pivot, lies inside the frustum; tighter than the bounding sphere for long parts.
    double distance = 0;
    const Eigen::Matrix3d toCamera = m_orientation.toRotationMatrix().transpose();
    for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d p((corner & 1) ? bounds.max.x() : bounds.min.x(),
                                (corner & 2) ? bounds.max.y() : bounds.min.y(),
                                (corner & 4) ? bounds.max.z() : bounds.min.z());
        const Eigen::Vector3d c = toCamera * (p - m_pivot);
        const double x = kFitMargin * std::abs(c.x()) / tanX;
        const double y = kFitMargin * std::abs(c.y()) / tanY;
        // Perspective: the corner at depth z toward the eye needs that much more distance.
        const double depth = m_projection == Projection::Perspective ? c.z() : 0.0;
        distance = std::max({distance, x + depth, y + depth});
    }
    setDistance(std::max(distance, 1e-6));
}

void Camera::clipRange(double& nearPlane, double& farPlane) const
{
    const double centreDepth = (m_sceneCentre - eye()).dot(viewDirection());
    const double radius = std::max(m_sceneRadius, 1e-6) * 1.01;
    farPlane = std::max(centreDepth + radius, m_distance * 1.01);
    if (m_projection == Projection::Orthographic) {
        nearPlane = std::min(centreDepth - radius, -m_distance * 0.01);
        return;
    }
    // Perspective depth precision is set by far/near; 1e-4 keeps 24-bit depth usable.
    nearPlane = std::max(centreDepth - radius, farPlane * 1e-4);
}

Eigen::Matrix4d Camera::viewMatrix() const
{
    const Eigen::Matrix3d toCamera = m_orientation.toRotationMatrix().transpose();
    Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
    view.topLeftCorner<3, 3>() = toCamera;
    view.topRightCorner<3, 1>() = -toCamera * eye();
    return view;
}

Eigen::Matrix4d Camera::projectionMatrix() const
{
    double n = 0;
    double f = 0;
    clipRange(n, f);
    const double top = halfHeightAtPivot();
    const double right = top * aspect();
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    if (m_projection == Projection::Orthographic) {
        p(0, 0) = 1.0 / right;
        p(1, 1) = 1.0 / top;
        p(2, 2) = -2.0 / (f - n);
        p(2, 3) = -(f + n) / (f - n);
        p(3, 3) = 1.0;
        return p;
    }
    const double t = 1.0 / std::tan(0.5 * m_fovY);
    p(0, 0) = t / aspect();
    p(1, 1) = t;
    p(2, 2) = -(f + n) / (f - n);
    p(2, 3) = -2.0 * f * n / (f - n);
    p(3, 2) = -1.0;
    return p;
}

Eigen::Vector3d Camera::project(const Eigen::Vector3d& world) const
{
    const Eigen::Vector4d clip = viewProjectionMatrix() * world.homogeneous();
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    return {(ndc.x() + 1.0) * 0.5 * m_viewport.width(), (1.0 - ndc.y()) * 0.5 * m_viewport.height(), ndc.z()};
}

bool Camera::contains(const gpu::BoundingBox& bounds) const
{
    if (bounds.isEmpty())
        return true;
    const Eigen::Matrix4d viewProjection = viewProjectionMatrix();
    for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d p((corner & 1) ? bounds.max.x() : bounds.min.x(),
                                (corner & 2) ? bounds.max.y() : bounds.min.y(),
                                (corner & 4) ? bounds.max.z() : bounds.min.z());
        const Eigen::Vector4d clip = viewProjection * p.homogeneous();
        if (clip.w() <= 0)
            return false;
        if ((clip.head<3>().array().abs() > clip.w()).any())
            return false;
    }
    return true;
}

}  // namespace unbolt::views
