// Writers of B-rep test files through Open CASCADE (cad_test_files.h).
#include "cad_test_files.h"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IGESCAFControl_Writer.hxx>
#include <IGESControl_Controller.hxx>
#include <Interface_Static.hxx>
#include <Quantity_Color.hxx>
#include <STEPCAFControl_Writer.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopoDS_Compound.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_ColorTool.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <gp_Pln.hxx>

#include <QFileInfo>

#include <stdexcept>

namespace unbolt::model::test {
namespace {

TopLoc_Location placement(double x, double y, double z, double degreesAboutZ = 0)
{
    gp_Trsf rotation, translation;
    rotation.SetRotation(gp::OZ(), degreesAboutZ * M_PI / 180.0);
    translation.SetTranslation(gp_Vec(x, y, z));
    return TopLoc_Location(translation * rotation);
}

TDF_Label namedShape(const Handle(XCAFDoc_ShapeTool) & shapes, const TopoDS_Shape& shape, const char* name)
{
    const TDF_Label label = shapes->AddShape(shape, false);
    TDataStd_Name::Set(label, name);
    return label;
}

TDF_Label namedAssembly(const Handle(XCAFDoc_ShapeTool) & shapes, const char* name)
{
    const TDF_Label label = shapes->NewShape();
    TDataStd_Name::Set(label, name);
    return label;
}

}  // namespace

void writeBench(const QString& path, const BenchOptions& options)
{
    const Handle(XCAFApp_Application) application = XCAFApp_Application::GetApplication();
    Handle(TDocStd_Document) document;
    application->NewDocument("MDTV-XCAF", document);
    const Handle(XCAFDoc_ShapeTool) shapes = XCAFDoc_DocumentTool::ShapeTool(document->Main());
    const Handle(XCAFDoc_ColorTool) colours = XCAFDoc_DocumentTool::ColorTool(document->Main());

    const TDF_Label plate = namedShape(shapes, BRepPrimAPI_MakeBox(100, 60, 5).Shape(), "plate");
    colours->SetColor(plate, Quantity_Color(benchColour[0], benchColour[1], benchColour[2], Quantity_TOC_RGB),
                      XCAFDoc_ColorSurf);
    const TDF_Label bracket = namedShape(shapes, BRepPrimAPI_MakeBox(20, 10, 30).Shape(), "bracket");
    const TDF_Label bolt = namedShape(shapes, BRepPrimAPI_MakeCylinder(3, 40).Shape(), "bolt");

    const TDF_Label sub = namedAssembly(shapes, "bracket-assembly");
    shapes->AddComponent(sub, bracket, TopLoc_Location());
    shapes->AddComponent(sub, bolt, placement(5, 5, -10));
    shapes->AddComponent(sub, bolt, placement(15, 5, -10));

    const TDF_Label root = namedAssembly(shapes, "bench");
    shapes->AddComponent(root, plate, TopLoc_Location());
    shapes->AddComponent(root, sub, placement(10, 20, 5));
    shapes->AddComponent(root, sub, placement(80, 10, 5, 90));
    if (options.emptyProduct) {
        BRep_Builder builder;
        TopoDS_Compound empty;
        builder.MakeCompound(empty);
        shapes->AddComponent(root, namedShape(shapes, empty, "nothing"), placement(0, 0, 50));
    }
    shapes->UpdateAssemblies();

    const QByteArray file = path.toUtf8();
    const QString suffix = QFileInfo(path).suffix().toLower();
    bool written = false;
    if (suffix == QLatin1String("step") || suffix == QLatin1String("stp")) {
        STEPCAFControl_Writer writer;
        writer.SetColorMode(true);
        writer.SetNameMode(true);
        written = writer.Transfer(document, STEPControl_AsIs) && writer.Write(file.constData()) == IFSelect_RetDone;
    } else {
        // Solids as IGES B-rep entities (MSBO), not as loose trimmed surfaces.
        IGESControl_Controller::Init();
        Interface_Static::SetIVal("write.iges.brep.mode", 1);
        IGESCAFControl_Writer writer;
        writer.SetColorMode(true);
        writer.SetNameMode(true);
        written = writer.Transfer(document) && writer.Write(file.constData());
    }
    application->Close(document);
    if (!written)
        throw std::runtime_error("cannot write " + path.toStdString());
}

void writeBrepBoxes(const QString& path, const std::vector<BoxSpec>& boxes, bool unboundedFace)
{
    BRep_Builder builder;
    TopoDS_Compound compound;
    builder.MakeCompound(compound);
    for (const BoxSpec& box : boxes)
        builder.Add(compound, BRepPrimAPI_MakeBox(gp_Pnt(box.min.x(), box.min.y(), box.min.z()),
                                                  gp_Pnt(box.max.x(), box.max.y(), box.max.z()))
                                  .Shape());
    if (unboundedFace)
        builder.Add(compound, BRepBuilderAPI_MakeFace(gp_Pln(gp::XOY())).Shape());
    if (!BRepTools::Write(compound, path.toUtf8().constData()))
        throw std::runtime_error("cannot write " + path.toStdString());
}

void writeBrepCylinder(const QString& path, double radius, double height)
{
    if (!BRepTools::Write(BRepPrimAPI_MakeCylinder(radius, height).Shape(), path.toUtf8().constData()))
        throw std::runtime_error("cannot write " + path.toStdString());
}

}  // namespace unbolt::model::test
