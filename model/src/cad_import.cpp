// STEP (AP203/AP214/AP242), IGES and BREP import through Open CASCADE's XDE (DESIGN.md §2): the
// product tree gives the parts, every product is tessellated once on worker threads and its
// instances share that geometry. All OCCT code of the model lives in this one translation unit.
#include "cad_import.h"

#include "import_support.h"

#include "unbolt/gpu/thread_pool.h"

#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <IGESCAFControl_Reader.hxx>
#include <Interface_Check.hxx>
#include <Interface_CheckIterator.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_ProgressIndicator.hxx>
#include <Message_ProgressScope.hxx>
#include <Poly_Triangulation.hxx>
#include <Quantity_Color.hxx>
#include <Quantity_ColorRGBA.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TDF_Tool.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <XSControl_WorkSession.hxx>

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_map>

namespace unbolt::model::detail {
namespace {

using Colour = std::array<float, 4>;

// OCCT's readers keep global state (static parameters, one XDE application): one file at a time.
std::mutex& readerMutex()
{
    static std::mutex mutex;
    return mutex;
}

// OCCT reports through a messenger that prints to stdout, which would mix into the CLI's JSON:
// the problems that matter are collected from the readers' check lists instead.
void silenceMessenger()
{
    static std::once_flag once;
    std::call_once(once, [] {
        const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
        Message_SequenceOfPrinters printers = messenger->Printers();
        for (Message_SequenceOfPrinters::Iterator it(printers); it.More(); it.Next())
            messenger->RemovePrinter(it.Value());
    });
}

[[noreturn]] void cancelled(const QString& path)
{
    throw ImportError(importTr("%1: import cancelled").arg(path).toStdString());
}

// Forwards the reader's transfer progress to the import's callback; a false answer cancels.
class TransferProgress final : public Message_ProgressIndicator {
public:
    TransferProgress(const ImportOptions& options, double from, double to) : m_options(options), m_from(from), m_to(to)
    {
    }
    Standard_Boolean UserBreak() override { return m_cancelled.load(); }
    void Show(const Message_ProgressScope&, const Standard_Boolean) override
    {
        if (m_options.progress && !m_options.progress(m_from + (m_to - m_from) * GetPosition()))
            m_cancelled = true;
    }
    bool cancelled() const { return m_cancelled.load(); }

private:
    const ImportOptions& m_options;
    double m_from, m_to;
    std::atomic<bool> m_cancelled{false};
};

// Lets a worker's BRepMesh stop between faces when the import is cancelled.
class CancelFlag final : public Message_ProgressIndicator {
public:
    explicit CancelFlag(const std::atomic<bool>& flag) : m_flag(flag) {}
    Standard_Boolean UserBreak() override { return m_flag.load(); }
    void Show(const Message_ProgressScope&, const Standard_Boolean) override {}

private:
    const std::atomic<bool>& m_flag;
};

QString failureText(const Standard_Failure& failure)
{
    const char* message = failure.GetMessageString();
    const QString text = QString::fromUtf8(message ? message : "").trimmed();
    return text.isEmpty() ? QString::fromUtf8(failure.DynamicType()->Name()) : text;
}

Eigen::Matrix4d toEigen(const gp_Trsf& trsf)
{
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            m(r, c) = trsf.Value(r + 1, c + 1);
    return m;
}

// One shape to tessellate (a product, or one solid of a bare shape), shared by its instances.
struct Prototype {
    TopoDS_Shape shape;
    QString name;
    int faces = 0;
    bool serial = false;  // shares faces or edges with an earlier prototype: meshed alone
    gpu::TriangleMesh mesh;
    QString problem;  // why it gives no geometry
    QString warning;  // faces that failed while others worked
};

// One placed instance of a prototype: a part to be.
struct Instance {
    int prototype = -1;
    Eigen::Matrix4d world = Eigen::Matrix4d::Identity();
    QString name;
    QString nodePath;
    std::optional<Colour> colour;
    bool visible = true;
};

struct CadScene {
    std::vector<Prototype> prototypes;
    std::vector<Instance> instances;
    std::vector<DroppedPart> dropped;
    QStringList warnings;
    int curveOnlyShapes = 0;  // construction geometry (curves, points): no part, one summary warning

