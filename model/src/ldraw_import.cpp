// The LDraw importer (ldraw_import.h, DESIGN.md §2): the main model's references are walked in
// file order; a reference to a model file is an assembly level, one to a part file a part. Each
// part file (with its fold-in scale or mirror) is flattened once into a BFC-oriented triangle
// soup and welded: that is the shown mesh. Where welding leaves it open, a volumetric repair
// gives it a closed copy, eroded in the volume and simplified inward, for the blocking engine only.
#include "ldraw_import.h"

#include "import_support.h"
#include "ldraw_library.h"
#include "unbolt/gpu/inward_simplification.h"
#include "volumetric_repair.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <QFileInfo>
#include <QHash>
#include <QSet>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace unbolt::model {

bool volumetricRepairAvailable()
{
#ifdef UNBOLT_HAVE_OPENVDB
    return true;
#else
    return false;
#endif
}

namespace detail {

#ifndef UNBOLT_HAVE_OPENVDB
VolumetricRepair repairVolumetrically(const gpu::TriangleMesh&, const VolumetricRepairOptions&)
{
    return {};
}
#endif

namespace {

constexpr int kMaximumDepth = 64;

QString joinPath(const QString& parent, const QString& segment)
{
    return parent.isEmpty() ? segment : parent + QLatin1Char('/') + segment;
}

// "a, b, c" of the first names, "…" when there are more.
QString nameList(const QStringList& names)
{
    constexpr qsizetype shown = 8;
    QStringList list = names.mid(0, shown);
    if (names.size() > shown)
        list << QStringLiteral("…");
    return list.join(QStringLiteral(", "));
}

// A part file's faces in its own frame, wound counter-clockwise seen from outside where every
// file on the way is BFC-certified (others keep their order; preparation orients them).
class PartFlattener {
public:
    explicit PartFlattener(LDrawLibrary& library) : m_library(library) {}

    gpu::TriangleMesh flatten(const LDrawFile& part)
    {
        gpu::TriangleMesh mesh;
        add(part, Eigen::Matrix4d::Identity(), false, true, 0, mesh);
        return mesh;
    }
    const QStringList& missing() const { return m_missing; }

private:
    void add(const LDrawFile& file, const Eigen::Matrix4d& m, bool invert, bool certified, int depth,
             gpu::TriangleMesh& mesh)
    {
        const bool mirrored = m.topLeftCorner<3, 3>().determinant() < 0;
        const bool oriented = certified && file.certified;
        for (const LDrawLine& line : file.lines) {
            if (line.type == 1) {
                const LDrawFile* sub = m_library.find(line.file);
                if (!sub) {
                    if (!m_missing.contains(line.file))
                        m_missing << line.file;
                    continue;
                }
                if (depth < kMaximumDepth)
                    add(*sub, m * line.matrix, invert != line.invert, oriented, depth + 1, mesh);
                continue;
            }
            const auto base = std::uint32_t(mesh.vertices.size());
            for (int k = 0; k < line.type; ++k)
                mesh.vertices.push_back((m * line.points[std::size_t(k)].homogeneous()).head<3>());
            // BFC: the file's winding, reversed by a mirroring placement and by INVERTNEXT.
            const bool reverse = oriented && (line.clockwise != (mirrored != invert));
            auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
                mesh.triangles.push_back(reverse ? gpu::Triangle{base + a, base + c, base + b}
                                                 : gpu::Triangle{base + a, base + b, base + c});
            };
            triangle(0, 1, 2);
            if (line.type == 4)
                triangle(0, 2, 3);
        }
    }

