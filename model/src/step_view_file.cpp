// The steps' views in the project file (see step_view_file.h). Numbers are JSON doubles,
// written shortest-exact, so a reopened project is the same to the bit.
#include "step_view_file.h"

#include "json_values.h"

#include "project_file_sections.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>

namespace unbolt::model::sections {
namespace {

using detail::vectorJson;

Eigen::Vector3d vectorFrom(const QJsonValue& value, const DamagedSection& damaged)
{
    const QJsonArray xyz = value.toArray();
    if (xyz.size() != 3)
        throw damaged;
    return {xyz.at(0).toDouble(), xyz.at(1).toDouble(), xyz.at(2).toDouble()};
}

QJsonObject cameraJson(const StepCamera& c)
{
    return {{QStringLiteral("pivot"), vectorJson(c.pivot)}, {QStringLiteral("back"), vectorJson(c.back)},
            {QStringLiteral("up"), vectorJson(c.up)},       {QStringLiteral("distance"), c.distance},
            {QStringLiteral("fov"), c.fieldOfView},         {QStringLiteral("orthographic"), c.orthographic}};
}

StepCamera cameraFrom(const QJsonObject& o, const DamagedSection& damaged)
{
    StepCamera c;
    c.pivot = vectorFrom(o.value(QStringLiteral("pivot")), damaged);
    c.back = vectorFrom(o.value(QStringLiteral("back")), damaged);
    c.up = vectorFrom(o.value(QStringLiteral("up")), damaged);
    c.distance = o.value(QStringLiteral("distance")).toDouble();
    c.fieldOfView = o.value(QStringLiteral("fov")).toDouble();
    c.orthographic = o.value(QStringLiteral("orthographic")).toBool();
    if (!(c.distance > 0) || !(c.fieldOfView > 0))
        throw damaged;
    return c;
}

QJsonObject displayJson(const StepDisplay& d)
{
    return {{QStringLiteral("highlight"), d.highlightMoving},
            {QStringLiteral("context"), int(d.context)},
            {QStringLiteral("opacity"), d.fadedOpacity},
            {QStringLiteral("removed"), int(d.removed)}};
}

StepDisplay displayFrom(const QJsonObject& o)
{
    StepDisplay d;
    d.highlightMoving = o.value(QStringLiteral("highlight")).toBool(d.highlightMoving);
    const int context = o.value(QStringLiteral("context")).toInt(int(d.context));
    if (context >= 0 && context <= int(ContextDisplay::Hidden))
        d.context = ContextDisplay(context);
    d.fadedOpacity =
        std::clamp(o.value(QStringLiteral("opacity")).toDouble(d.fadedOpacity), kMinFadedOpacity, kMaxFadedOpacity);
    const int removed = o.value(QStringLiteral("removed")).toInt(int(d.removed));
    if (removed >= 0 && removed <= int(RemovedDisplay::Ghosted))
        d.removed = RemovedDisplay(removed);
    return d;
}

QJsonObject calloutJson(const Callout& c)
{
    return {{QStringLiteral("part"), qint64(c.part)},
            {QStringLiteral("text"), c.text},
            {QStringLiteral("offset"), QJsonArray{c.offsetX, c.offsetY}}};
}

Callout calloutFrom(const QJsonObject& o, std::size_t partCount, const DamagedSection& damaged)
{
    const qint64 part = o.value(QStringLiteral("part")).toInteger(-1);
    const QJsonArray offset = o.value(QStringLiteral("offset")).toArray();
    if (part < 0 || std::size_t(part) >= partCount || offset.size() != 2)
        throw damaged;
    return {std::uint32_t(part), o.value(QStringLiteral("text")).toString(), offset.at(0).toDouble(),
            offset.at(1).toDouble()};
}

}  // namespace

QString stepViewsText(const std::map<StepKey, StepView>& views)
{
    QJsonArray entries;
    for (const auto& [key, view] : views) {
        QJsonArray callouts;
        for (const Callout& c : view.callouts)
            callouts.append(calloutJson(c));
        QJsonObject entry{{QStringLiteral("parts"), stepKeyJson(key)}, {QStringLiteral("callouts"), callouts}};
        if (view.camera)
            entry.insert(QStringLiteral("camera"), cameraJson(*view.camera));
        if (view.display)
            entry.insert(QStringLiteral("display"), displayJson(*view.display));
        entries.append(entry);
    }
    return entries.isEmpty() ? QString() : QString::fromUtf8(QJsonDocument(entries).toJson(QJsonDocument::Compact));
}

std::map<StepKey, StepView> stepViewsFrom(const QString& text, std::size_t partCount)
{
    std::map<StepKey, StepView> views;
    if (text.isEmpty())
        return views;
    const QJsonDocument document = QJsonDocument::fromJson(text.toUtf8());
    const DamagedSection damaged{tr("the views of the steps")};
    if (!document.isArray())
        throw damaged;
    for (const QJsonValue& entry : document.array()) {
        const QJsonObject o = entry.toObject();
        StepKey key = stepKeyFrom(o.value(QStringLiteral("parts")), partCount, damaged);
        StepView view;
        if (o.contains(QStringLiteral("camera")))
            view.camera = cameraFrom(o.value(QStringLiteral("camera")).toObject(), damaged);
        for (const QJsonValue& c : o.value(QStringLiteral("callouts")).toArray())
            view.callouts.push_back(calloutFrom(c.toObject(), partCount, damaged));
        if (o.contains(QStringLiteral("display")))
            view.display = displayFrom(o.value(QStringLiteral("display")).toObject());
        if (key.empty() || view.empty())
            throw damaged;
        views[std::move(key)] = std::move(view);
    }
    return views;
}

QString stepDisplayText(const StepDisplay& display)
{
    if (display == StepDisplay())
        return {};
    return QString::fromUtf8(QJsonDocument(displayJson(display)).toJson(QJsonDocument::Compact));
}

StepDisplay stepDisplayFrom(const QString& text)
{
    return text.isEmpty() ? StepDisplay() : displayFrom(QJsonDocument::fromJson(text.toUtf8()).object());
}

}  // namespace unbolt::model::sections
