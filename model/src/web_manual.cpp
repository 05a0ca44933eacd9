// The web manual export (see web_manual.h).
#include "unbolt/model/web_manual.h"

#include "json_values.h"

#include "unbolt/model/gltf_writer.h"
#include "unbolt/model/project_file.h"
#include "unbolt/model/sequence_json.h"
#include "unbolt/model/step_authoring.h"
#include "unbolt/model/step_presentation.h"
#include "unbolt/model/step_tools.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include <map>
#include <set>

namespace unbolt::model {
namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("unbolt::model::WebManual", text);
}

const QString kResources = QStringLiteral(":/unbolt/web/");

using detail::partsJson;
using detail::vectorJson;

// The up axis the file's units imply (DESIGN.md §7): +Y for glTF, −Y for LDraw, +Z for STEP.
Eigen::Vector3d upAxis(const Assembly& assembly)
{
    if (assembly.units == QLatin1String("LDU"))
        return -Eigen::Vector3d::UnitY();
    if (assembly.units == QLatin1String("mm"))
        return Eigen::Vector3d::UnitZ();
    return Eigen::Vector3d::UnitY();
}

QString presentMask(const std::vector<PartPose>& poses)
{
    QString mask;
    for (std::size_t first = 0; first < poses.size(); first += 4) {
        int digit = 0;
        for (std::size_t b = 0; b < 4 && first + b < poses.size(); ++b)
            digit |= poses[first + b].present ? 1 << b : 0;
        mask.append(QString::number(digit, 16));
    }
    return mask;
}

// The parts of a step, a line per geometry: its name (the part's where it has none) and count.
QJsonArray partsListJson(const Assembly& assembly, const std::vector<std::uint32_t>& parts)
{
    std::vector<std::pair<QString, int>> lines;
    std::map<int, std::size_t> lineOfGeometry;
    for (std::uint32_t p : parts) {
        const Part& part = assembly.parts[p];
        const auto [it, added] = lineOfGeometry.try_emplace(part.geometry, lines.size());
        if (added) {
            const bool named = part.geometry >= 0 && !assembly.geometries[std::size_t(part.geometry)].name.isEmpty();
            lines.emplace_back(named ? assembly.geometries[std::size_t(part.geometry)].name : part.name, 0);
        }
        ++lines[it->second].second;
    }
    QJsonArray list;
    for (const auto& [name, count] : lines)
        list.append(QJsonObject{{QStringLiteral("name"), name}, {QStringLiteral("count"), count}});
    return list;
}

QJsonArray toolsJson(const std::vector<ToolUse>& uses)
{
    QJsonArray tools;
    for (const ToolUse& use : uses)
        tools.append(
            QJsonObject{{QStringLiteral("id"), stepToolId(use.tool)}, {QStringLiteral("label"), toolUsesText({use})}});
    return tools;
}

// The author's callouts of a step (step_authoring's view of it): each at the centre of its
// part's bounds, with the label's offset in fractions of the picture's height, as on the pages.
QJsonArray calloutsJson(const ProjectData& data, const StepKey& step)
{
    QJsonArray callouts;
    const auto view = data.stepViews.find(step);
    if (view == data.stepViews.end())
        return callouts;
    for (const Callout& callout : view->second.callouts) {
        if (callout.part >= data.assembly.parts.size())
            continue;
        callouts.append(QJsonObject{{QStringLiteral("part"), qint64(callout.part)},
                                    {QStringLiteral("text"), callout.text},
                                    {QStringLiteral("anchor"), vectorJson(calloutAnchor(data.assembly, callout.part))},
                                    {QStringLiteral("offset"), QJsonArray{callout.offsetX, callout.offsetY}}});
    }
    return callouts;
}

// The author's saved camera of a step, if any (the page keeps its own view otherwise).
QJsonValue cameraJson(const ProjectData& data, const StepKey& step)
{
    const auto view = data.stepViews.find(step);
    if (view == data.stepViews.end() || !view->second.camera)
        return QJsonValue::Null;
    const StepCamera& c = *view->second.camera;
    return QJsonObject{{QStringLiteral("pivot"), vectorJson(c.pivot)},
                       {QStringLiteral("back"), vectorJson(c.back)},
                       {QStringLiteral("up"), vectorJson(c.up)},
                       {QStringLiteral("distance"), c.distance},
                       {QStringLiteral("fov"), c.fieldOfView * 180.0 / M_PI}};
}