    LDrawLibrary& m_library;
    QStringList m_missing;
};

struct ClosingCounts {
    int repaired = 0;
    QStringList skinned;
    double largestErosion = 0;
};

// One volumetric closing of `mesh` at `voxel`, prepared; nothing where the repair gave nothing.
struct Closing {
    gpu::PreparedMesh closed;
    VolumetricRepair repair;
};

std::optional<Closing> closeAtVoxel(const gpu::TriangleMesh& mesh, double voxel, const ImportOptions& options)
{
    VolumetricRepairOptions repair;
    repair.voxelSize = voxel;
    repair.adaptivity = options.repairAdaptivity;
    repair.erosion = options.repairErosion;
    repair.erosionPerVoxel = kMeshingDeviationVoxels;
    for (int attempt = 0; attempt < 2; ++attempt) {
        VolumetricRepair repaired = repairVolumetrically(mesh, repair);
        if (repaired.mesh.triangles.empty())
            return std::nullopt;
        gpu::PreparedMesh closed = gpu::prepareMesh(repaired.mesh);
        // Adaptive meshing can leave a crack where thin walls meet: one voxel per quad instead.
        if (!closed.report.closed && attempt == 0 && repair.adaptivity > 0) {
            repair.adaptivity = 0;
            continue;
        }
        if (closed.mesh.triangles.empty())
            return std::nullopt;
        repaired.mesh = {};
        return Closing{std::move(closed), std::move(repaired)};
    }
    return std::nullopt;
}

// The closed copy simplified inward by `voxels` of its voxel, where that gives fewer triangles:
// the repair tiles a brick's flat faces with one quad per voxel, which become a few big
// triangles. Flat faces stay where they were (outward by at most 1e-3 of the bound, inward by
// the repair's scatter of a few hundredths of a voxel), so coplanar faces of neighbouring bricks
// stay as far apart as the erosion put them and their contact holds. The simplified copy lies
// inside the repaired one, so it is eroded by at least the repair's erosion everywhere: the
// recorded Geometry::closingErosion, which the engine and the contact tolerance rely on, stays
// a valid bound (convex edges and curved faces are cut by up to the error bound more; a stud
// 4 LDU high keeps its sides at a bound of 1 LDU).
void simplifyClosing(Closing& closing, double voxels)
{
    if (!(voxels > 0))
        return;
    std::optional<gpu::TriangleMesh> simplified =
        gpu::simplifiedWithoutNewCrossings(closing.closed.mesh, voxels * closing.repair.voxelSize);
    if (simplified && simplified->triangles.size() < closing.closed.mesh.triangles.size())
        closing.closed.mesh = std::move(*simplified);
}

// Weld (the shown mesh); where that does not give one closed shell (LDraw parts are separate
// surface pieces that meet in T-junctions or overlap), the volumetric repair gives the closed
// copy for blocking. Returns why the part has no geometry, or an empty string.
QString closeGeometry(const gpu::TriangleMesh& soup, Geometry& geometry, const ImportOptions& options,
                      ClosingCounts& counts)
{
    const QString reason = prepareGeometry(soup, geometry);
    const bool oneClosedShell = geometry.preparation.closed && geometry.preparation.shells == 1;
    if (!reason.isEmpty() || oneClosedShell || !options.volumetricRepair || !volumetricRepairAvailable())
        return reason;
    // At least 8 voxels across the part's thinnest extent, so slender parts (antennas, bars)
    // keep their shape; at most the chosen voxel, which keeps bricks' triangle counts low.
    const gpu::BoundingBox box = gpu::boundingBox(geometry.mesh);
    const double thinnest = (box.max - box.min).minCoeff();
    const double finest = options.repairVoxelSize / 4;
    double voxel = std::clamp(thinnest / 8, finest, options.repairVoxelSize);
    std::optional<Closing> closing = closeAtVoxel(geometry.mesh, voxel, options);
    // The erosion grows with the voxel: walls thinner than twice it break into pieces, which a
    // finer voxel (and so a smaller erosion) keeps whole.
    if (closing && closing->closed.report.shells > 1 && voxel / 2 >= finest)
        if (std::optional<Closing> finer = closeAtVoxel(geometry.mesh, voxel / 2, options);
            finer && finer->closed.report.shells < closing->closed.report.shells)
            closing = std::move(finer);
    if (!closing)
        return {};
    simplifyClosing(*closing, options.repairSimplificationVoxels);
    geometry.blockingMesh = std::move(closing->closed.mesh);
    geometry.closingVoxel = closing->repair.voxelSize;
    geometry.closingErosion = closing->repair.erosion;
    ++counts.repaired;
    counts.largestErosion = std::max(counts.largestErosion, closing->repair.erosion);
    if (closing->repair.skinned)
        counts.skinned << geometry.name;
    return {};
}

class ModelWalk {
public:
    ModelWalk(LDrawLibrary& library, Assembly& assembly) : m_library(library), m_assembly(assembly), m_parts(library) {}

    void walk()
    {
        visit(m_library.mainModel(), Eigen::Matrix4d::Identity(), 16, QString(), 0);
        if (!m_anySteps)
            for (Part& part : m_assembly.parts)
                part.officialStep = -1;
    }

