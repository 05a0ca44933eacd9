// Summaries of imported assemblies for `unbolt-cli info`.
#include "unbolt/model/assembly_info.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QTextStream>

#include <algorithm>

namespace unbolt::model {
namespace {

QJsonArray toJsonArray(const Eigen::Vector3d& v)
{
    return QJsonArray{v.x(), v.y(), v.z()};
}

QString vectorText(const Eigen::Vector3d& v)
{
    return QStringLiteral("(%1, %2, %3)").arg(v.x(), 0, 'g', 6).arg(v.y(), 0, 'g', 6).arg(v.z(), 0, 'g', 6);
}

QString upText(const Eigen::Vector3d& up)
{
    static const char* names[] = {"+X", "+Y", "+Z"};
    for (int k = 0; k < 3; ++k) {
        if (up == Eigen::Vector3d::Unit(k))
            return QLatin1String(names[k]);
        if (up == -Eigen::Vector3d::Unit(k))
            return QLatin1Char('-') + QLatin1String(names[k] + 1);
    }
    return vectorText(up);
}

}  // namespace

AssemblyInfo describeAssembly(const Assembly& assembly)
{
    AssemblyInfo info;
    info.source = assembly.sourcePath;
    info.format = assembly.format;
    info.units = assembly.units;
    info.up = assembly.up;
    info.parts = int(assembly.parts.size());
    info.geometries = int(assembly.geometries.size());
    info.instancing = assembly.instancing;
    info.warnings = assembly.warnings;
    info.dropped = assembly.dropped;
    std::vector<int> uses(assembly.geometries.size(), 0);
    for (const Part& part : assembly.parts) {
        ++uses[std::size_t(part.geometry)];
        const Geometry& geometry = assembly.geometries[std::size_t(part.geometry)];
        info.placedTriangles += geometry.mesh.triangles.size();
        (geometry.preparation.closed ? info.closedParts : info.openParts) += 1;
        info.closedForBlockingParts += geometry.blockingMesh.triangles.empty() ? 0 : 1;
    }
    for (const Part& part : assembly.parts)
        info.instancedParts += uses[std::size_t(part.geometry)] > 1 ? 1 : 0;
    for (const Geometry& geometry : assembly.geometries) {
        info.uniqueTriangles += geometry.mesh.triangles.size();
        (geometry.preparation.closed ? info.closedGeometries : info.openGeometries) += 1;
        info.worstClosingDeviation = std::max(info.worstClosingDeviation, geometry.closingDeviation);
        if (!geometry.preparation.closed && geometry.blockingMesh.triangles.empty())
            info.openForBlocking << geometry.name;
    }
    info.bounds = worldBoundingBox(assembly);
    return info;
}

QJsonObject toJson(const AssemblyInfo& info)
{
    QJsonArray dropped;
    for (const DroppedPart& d : info.dropped)
        dropped.append(QJsonObject{{QStringLiteral("node"), d.nodePath}, {QStringLiteral("reason"), d.reason}});
    return QJsonObject{
        {QStringLiteral("source"), info.source},
        {QStringLiteral("format"), info.format},
        {QStringLiteral("units"), info.units},
        {QStringLiteral("up"), toJsonArray(info.up)},
        {QStringLiteral("parts"), info.parts},
        {QStringLiteral("unique_geometries"), info.geometries},
        {QStringLiteral("instanced_parts"), info.instancedParts},
        {QStringLiteral("file_instances"), info.instancing.fileInstances},
        {QStringLiteral("detected_instances"), info.instancing.detectedInstances},
        {QStringLiteral("placed_triangles"), qint64(info.placedTriangles)},
        {QStringLiteral("unique_triangles"), qint64(info.uniqueTriangles)},
        {QStringLiteral("bbox_min"), toJsonArray(info.bounds.min)},
        {QStringLiteral("bbox_max"), toJsonArray(info.bounds.max)},
        {QStringLiteral("closed_parts"), info.closedParts},
        {QStringLiteral("open_parts"), info.openParts},
        {QStringLiteral("closed_geometries"), info.closedGeometries},
        {QStringLiteral("open_geometries"), info.openGeometries},
        {QStringLiteral("closed_for_blocking_parts"), info.closedForBlockingParts},
        {QStringLiteral("worst_closing_deviation"), info.worstClosingDeviation},
        {QStringLiteral("open_for_blocking"), QJsonArray::fromStringList(info.openForBlocking)},
        {QStringLiteral("warnings"), QJsonArray::fromStringList(info.warnings)},
        {QStringLiteral("dropped"), dropped},
    };
}

QString toText(const AssemblyInfo& info)
{
    auto tr = [](const char* text) { return QCoreApplication::translate("unbolt::model::AssemblyInfo", text); };
    QString text;
    QTextStream out(&text);
    out << tr("Source:            %1 (%2)").arg(info.source, info.format) << '\n'
        << tr("Parts:             %1").arg(info.parts) << '\n'
        << tr("Placed triangles:  %1").arg(qulonglong(info.placedTriangles)) << '\n'
        << tr("Unique geometries: %1 (%2 triangles)").arg(info.geometries).arg(qulonglong(info.uniqueTriangles)) << '\n'
        << tr("Instanced parts:   %1 (%2 from the file's instancing, %3 detected as identical)")
               .arg(info.instancedParts)
               .arg(info.instancing.fileInstances)
               .arg(info.instancing.detectedInstances)
        << '\n'
        << tr("Bounding box:      %1 – %2").arg(vectorText(info.bounds.min), vectorText(info.bounds.max)) << '\n'
        << tr("Units, up axis:    %1, %2").arg(info.units, upText(info.up)) << '\n'
        << tr("Closed / open:     %1 / %2 parts (%3 / %4 geometries)")
               .arg(info.closedParts)
               .arg(info.openParts)
               .arg(info.closedGeometries)
               .arg(info.openGeometries)
        << '\n';
    if (const QString closing = closingSummary(info); !closing.isEmpty())
        out << tr("Blocking geometry: %1").arg(closing) << '\n';
    out << tr("Warnings:          %1").arg(info.warnings.size()) << '\n';
    for (const QString& w : info.warnings)
        out << "  " << w << '\n';
    out << tr("Dropped parts:     %1").arg(info.dropped.size()) << '\n';
    for (const DroppedPart& d : info.dropped)
        out << "  " << d.nodePath << ": " << d.reason << '\n';
    return text;
}

QString closingSummary(const AssemblyInfo& info)
{
    auto tr = [](const char* text, int n = -1) {
        return QCoreApplication::translate("unbolt::model::AssemblyInfo", text, nullptr, n);
    };
    if (info.openParts == 0)
        return {};
    QString text = tr("%n open part(s) closed volumetrically (deviation at most %1 %2)", info.closedForBlockingParts)
                       .arg(info.worstClosingDeviation, 0, 'g', 3)
                       .arg(info.units);
    if (!info.openForBlocking.isEmpty())
        text += tr("; still open: %1").arg(info.openForBlocking.join(QStringLiteral(", ")));
    return text;
}

}  // namespace unbolt::model