    // Records a shape without faces: an empty product is dropped with a reason, curves and
    // points are counted.
    void addFaceless(const TopoDS_Shape& shape, const QString& nodePath)
    {
        if (!shape.IsNull() && TopExp_Explorer(shape, TopAbs_VERTEX).More())
            ++curveOnlyShapes;
        else
            dropped.push_back({nodePath, importTr("the product has no shape (empty product)")});
    }
};

int faceCount(const TopoDS_Shape& shape)
{
    TopTools_IndexedMapOfShape faces;
    TopExp::MapShapes(shape, TopAbs_FACE, faces);
    return faces.Extent();
}

QString joinPath(const QString& parent, const QString& segment)
{
    return parent.isEmpty() ? segment : parent + QLatin1Char('/') + segment;
}

// A shape outside any assembly: one part, or, when it holds several solids or solids and loose
// faces (as BREP files and bare STEP/IGES bodies do), one part per solid and one for the faces
// that belong to no solid.
void addBareShape(CadScene& scene, const TopoDS_Shape& shape, const QString& name, const QString& parentPath,
                  const Eigen::Matrix4d& world, const std::optional<Colour>& colour,
                  const std::function<std::optional<Colour>(const TopoDS_Shape&)>& colourOf)
{
    std::vector<TopoDS_Shape> pieces;
    for (TopExp_Explorer solids(shape, TopAbs_SOLID); solids.More(); solids.Next())
        pieces.push_back(solids.Current());
    BRep_Builder builder;
    TopoDS_Compound loose;
    builder.MakeCompound(loose);
    bool anyLoose = false;
    for (TopExp_Explorer faces(shape, TopAbs_FACE, TopAbs_SOLID); faces.More(); faces.Next()) {
        builder.Add(loose, faces.Current());
        anyLoose = true;
    }
    if (anyLoose && !pieces.empty())
        pieces.push_back(loose);
    if (pieces.size() < 2)
        pieces = {shape};
    for (std::size_t k = 0; k < pieces.size(); ++k) {
        Prototype prototype;
        prototype.shape = pieces[k];
        prototype.name = pieces.size() == 1 ? name : importTr("%1 solid %2").arg(name).arg(k + 1);
        if (pieces.size() > 1 && pieces[k].ShapeType() == TopAbs_COMPOUND)
            prototype.name = importTr("%1 surfaces").arg(name);
        prototype.faces = faceCount(pieces[k]);
        Instance instance;
        instance.world = world;
        instance.name = prototype.name;
        instance.nodePath = joinPath(parentPath, prototype.name);
        instance.colour = pieces.size() > 1 && colourOf ? colourOf(pieces[k]) : std::nullopt;
        if (!instance.colour)
            instance.colour = colour;
        if (prototype.faces == 0) {
            scene.addFaceless(pieces[k], instance.nodePath);
            continue;
        }
        instance.prototype = int(scene.prototypes.size());
        scene.prototypes.push_back(std::move(prototype));
        scene.instances.push_back(std::move(instance));
    }
}

// The XDE document's product tree as prototypes and instances, in pre-order.
class XdeWalk {
public:
    XdeWalk(const Handle(TDocStd_Document) & document, CadScene& scene)
        : m_shapes(XCAFDoc_DocumentTool::ShapeTool(document->Main())),
          m_colours(XCAFDoc_DocumentTool::ColorTool(document->Main())), m_scene(scene)
    {
    }