    // Closes every geometry and drops the parts of those that give none.
    void closeGeometries(const ImportOptions& options, const QString& path)
    {
        ClosingCounts counts;
        std::vector<int> renumbered(m_soups.size(), -1);
        std::vector<Geometry> kept;
        for (std::size_t g = 0; g < m_soups.size(); ++g) {
            if (options.progress && !options.progress(0.1 + 0.85 * double(g) / double(m_soups.size())))
                throw ImportError(importTr("%1: import cancelled").arg(path).toStdString());
            Geometry& geometry = m_assembly.geometries[g];
            const QString reason = closeGeometry(m_soups[g], geometry, options, counts);
            m_soups[g] = {};
            if (!reason.isEmpty()) {
                m_failed[int(g)] = reason;
                continue;
            }
            renumbered[g] = int(kept.size());
            kept.push_back(std::move(geometry));
        }
        m_assembly.geometries = std::move(kept);
        std::vector<Part> parts;
        for (Part& part : m_assembly.parts) {
            if (renumbered[std::size_t(part.geometry)] < 0) {
                m_assembly.dropped.push_back({part.nodePath, m_failed[part.geometry]});
                continue;
            }
            part.geometry = renumbered[std::size_t(part.geometry)];
            parts.push_back(std::move(part));
        }
        m_assembly.parts = std::move(parts);
        m_assembly.importErosion = counts.largestErosion;
        reportProblems(options, counts);
    }

    std::size_t soupTriangles() const { return m_soupTriangles; }

private:
    void visit(const LDrawFile& file, const Eigen::Matrix4d& world, int colour, const QString& path, int depth)
    {
        if (depth > kMaximumDepth || m_active.contains(&file)) {
            m_assembly.warnings << importTr("sub-model \"%1\" is nested too deep or contains itself; the repeat was "
                                            "skipped")
                                       .arg(file.name);
            return;
        }
        m_active.insert(&file);
        m_anySteps = m_anySteps || file.steps > 0;
        QHash<QString, int> uses;
        std::vector<std::size_t> pending;  // parts of the current step
        int currentStep = 0;
        auto finishStep = [&] {
            if (pending.empty())
                return;
            ++m_stepCount;
            for (std::size_t p : pending)
                m_assembly.parts[p].officialStep = m_stepCount;
            pending.clear();
        };
        for (const LDrawLine& line : file.lines) {
            if (line.type != 1) {
                ++m_looseFaces;
                continue;
            }
            if (line.step != currentStep) {
                finishStep();
                currentStep = line.step;
            }
            const int resolved = line.colour == 16 || line.colour == 24 ? colour : line.colour;
            const Eigen::Matrix4d placed = world * line.matrix;
            const LDrawFile* referenced = m_library.find(line.file);
            if (!referenced) {
                if (!m_missingParts.contains(line.file))
                    m_missingParts << line.file;
                m_assembly.dropped.push_back(
                    {joinPath(path, line.file), importTr("part file \"%1\" not found").arg(line.file)});
                continue;
            }
            if (referenced->kind == LDrawKind::Model) {
                // A sub-model: an assembly level, named by its file (numbered where it repeats).
                const int use = ++uses[normalizedLDrawName(referenced->name)];
                const QString segment =
                    use > 1 ? QStringLiteral("%1#%2").arg(referenced->name).arg(use) : referenced->name;
                visit(*referenced, placed, resolved, joinPath(path, segment), depth + 1);
                continue;
            }
            if (const std::optional<std::size_t> part = addPart(*referenced, placed, resolved, path))
                pending.push_back(*part);
        }
        finishStep();
        m_active.remove(&file);
    }

