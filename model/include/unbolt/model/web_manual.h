// The interactive web manual (issue 19): one self-contained folder that a browser opens offline
// from file://. index.html with the page's style and its script (three.js and the page bundled
// at build time from resources/web, see there), the model as glTF (model.glb, and base64 in
// model-data.js), the steps of both orders in manual-data.js, the sequence JSON of DESIGN.md §7
// and the icons of the tools the steps use. Data goes in classic scripts because module scripts
// and fetch() are refused on file:// pages.
#pragma once

#include "unbolt/gpu/task_control.h"
#include "unbolt/model/project_data.h"
#include "unbolt/model/step_presentation.h"

#include <QJsonObject>
#include <QString>

#include <stdexcept>

namespace unbolt::model {

class WebManualError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct WebManualSettings {
    QString title;
    QString language = QStringLiteral("en");                          // the page's lang attribute
    PresentationOrder initialOrder = PresentationOrder::Disassembly;  // the page can switch
};

// Whether this build holds the page's script (three.js was there when it was built).
bool webManualAvailable();

// What manual-data.js holds (window.unboltManualData): title, up axis, bounds, strings, and per
// order ("disassembly", "assembly") the steps: number, title, notes, tools, the parts that move,
// their parts list, the path of their offsets from the assembled pose, the anchor the guide
// starts from, the box of the moving parts (assembled), and which parts are present (a hex mask: part 4k+b in bit b of
// digit k). Empty steps without a sequence.
QJsonObject webManualData(const ProjectData& data, const WebManualSettings& settings);

// Writes the folder (created if needed; files there of the same names are replaced). Throws
// WebManualError when the build has no script or a file cannot be written, gpu::Cancelled
// when `control` is cancelled between files.
void writeWebManual(const ProjectData& data, const QString& folder, const WebManualSettings& settings,
                    gpu::TaskControl* control = nullptr);

}  // namespace unbolt::model