    void run()
    {
        TDF_LabelSequence roots;
        m_shapes->GetFreeShapes(roots);
        struct Pending {
            TDF_Label label;
            Eigen::Matrix4d parentWorld;
            QString parentPath;
            std::optional<Colour> colour;
            int depth;
        };
        std::vector<Pending> stack;
        for (int i = roots.Length(); i >= 1; --i)
            stack.push_back({roots.Value(i), Eigen::Matrix4d::Identity(), QString(), std::nullopt, 0});
        while (!stack.empty()) {
            const Pending pending = stack.back();
            stack.pop_back();
            TDF_Label product = pending.label;
            Eigen::Matrix4d world = pending.parentWorld;
            const bool reference = XCAFDoc_ShapeTool::IsReference(pending.label);
            if (reference) {
                XCAFDoc_ShapeTool::GetReferredShape(pending.label, product);
                world = pending.parentWorld * toEigen(XCAFDoc_ShapeTool::GetLocation(pending.label).Transformation());
            }
            const QString productName = labelName(product);
            const QString instanceName = reference ? labelName(pending.label) : QString();
            const QString name = !productName.isEmpty()    ? productName
                                 : !instanceName.isEmpty() ? instanceName
                                                           : importTr("unnamed");
            const QString nodePath = joinPath(pending.parentPath, name);
            std::optional<Colour> colour = colourOf(pending.label);
            if (!colour)
                colour = colourOf(product);
            if (!colour)
                colour = pending.colour;

            if (XCAFDoc_ShapeTool::IsAssembly(product)) {
                if (pending.depth >= 64) {
                    m_scene.warnings << importTr("\"%1\" is nested more than 64 levels deep; its contents were skipped")
                                            .arg(nodePath);
                    continue;
                }
                TDF_LabelSequence components;
                XCAFDoc_ShapeTool::GetComponents(product, components);
                if (components.IsEmpty())
                    m_scene.dropped.push_back({nodePath, importTr("the assembly has no components (empty product)")});
                for (int i = components.Length(); i >= 1; --i)
                    stack.push_back({components.Value(i), world, nodePath, colour, pending.depth + 1});
                continue;
            }
            const TopoDS_Shape shape = XCAFDoc_ShapeTool::GetShape(product);
            if (shape.IsNull()) {
                m_scene.addFaceless(shape, nodePath);
                continue;
            }
            if (!colour)
                colour = subShapeColour(product);
            if (!reference) {
                addBareShape(m_scene, shape, name, pending.parentPath, world, colour,
                             [this](const TopoDS_Shape& piece) { return colourOf(piece); });
                continue;
            }
            Instance instance;
            instance.world = world;
            instance.name = name;
            instance.nodePath = nodePath;
            instance.colour = colour;
            instance.visible = m_colours->IsVisible(pending.label) && m_colours->IsVisible(product);
            instance.prototype = prototypeOf(product, shape, name);
            if (instance.prototype < 0)
                m_scene.addFaceless(shape, nodePath);
            else
                m_scene.instances.push_back(std::move(instance));
        }
    }

private:
    static QString labelName(const TDF_Label& label)
    {
        Handle(TDataStd_Name) name;
        if (label.IsNull() || !label.FindAttribute(TDataStd_Name::GetID(), name))
            return {};
        return QString::fromUtf16(name->Get().ToExtString()).trimmed();
    }

    static Colour toColour(const Quantity_ColorRGBA& rgba)
    {
        Standard_Real r = 0, g = 0, b = 0;
        rgba.GetRGB().Values(r, g, b, Quantity_TOC_RGB);  // linear RGB, as Part::colour
        return {float(r), float(g), float(b), std::clamp(rgba.Alpha(), 0.0f, 1.0f)};
    }

    // The surface colour, else the generic one, of a label or of a shape the document knows.
    template <typename LabelOrShape>
    std::optional<Colour> colourOf(const LabelOrShape& item) const
    {
        Quantity_ColorRGBA rgba;
        for (XCAFDoc_ColorType type : {XCAFDoc_ColorSurf, XCAFDoc_ColorGen})
            if (m_colours->GetColor(item, type, rgba))
                return toColour(rgba);
        return std::nullopt;
    }

    // A part whose colour sits on its faces or solids: the first coloured sub-shape's.
    std::optional<Colour> subShapeColour(const TDF_Label& product) const
    {
        TDF_LabelSequence subShapes;
        XCAFDoc_ShapeTool::GetSubShapes(product, subShapes);
        for (int i = 1; i <= subShapes.Length(); ++i)
            if (std::optional<Colour> colour = colourOf(subShapes.Value(i)))
                return colour;
        return std::nullopt;
    }

    int prototypeOf(const TDF_Label& product, const TopoDS_Shape& shape, const QString& name)
    {
        TCollection_AsciiString entry;
        TDF_Tool::Entry(product, entry);
        const std::string key = entry.ToCString();
        if (auto known = m_prototypeByLabel.find(key); known != m_prototypeByLabel.end())
            return known->second;
        Prototype prototype;
        prototype.shape = shape;
        prototype.name = name;
        prototype.faces = faceCount(shape);
        int index = -1;
        if (prototype.faces > 0) {
            index = int(m_scene.prototypes.size());
            m_scene.prototypes.push_back(std::move(prototype));
        }
        m_prototypeByLabel[key] = index;
        return index;
    }