    std::optional<std::size_t> addPart(const LDrawFile& file, const Eigen::Matrix4d& placed, int colour,
                                       const QString& path)
    {
        const QString nodePath = joinPath(path, file.name);
        if (!placed.allFinite()) {
            m_assembly.dropped.push_back({nodePath, importTr("its transform has NaN or infinite entries")});
            return std::nullopt;
        }
        Part part;
        Eigen::Matrix3d shape;
        splitRigid(placed, part.transform, shape);
        if (!(std::abs(shape.determinant()) > 1e-12)) {
            m_assembly.dropped.push_back({nodePath, importTr("its transform is singular (flattened to a plane)")});
            return std::nullopt;
        }
        // LDraw writes rotations rounded to a few decimals (0.866 for cos 30°): what remains of
        // such a matrix after the rotation is split off is rounding, not a scale.
        if ((shape - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 2e-3)
            shape.setIdentity();
        // One geometry per part file and fold-in shape, whatever the colour.
        std::vector<long long> shapeKey;
        for (int k = 0; k < 9; ++k)
            shapeKey.push_back(std::llround(shape(k % 3, k / 3) * 1e3));
        const auto key = std::make_pair(normalizedLDrawName(file.name), shapeKey);
        auto known = m_geometryByKey.find(key);
        if (known == m_geometryByKey.end()) {
            gpu::TriangleMesh soup = m_parts.flatten(file);
            applyShape(soup, shape);
            if (soup.triangles.empty()) {
                m_assembly.dropped.push_back({nodePath, importTr("part file \"%1\" has no faces").arg(file.name)});
                m_geometryByKey[key] = -1;
                return std::nullopt;
            }
            Geometry geometry;
            geometry.name = file.name;
            known = m_geometryByKey.emplace(key, int(m_assembly.geometries.size())).first;
            m_assembly.geometries.push_back(std::move(geometry));
            m_soupTriangles += soup.triangles.size();
            m_soups.push_back(std::move(soup));
        } else if (known->second < 0) {
            m_assembly.dropped.push_back({nodePath, importTr("part file \"%1\" has no faces").arg(file.name)});
            return std::nullopt;
        } else {
            ++m_assembly.instancing.fileInstances;
        }
        part.geometry = known->second;
        part.nodePath = nodePath;
        part.name = file.description.isEmpty() ? file.name : file.description;
        if (const auto rgba = ldrawColour(colour, m_library.colourDefinitions()))
            part.colour = *rgba;
        else if (colour != 16 && !m_unknownColours.contains(QString::number(colour)))
            m_unknownColours << QString::number(colour);
        m_assembly.parts.push_back(std::move(part));
        return m_assembly.parts.size() - 1;
    }

    void reportProblems(const ImportOptions& options, const ClosingCounts& counts)
    {
        QStringList& w = m_assembly.warnings;
        if (!m_missingParts.isEmpty())
            w << importTr("%n part file(s) not found, their parts were not imported: %1", nullptr,
                          int(m_missingParts.size()))
                     .arg(nameList(m_missingParts));
        if (!m_parts.missing().isEmpty())
            w << importTr("%n primitive or sub-part file(s) not found, the parts using them lack that geometry: %1",
                          nullptr, int(m_parts.missing().size()))
                     .arg(nameList(m_parts.missing()));
        if (!m_unknownColours.isEmpty())
            w << importTr("unknown LDraw colour codes, shown grey: %1").arg(nameList(m_unknownColours));
        if (m_looseFaces > 0)
            w << importTr("%n face(s) outside any part file were ignored", nullptr, m_looseFaces);
        if (counts.repaired > 0)
            w << importTr("%n open part(s) closed by a volumetric repair", nullptr, counts.repaired);
        if (!counts.skinned.isEmpty())
            w << importTr("%n part(s) with holes too wide to tell inside from outside, closed as a thin skin: %1",
                          nullptr, int(counts.skinned.size()))
                     .arg(nameList(counts.skinned));
        if (options.volumetricRepair && !volumetricRepairAvailable())
            w << importTr("this build of Unbolt has no OpenVDB, so open LDraw parts stay open and their blocking "
                          "is less reliable (rebuild with -DUNBOLT_OPENVDB=ON)");
    }

    LDrawLibrary& m_library;
    Assembly& m_assembly;
    PartFlattener m_parts;
    std::map<std::pair<QString, std::vector<long long>>, int> m_geometryByKey;  // -1: no faces
    std::vector<gpu::TriangleMesh> m_soups;                                     // per geometry
    std::map<int, QString> m_failed;
    std::size_t m_soupTriangles = 0;
    QSet<const LDrawFile*> m_active;
    QStringList m_missingParts, m_unknownColours;
    int m_looseFaces = 0;
    int m_stepCount = -1;
    bool m_anySteps = false;
};

}  // namespace

Assembly importLDrawAssembly(const QString& path, const ImportOptions& options)
{
    LDrawLibrary library(path, options.ldrawLibrary);
    Assembly assembly;
    assembly.sourcePath = QFileInfo(path).absoluteFilePath();
    assembly.format = QFileInfo(path).suffix().toLower();
    assembly.units = QStringLiteral("LDU");  // 1 LDU = 0.4 mm
    assembly.up = -Eigen::Vector3d::UnitY();
    ModelWalk walk(library, assembly);
    walk.walk();
    if (walk.soupTriangles() > options.maximumTriangles)
        throw ImportError(importTr("%1: %2 triangles exceed the import limit of %3")
                              .arg(path)
                              .arg(qulonglong(walk.soupTriangles()))
                              .arg(qulonglong(options.maximumTriangles))
                              .toStdString());
    if (options.progress && !options.progress(0.1))
        throw ImportError(importTr("%1: import cancelled").arg(path).toStdString());
    walk.closeGeometries(options, path);
    finishImport(assembly, path, options);
    return assembly;
}

}  // namespace detail
}  // namespace unbolt::model