// The steps of one order, as the printed manual numbers and titles them.
QJsonArray stepsJson(const ProjectData& data, const AuthoredSequence& authored, const std::vector<StepSheet>& sheets,
                     PresentationOrder order)
{
    const Assembly& assembly = data.assembly;
    const StepPresentation presentation(assembly, authored.plan, order);
    QJsonArray steps;
    for (std::size_t i = 0; i < presentation.size(); ++i) {
        const PresentedStep& presented = presentation.step(i);
        const std::optional<std::size_t> sheet = authored.stepOfPresented(presented.planStep);
        QString title, notes;
        std::vector<ToolUse> tools;
        QJsonArray callouts;
        QJsonValue camera = QJsonValue::Null;
        if (sheet && *sheet < sheets.size()) {
            const StepSheet& s = sheets[*sheet];
            callouts = calloutsJson(data, s.parts);
            camera = cameraJson(data, s.parts);
            const auto annotation = data.annotations.find(s.parts);
            if (annotation != data.annotations.end() && !annotation->second.title.isEmpty())
                title = s.title;
            notes = s.notes;
            tools = s.tools;
        }
        if (title.isEmpty()) {
            const QString parts = stepPartsLabel(assembly, presented.parts, 1);
            title = (order == PresentationOrder::Assembly ? tr("Attach %1") : tr("Remove %1")).arg(parts);
        }
        QJsonArray path;
        for (const Eigen::Vector3d& offset : presented.path)
            path.append(vectorJson(offset));
        steps.append(QJsonObject{
            {QStringLiteral("number"), qint64(i + 1)},
            {QStringLiteral("title"), title},
            {QStringLiteral("notes"), notes},
            {QStringLiteral("tools"), toolsJson(tools)},
            {QStringLiteral("callouts"), callouts},
            {QStringLiteral("camera"), camera},
            {QStringLiteral("parts"), partsJson(presented.parts)},
            {QStringLiteral("partsList"), partsListJson(assembly, presented.parts)},
            {QStringLiteral("path"), path},
            {QStringLiteral("anchor"), vectorJson(presented.anchor)},
            {QStringLiteral("bounds"), QJsonObject{{QStringLiteral("min"), vectorJson(presented.bounds.min)},
                                                   {QStringLiteral("max"), vectorJson(presented.bounds.max)}}},
            {QStringLiteral("present"), presentMask(presentation.posesAt(i, 0.5))}});
    }
    return steps;
}

QJsonObject pageStrings()
{
    return QJsonObject{{QStringLiteral("disassembly"), tr("Disassembly")},
                       {QStringLiteral("assembly"), tr("Assembly")},
                       {QStringLiteral("previous"), tr("Previous")},
                       {QStringLiteral("next"), tr("Next")},
                       {QStringLiteral("replay"), tr("Play the step again")},
                       {QStringLiteral("steps"), tr("Steps")},
                       {QStringLiteral("parts"), tr("Parts")},
                       //: %1 the step's number, %2 how many steps there are
                       {QStringLiteral("stepOf"), tr("Step %1 of %2")},
                       {QStringLiteral("noSteps"), tr("This sequence has no steps.")}};
}

QByteArray resource(const QString& name)
{
    QFile file(kResources + name);
    if (!file.open(QIODevice::ReadOnly))
        throw WebManualError(tr("The web manual's %1 is missing from this build").arg(name).toStdString());
    return file.readAll();
}

void writeFile(const QString& path, const QByteArray& bytes)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
        throw WebManualError(tr("%1: cannot write (%2)").arg(path, file.errorString()).toStdString());
}

// A classic script that sets window.`name` to `json`; "</" is escaped so that no text of the
// data can close a script element.
QByteArray globalScript(const char* name, const QByteArray& json)
{
    QByteArray safe = json;
    safe.replace("</", "<\\/");
    return QByteArray("window.") + name + " = " + safe + ";\n";
}

QByteArray pageHtml(const WebManualSettings& settings)
{
    QString page = QString::fromUtf8(resource(QStringLiteral("index.html")));
    page.replace(QStringLiteral("@TITLE@"), settings.title.toHtmlEscaped());
    page.replace(QStringLiteral("@LANGUAGE@"), settings.language.toHtmlEscaped());
    return page.toUtf8();
}

std::set<QString> toolIds(const ProjectData& data)
{
    std::set<QString> ids;
    for (const auto& [key, tools] : data.stepTools)
        for (const ToolUse& use : tools.uses)
            ids.insert(stepToolId(use.tool));
    return ids;
}

}  // namespace

