// The viewport's camera: a pivot the view orbits around, a distance and an orientation, with
// perspective or orthographic projection. Plain maths (no GL, no widgets), so the view, the
// offscreen renderer and the tests share it. Pixels have their origin top left, y down.
#pragma once

#include "unbolt/gpu/mesh.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QPointF>
#include <QSize>

namespace unbolt::views {

enum class Projection { Perspective, Orthographic };

enum class StandardView { Front, Back, Left, Right, Top, Bottom, Isometric };

class Camera {
public:
    Camera();

    // The world's up axis (Assembly::up); standard views and orbiting turn around it.
    void setWorldUp(const Eigen::Vector3d& up);
    Eigen::Vector3d worldUp() const { return m_worldUp; }
    // What the near and far planes must enclose (usually every part of the assembly).
    void setSceneBounds(const gpu::BoundingBox& bounds);
    void setViewportSize(QSize pixels);
    QSize viewportSize() const { return m_viewport; }

    Eigen::Vector3d pivot() const { return m_pivot; }
    double distance() const { return m_distance; }
    Eigen::Vector3d eye() const;
    Eigen::Vector3d viewDirection() const;  // from the eye toward the pivot
    Eigen::Vector3d upVector() const;       // screen up, in world coordinates
    Eigen::Vector3d rightVector() const;    // screen right, in world coordinates
    Projection projection() const { return m_projection; }
    double verticalFieldOfView() const { return m_fovY; }  // radians

    void setProjection(Projection projection) { m_projection = projection; }
    void setVerticalFieldOfView(double radians) { m_fovY = radians; }
    void setStandardView(StandardView view);
    // Looks from `eye` side: `back` points from the pivot toward the eye, `up` is screen up.
    void setOrientation(const Eigen::Vector3d& back, const Eigen::Vector3d& up);
    void setPivot(const Eigen::Vector3d& pivot) { m_pivot = pivot; }
    void setDistance(double distance);

    // Turns around the pivot (yaw about the world up axis, then pitch about screen right);
    // the distance to the pivot stays the same.
    void orbit(double yawRadians, double pitchRadians);
    // Moves the pivot so that what is under the pointer follows it by `pixels`.
    void pan(QPointF pixels);
    // Scales the distance by `factor` (< 1 zooms in) keeping the point under `pixel`, at the
    // pivot's depth, where it is on the screen.
    void zoomAt(double factor, QPointF pixel);
    // Keeps the orientation and moves pivot and distance so that `bounds` fills the view.
    void fit(const gpu::BoundingBox& bounds);

    Eigen::Matrix4d viewMatrix() const;
    Eigen::Matrix4d projectionMatrix() const;
    Eigen::Matrix4d viewProjectionMatrix() const { return projectionMatrix() * viewMatrix(); }
    // World point to pixel coordinates; z is the normalized depth (-1 near … 1 far).
    Eigen::Vector3d project(const Eigen::Vector3d& world) const;
    // True when every corner of `bounds` lies inside the view frustum.
    bool contains(const gpu::BoundingBox& bounds) const;

private:
    double aspect() const;
    double halfHeightAtPivot() const;
    void clipRange(double& nearPlane, double& farPlane) const;

    Eigen::Vector3d m_worldUp = Eigen::Vector3d::UnitY();
    Eigen::Vector3d m_pivot = Eigen::Vector3d::Zero();
    double m_distance = 10.0;
    // Columns: screen right, screen up and the direction toward the eye, in world coordinates.
    Eigen::Quaterniond m_orientation = Eigen::Quaterniond::Identity();
    Projection m_projection = Projection::Perspective;
    double m_fovY;
    QSize m_viewport{640, 480};
    Eigen::Vector3d m_sceneCentre = Eigen::Vector3d::Zero();
    double m_sceneRadius = 1.0;
};

}  // namespace unbolt::views