    Handle(XCAFDoc_ShapeTool) m_shapes;
    Handle(XCAFDoc_ColorTool) m_colours;
    CadScene& m_scene;
    std::map<std::string, int> m_prototypeByLabel;
};

// Problems the reader found while loading the file: a warning naming their count and the first.
void reportLoadProblems(XSControl_Reader& reader, const QString& format, CadScene& scene)
{
    const Handle(XSControl_WorkSession)& session = reader.WS();
    if (session.IsNull())
        return;
    Interface_CheckIterator checks = session->ModelCheckList();
    int failures = 0;
    QString first;
    for (checks.Start(); checks.More(); checks.Next()) {
        const Handle(Interface_Check)& check = checks.Value();
        if (!check->HasFailed())
            continue;
        failures += check->NbFails();
        if (first.isEmpty())
            first = QString::fromUtf8(check->CFail(1)).trimmed();
    }
    if (failures > 0)
        scene.warnings << importTr("the %1 file has %n problem(s) the reader could not repair (first: %2); what "
                                   "could be read was imported",
                                   nullptr, failures)
                              .arg(format, first);
}

// A STEP file cut short (a broken download or copy) ends without END-ISO-10303-21, and the reader
// refuses it whole: the same file closed after its last complete entity, so that what it holds
// can be read. Nullopt for a file that is complete or not STEP at all.
std::optional<QByteArray> closedTruncatedStep(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return std::nullopt;
    file.seek(std::max<qint64>(0, file.size() - 4096));
    if (file.read(4096).contains("END-ISO-10303-21"))
        return std::nullopt;
    file.seek(0);
    QByteArray bytes = file.readAll();
    const qsizetype data = bytes.indexOf("DATA;");
    if (!bytes.trimmed().startsWith("ISO-10303-21") || data < 0)
        return std::nullopt;
    bytes.truncate(std::max(bytes.lastIndexOf(';'), data + 4) + 1);
    bytes.append("\nENDSEC;\nEND-ISO-10303-21;\n");
    return bytes;
}

XSControl_Reader& baseReader(STEPCAFControl_Reader& reader)
{
    return reader.ChangeReader();
}

XSControl_Reader& baseReader(IGESCAFControl_Reader& reader)
{
    return reader;
}

void readXde(const QString& path, const QString& format, const ImportOptions& options, CadScene& scene)
{
    const Handle(XCAFApp_Application) application = XCAFApp_Application::GetApplication();
    Handle(TDocStd_Document) document;
    application->NewDocument("MDTV-XCAF", document);
    // Absolute, so that the reader finds the files a STEP assembly references beside it.
    QByteArray file = QFileInfo(path).absoluteFilePath().toUtf8();
    QTemporaryDir closedCopyDir;
    if (format == QLatin1String("step")) {
        if (const std::optional<QByteArray> closed = closedTruncatedStep(path); closed && closedCopyDir.isValid()) {
            QFile copy(closedCopyDir.filePath(QStringLiteral("closed.step")));
            if (copy.open(QIODevice::WriteOnly) && copy.write(*closed) == closed->size()) {
                file = QFile::encodeName(copy.fileName());
                scene.warnings << importTr("the file is truncated (it ends without END-ISO-10303-21); the entities "
                                           "before the cut were read");
            }
        }
    }
    bool transferred = false;
    Handle(TransferProgress) progress = new TransferProgress(options, 0.05, 0.4);
    const auto readWith = [&](auto& reader, const QString& what) {
        reader.SetColorMode(true);
        reader.SetNameMode(true);
        reader.SetLayerMode(false);
        const IFSelect_ReturnStatus status = reader.ReadFile(file.constData());
        if (status != IFSelect_RetDone)
            throw ImportError(importTr("%1: cannot read the file as %2 (it is malformed, truncated or not %2)")
                                  .arg(path, what)
                                  .toStdString());
        reportLoadProblems(baseReader(reader), what, scene);
        transferred = reader.Transfer(document, progress->Start());
    };
    try {
        if (format == QLatin1String("step")) {
            STEPCAFControl_Reader reader;
            reader.SetPropsMode(false);
            reader.SetGDTMode(false);
            reader.SetMatMode(false);
            reader.SetViewMode(false);
            readWith(reader, QStringLiteral("STEP"));
        } else {
            IGESCAFControl_Reader reader;
            readWith(reader, QStringLiteral("IGES"));
        }
    } catch (const Standard_Failure& failure) {
        application->Close(document);
        throw ImportError(
            importTr("%1: Open CASCADE failed to read the file (%2)").arg(path, failureText(failure)).toStdString());
    } catch (...) {
        application->Close(document);
        throw;
    }
    if (progress->cancelled()) {
        application->Close(document);
        cancelled(path);
    }
    if (!transferred)
        scene.warnings << importTr("the reader could not transfer every shape of the file; what it could was imported");
    XdeWalk(document, scene).run();
    application->Close(document);
}

void readBrep(const QString& path, CadScene& scene)
{
    TopoDS_Shape shape;
    BRep_Builder builder;
    std::ifstream stream(QFile::encodeName(path).constData());
    try {
        BRepTools::Read(shape, stream, builder);
    } catch (const Standard_Failure& failure) {
        throw ImportError(
            importTr("%1: cannot read the file as BREP (%2)").arg(path, failureText(failure)).toStdString());
    }
    // A file cut short still gives a shape, of whatever the reader got before the end; the
    // stream then failed on a number or a keyword that was not there.
    if (!stream.is_open() || stream.fail() || shape.IsNull())
        throw ImportError(importTr("%1: cannot read the file as BREP (it is malformed, truncated or not BREP)")
                              .arg(path)
                              .toStdString());
    addBareShape(scene, shape, QFileInfo(path).completeBaseName(), QString(), Eigen::Matrix4d::Identity(), std::nullopt,
                 {});
}

// Marks prototypes whose faces or edges an earlier prototype shares: BRepMesh writes the
// triangulation onto those shared sub-shapes, so such prototypes are meshed alone, not alongside.
void markSharedPrototypes(std::vector<Prototype>& prototypes)
{
    std::unordered_map<const void*, std::size_t> owner;
    for (std::size_t p = 0; p < prototypes.size(); ++p)
        for (TopAbs_ShapeEnum kind : {TopAbs_FACE, TopAbs_EDGE}) {
            TopTools_IndexedMapOfShape subShapes;
            TopExp::MapShapes(prototypes[p].shape, kind, subShapes);
            for (int i = 1; i <= subShapes.Extent(); ++i) {
                const auto [it, inserted] = owner.emplace(subShapes(i).TShape().get(), p);
                if (!inserted && it->second != p)
                    prototypes[p].serial = true;
            }
        }
}

// The triangles BRepMesh left on the shape's faces, in the shape's frame, outward where the
// face is reversed; counts the faces without a triangulation.
gpu::TriangleMesh collectTriangles(const TopoDS_Shape& shape, int& failedFaces)
{
    gpu::TriangleMesh mesh;
    TopTools_IndexedMapOfShape faces;
    TopExp::MapShapes(shape, TopAbs_FACE, faces);
    for (int f = 1; f <= faces.Extent(); ++f) {
        const TopoDS_Face& face = TopoDS::Face(faces(f));
        TopLoc_Location location;
        const Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
        if (triangulation.IsNull() || triangulation->NbTriangles() == 0) {
            ++failedFaces;
            continue;
        }
        const gp_Trsf trsf = location.Transformation();
        const std::uint32_t base = std::uint32_t(mesh.vertices.size());
        for (int i = 1; i <= triangulation->NbNodes(); ++i) {
            const gp_Pnt p = triangulation->Node(i).Transformed(trsf);
            mesh.vertices.emplace_back(p.X(), p.Y(), p.Z());
        }
        const bool reversed = face.Orientation() == TopAbs_REVERSED;
        for (int i = 1; i <= triangulation->NbTriangles(); ++i) {
            Standard_Integer a = 0, b = 0, c = 0;
            triangulation->Triangle(i).Get(a, b, c);
            if (reversed)
                std::swap(b, c);
            mesh.triangles.push_back(
                {base + std::uint32_t(a - 1), base + std::uint32_t(b - 1), base + std::uint32_t(c - 1)});
        }
    }
    return mesh;
}

void tessellate(Prototype& prototype, const ImportOptions& options, const std::atomic<bool>& cancel)
{
    try {
        Bnd_Box box;
        BRepBndLib::Add(prototype.shape, box);
        if (box.IsOpen()) {
            prototype.problem = importTr("it is unbounded (an infinite surface), so it cannot be tessellated");
            return;
        }
        const double diagonal = box.IsVoid() ? 0.0 : std::sqrt(box.SquareExtent());
        IMeshTools_Parameters parameters;
        parameters.Deflection =
            options.linearDeflection > 0 ? options.linearDeflection : options.relativeDeflection * diagonal;
        parameters.Angle = options.angularDeflection;
        parameters.InParallel = false;  // the prototypes are the unit of parallelism
        if (!(parameters.Deflection > 0) || !std::isfinite(parameters.Deflection)) {
            prototype.problem = importTr("its bounding box is empty or unbounded, so it cannot be tessellated");
            return;
        }
        Handle(CancelFlag) flag = new CancelFlag(cancel);
        BRepMesh_IncrementalMesh mesher(prototype.shape, parameters, flag->Start());
        if (cancel)
            return;
        int failedFaces = 0;
        prototype.mesh = collectTriangles(prototype.shape, failedFaces);
        if (prototype.mesh.triangles.empty())
            prototype.problem = importTr("none of its %n face(s) could be tessellated", nullptr, prototype.faces);
        else if (failedFaces > 0)
            prototype.warning =
                importTr("\"%1\": %2 of %n face(s) could not be tessellated and are missing", nullptr, prototype.faces)
                    .arg(prototype.name)
                    .arg(failedFaces);
    } catch (const Standard_Failure& failure) {
        prototype.mesh = {};
        prototype.problem = importTr("tessellation failed (%1)").arg(failureText(failure));
    } catch (const std::exception& error) {
        prototype.mesh = {};
        prototype.problem = importTr("tessellation failed (%1)").arg(QString::fromUtf8(error.what()));
    }
}

// Tessellates every prototype once: independent ones on worker threads, the rest after them on
// this thread; progress goes from `from` to `to` by faces done. Throws ImportError when cancelled.
void tessellateAll(std::vector<Prototype>& prototypes, const QString& path, const ImportOptions& options, double from,
                   double to)
{
    markSharedPrototypes(prototypes);
    std::vector<std::size_t> parallel, serial;
    std::size_t totalFaces = 0;
    for (std::size_t p = 0; p < prototypes.size(); ++p) {
        (prototypes[p].serial ? serial : parallel).push_back(p);
        totalFaces += std::size_t(prototypes[p].faces);
    }
    std::atomic<bool> cancel{false};
    std::atomic<std::size_t> next{0}, facesDone{0}, prototypesDone{0};
    std::mutex mutex;
    std::condition_variable done;
    const auto report = [&] {
        const double fraction = totalFaces ? double(facesDone.load()) / double(totalFaces) : 1.0;
        if (options.progress && !options.progress(from + (to - from) * fraction))
            cancel = true;
    };
    const auto work = [&] {
        while (!cancel) {
            const std::size_t k = next++;
            if (k >= parallel.size())
                return;
            Prototype& prototype = prototypes[parallel[k]];
            tessellate(prototype, options, cancel);
            facesDone += std::size_t(prototype.faces);
            {
                const std::lock_guard lock(mutex);
                ++prototypesDone;
            }
            done.notify_one();
        }
    };
    const unsigned cores = gpu::usableCores();
    const std::size_t threadCount =
        std::min<std::size_t>(parallel.size(), options.threads > 0 ? std::size_t(options.threads) : cores);
    report();
    std::vector<std::thread> workers;
    for (std::size_t t = 0; t < threadCount; ++t)
        workers.emplace_back(work);
    {
        std::unique_lock lock(mutex);
        while (prototypesDone < parallel.size() && !cancel) {
            done.wait_for(lock, std::chrono::milliseconds(50));
            lock.unlock();
            report();
            lock.lock();
        }
    }
    for (std::thread& worker : workers)
        worker.join();
    for (std::size_t p : serial) {
        if (cancel)
            break;
        tessellate(prototypes[p], options, cancel);
        facesDone += std::size_t(prototypes[p].faces);
        report();
    }
    if (cancel)
        cancelled(path);
}

// The assembly of the scene: one part per instance, one geometry per prototype and shape
// matrix (reflections and scale of a placement are folded into the geometry).
Assembly buildAssembly(CadScene& scene, const QString& path, const QString& format)
{
    Assembly assembly;
    assembly.sourcePath = QFileInfo(path).absoluteFilePath();
    assembly.format = format;
    assembly.units = format == QLatin1String("brep") ? QStringLiteral("unspecified") : QStringLiteral("mm");
    assembly.up = Eigen::Vector3d::UnitZ();
    assembly.dropped = std::move(scene.dropped);
    assembly.warnings = std::move(scene.warnings);
    if (scene.curveOnlyShapes > 0)
        assembly.warnings << importTr("%n shape(s) of only curves or points (construction geometry) were left out",
                                      nullptr, scene.curveOnlyShapes);
    for (const Prototype& prototype : scene.prototypes)
        if (!prototype.warning.isEmpty())
            assembly.warnings << prototype.warning;
    std::map<std::pair<int, std::vector<double>>, int> geometryByKey;
    for (const Instance& instance : scene.instances) {
        const Prototype& prototype = scene.prototypes[std::size_t(instance.prototype)];
        if (!prototype.problem.isEmpty()) {
            assembly.dropped.push_back({instance.nodePath, prototype.problem});
            continue;
        }
        if (!instance.world.allFinite()) {
            assembly.dropped.push_back({instance.nodePath, importTr("its transform has NaN or infinite entries")});
            continue;
        }
        Part part;
        Eigen::Matrix3d shape;
        splitRigid(instance.world, part.transform, shape);
        part.name = instance.name;
        part.nodePath = instance.nodePath;
        part.visible = instance.visible;
        if (instance.colour)
            part.colour = *instance.colour;
        const auto key = std::make_pair(instance.prototype, std::vector<double>(shape.data(), shape.data() + 9));
        if (auto known = geometryByKey.find(key); known != geometryByKey.end()) {
            if (known->second < 0)
                continue;
            part.geometry = known->second;
            ++assembly.instancing.fileInstances;
        } else {
            gpu::TriangleMesh mesh = prototype.mesh;
            applyShape(mesh, shape);
            Geometry geometry;
            geometry.name = prototype.name;
            const QString reason = prepareGeometry(std::move(mesh), geometry);
            if (!reason.isEmpty()) {
                geometryByKey[key] = -1;
                assembly.dropped.push_back({instance.nodePath, reason});
                continue;
            }
            part.geometry = int(assembly.geometries.size());
            geometryByKey[key] = part.geometry;
            assembly.geometries.push_back(std::move(geometry));
        }
        assembly.parts.push_back(std::move(part));
    }
    return assembly;
}

}  // namespace

Assembly importCadAssembly(const QString& path, const QString& suffix, const ImportOptions& options)
{
    const QString format = suffix == QLatin1String("stp")   ? QStringLiteral("step")
                           : suffix == QLatin1String("igs") ? QStringLiteral("iges")
                           : suffix == QLatin1String("brp") ? QStringLiteral("brep")
                                                            : suffix;
    if (options.progress && !options.progress(0.0))
        cancelled(path);
    CadScene scene;
    {
        const std::lock_guard lock(readerMutex());
        silenceMessenger();
        if (format == QLatin1String("brep"))
            readBrep(path, scene);
        else
            readXde(path, format, options, scene);
    }
    if (scene.instances.empty() && scene.dropped.empty())
        throw ImportError(importTr("%1: the file contains no shapes").arg(path).toStdString());
    tessellateAll(scene.prototypes, path, options, 0.4, 0.95);
    // Shapes can hold far more triangles than a mesh file of the same size: check the unique count too.
    std::size_t uniqueTriangles = 0;
    for (const Prototype& prototype : scene.prototypes)
        uniqueTriangles += prototype.mesh.triangles.size();
    if (uniqueTriangles > options.maximumTriangles)
        throw ImportError(importTr("%1: %2 triangles exceed the import limit of %3 (try a larger deflection)")
                              .arg(path)
                              .arg(qulonglong(uniqueTriangles))
                              .arg(qulonglong(options.maximumTriangles))
                              .toStdString());
    Assembly assembly = buildAssembly(scene, path, format);
    finishImport(assembly, path, options);
    return assembly;
}

}  // namespace unbolt::model::detail
