// The facts `unbolt-cli info` reports about an imported assembly, as text or JSON.
#pragma once

#include "unbolt/model/assembly.h"

#include <QJsonObject>

namespace unbolt::model {

struct AssemblyInfo {
    QString source;
    QString format;
    QString units;
    Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    int parts = 0;
    int geometries = 0;      // unique geometries
    int instancedParts = 0;  // parts whose geometry other parts share too
    InstancingStatistics instancing;
    std::size_t placedTriangles = 0;
    std::size_t uniqueTriangles = 0;
    gpu::BoundingBox bounds;
    int closedParts = 0;
    int openParts = 0;
    int closedGeometries = 0;
    int openGeometries = 0;
    // Open parts whose geometry was closed volumetrically for blocking (Geometry::blockingMesh),
    // the largest deviation of those copies (model units), and the open geometries without one.
    int closedForBlockingParts = 0;
    double worstClosingDeviation = 0;
    QStringList openForBlocking;
    QStringList warnings;
    std::vector<DroppedPart> dropped;
};

AssemblyInfo describeAssembly(const Assembly& assembly);
QJsonObject toJson(const AssemblyInfo& info);
QString toText(const AssemblyInfo& info);
// "33 open parts closed volumetrically for blocking (deviation at most 2.3 mm); still open:
// body_3, body_23", or "" without open parts.
QString closingSummary(const AssemblyInfo& info);

}  // namespace unbolt::model