bool webManualAvailable()
{
    return QFile::exists(kResources + QStringLiteral("unbolt-manual.js"));
}

QJsonObject webManualData(const ProjectData& data, const WebManualSettings& settings)
{
    const gpu::BoundingBox bounds = worldBoundingBox(data.assembly);
    QJsonObject orders;
    if (data.sequence) {
        const AuthoredSequence authored = authoredSequence(data);
        const std::vector<StepSheet> sheets = stepSheets(data, authored);
        orders.insert(
            QStringLiteral("disassembly"),
            QJsonObject{{QStringLiteral("steps"), stepsJson(data, authored, sheets, PresentationOrder::Disassembly)}});
        orders.insert(
            QStringLiteral("assembly"),
            QJsonObject{{QStringLiteral("steps"), stepsJson(data, authored, sheets, PresentationOrder::Assembly)}});
    } else {
        for (const QString& order : {QStringLiteral("disassembly"), QStringLiteral("assembly")})
            orders.insert(order, QJsonObject{{QStringLiteral("steps"), QJsonArray()}});
    }
    return QJsonObject{
        {QStringLiteral("format"), QStringLiteral("unbolt-web-manual")},
        {QStringLiteral("version"), 1},
        {QStringLiteral("title"), settings.title},
        {QStringLiteral("units"), data.assembly.units},
        {QStringLiteral("partCount"), qint64(data.assembly.parts.size())},
        {QStringLiteral("up"), vectorJson(upAxis(data.assembly))},
        {QStringLiteral("bounds"),
         QJsonObject{{QStringLiteral("min"), vectorJson(bounds.min)}, {QStringLiteral("max"), vectorJson(bounds.max)}}},
        {QStringLiteral("initialOrder"), settings.initialOrder == PresentationOrder::Assembly
                                             ? QStringLiteral("assembly")
                                             : QStringLiteral("disassembly")},
        {QStringLiteral("strings"), pageStrings()},
        {QStringLiteral("orders"), orders},
    };
}

void writeWebManual(const ProjectData& data, const QString& folder, const WebManualSettings& settings,
                    gpu::TaskControl* control)
{
    if (!webManualAvailable())
        throw WebManualError(tr("This build of Unbolt has no web manual: three.js was missing when it was built "
                                "(run \"npm ci\" in resources/web, then build again)")
                                 .toStdString());
    const QDir dir(folder);
    if (!dir.mkpath(QStringLiteral(".")) || !dir.mkpath(QStringLiteral("tools")))
        throw WebManualError(tr("%1: cannot create the folder").arg(folder).toStdString());
    auto progress = [control](double fraction, const char* stage) {
        if (!control)
            return;
        control->throwIfCancelled();
        control->report(fraction, stage);
    };

    progress(0.0, "model");
    const QString glb = dir.filePath(QStringLiteral("model.glb"));
    try {
        writeGltf(data.assembly, glb);
    } catch (const ExportError& error) {
        throw WebManualError(error.what());
    }
    QFile model(glb);
    if (!model.open(QIODevice::ReadOnly))
        throw WebManualError(tr("%1: cannot read back (%2)").arg(glb, model.errorString()).toStdString());
    writeFile(dir.filePath(QStringLiteral("model-data.js")),
              globalScript("unboltManualModel", '"' + model.readAll().toBase64() + '"'));

    progress(0.4, "steps");
    const QByteArray steps = QJsonDocument(webManualData(data, settings)).toJson(QJsonDocument::Compact);
    writeFile(dir.filePath(QStringLiteral("manual-data.js")), globalScript("unboltManualData", steps));
    if (data.sequence) {
        try {
            writeSequenceJson(dir.filePath(QStringLiteral("sequence.json")), data.assembly, *data.sequence);
        } catch (const ProjectFileError& error) {
            throw WebManualError(error.what());
        }
    }

    progress(0.7, "page");
    for (const char* name : {"unbolt-manual.js", "unbolt-manual.css", "three-LICENSE.txt"})
        writeFile(dir.filePath(QLatin1String(name)), resource(QLatin1String(name)));
    for (const QString& id : toolIds(data))
        writeFile(dir.filePath(QStringLiteral("tools/%1.svg").arg(id)),
                  resource(QStringLiteral("tools/%1.svg").arg(id)));
    writeFile(dir.filePath(QStringLiteral("index.html")), pageHtml(settings));
    progress(1.0, "done");
}

}  // namespace unbolt::model
