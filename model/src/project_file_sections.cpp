// Writing and reading the project file's sections (see project_file_sections.h).
#include "project_file_sections.h"

#include "project_codec.h"
#include "step_view_file.h"
#include "unbolt/gpu/contact_serialization.h"
#include "unbolt/model/project_file.h"

#include <Eigen/LU>

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace unbolt::model::sections {
namespace {

using sqlite::ContentHash;
using sqlite::Database;
using sqlite::Statement;

const char* const kSchema[] = {
    "CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    "CREATE TABLE IF NOT EXISTS sections (name TEXT PRIMARY KEY, revision TEXT NOT NULL, checksum INTEGER NOT NULL)",
    // model
    "CREATE TABLE IF NOT EXISTS model_info (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    "CREATE TABLE IF NOT EXISTS geometries (id INTEGER PRIMARY KEY, name TEXT NOT NULL, vertices BLOB NOT NULL, "
    "triangles BLOB NOT NULL, preparation TEXT NOT NULL)",
    "CREATE TABLE IF NOT EXISTS placements (id INTEGER PRIMARY KEY, node_path TEXT NOT NULL, "
    "geometry INTEGER NOT NULL REFERENCES geometries(id), placement BLOB NOT NULL)",
    // open geometries closed for blocking only (schema version 4; older files have none)
    "CREATE TABLE IF NOT EXISTS blocking_meshes (geometry INTEGER PRIMARY KEY REFERENCES geometries(id), "
    "vertices BLOB NOT NULL, triangles BLOB NOT NULL, voxel REAL NOT NULL, deviation REAL NOT NULL)",
    // the erosion a closed copy already has, where not 0 (older files have none: read as 0)
    "CREATE TABLE IF NOT EXISTS blocking_mesh_erosions (geometry INTEGER PRIMARY KEY REFERENCES geometries(id), "
    "erosion REAL NOT NULL)",
    "CREATE TABLE IF NOT EXISTS dropped_parts (id INTEGER PRIMARY KEY, node_path TEXT NOT NULL, reason TEXT NOT NULL)",
    "CREATE TABLE IF NOT EXISTS import_warnings (id INTEGER PRIMARY KEY, text TEXT NOT NULL)",
    // blocking data
    "CREATE TABLE IF NOT EXISTS blocking (id INTEGER PRIMARY KEY CHECK (id = 1), settings TEXT NOT NULL, "
    "statistics TEXT NOT NULL, reports TEXT NOT NULL, store BLOB NOT NULL, contacts BLOB NOT NULL)",
    // a store bigger than one chunk, in order (blocking.store is then empty); schema version 3
    "CREATE TABLE IF NOT EXISTS blocking_chunks (id INTEGER PRIMARY KEY, bytes BLOB NOT NULL)",
    // document
    "CREATE TABLE IF NOT EXISTS parts (id INTEGER PRIMARY KEY REFERENCES placements(id), name TEXT NOT NULL, "
    "colour BLOB NOT NULL, visible INTEGER NOT NULL)",
    "CREATE TABLE IF NOT EXISTS partitions (id INTEGER PRIMARY KEY, name TEXT NOT NULL, parts BLOB NOT NULL)",
    "CREATE TABLE IF NOT EXISTS designated (id INTEGER PRIMARY KEY, parts BLOB NOT NULL, motion BLOB NOT NULL)",
    "CREATE TABLE IF NOT EXISTS excluded (id INTEGER PRIMARY KEY, x REAL NOT NULL, y REAL NOT NULL, "
    "z REAL NOT NULL, tolerance REAL NOT NULL)",
    "CREATE TABLE IF NOT EXISTS targets (part INTEGER PRIMARY KEY)",
    "CREATE TABLE IF NOT EXISTS settings (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    "CREATE TABLE IF NOT EXISTS sequence (id INTEGER PRIMARY KEY CHECK (id = 1), plan BLOB NOT NULL)",
    "CREATE TABLE IF NOT EXISTS step_notes (id INTEGER PRIMARY KEY, parts BLOB NOT NULL, title TEXT NOT NULL, "
    "notes TEXT NOT NULL)",
};

template <typename T>
std::span<const std::uint8_t> bytesOf(const std::vector<T>& values)
{
    return {reinterpret_cast<const std::uint8_t*>(values.data()), values.size() * sizeof(T)};
}

template <typename T>
std::vector<T> fromBytes(std::span<const std::uint8_t> bytes)
{
    std::vector<T> values(bytes.size() / sizeof(T));
    if (!values.empty())
        std::memcpy(static_cast<void*>(values.data()), bytes.data(), values.size() * sizeof(T));
    return values;
}

QString number(double x)
{
    return QString::number(x, 'g', 17);
}

QString json(const QJsonObject& object)
{
    return QString::fromUtf8(QJsonDocument(object).toJson(QJsonDocument::Compact));
}

QJsonObject parseJson(const QString& text)
{
    return QJsonDocument::fromJson(text.toUtf8()).object();
}

// The checksum covers the section's revision too: a damaged revision would otherwise read as
// another preprocessing.
void storeSection(Database& db, const char* name, const QString& revision, ContentHash hash)
{
    hash.add(revision);
    Statement s(db, "INSERT OR REPLACE INTO sections (name, revision, checksum) VALUES (?, ?, ?)");
    s.bind(1, QString::fromLatin1(name)).bind(2, revision).bind(3, std::int64_t(hash.value())).run();
}

void clear(Database& db, std::initializer_list<const char*> tables)
{
    for (const char* table : tables)
        db.exec((std::string("DELETE FROM ") + table).c_str());
}

// Compares the stored checksum of `section` (over its rows and its revision) with `hash`.
void checkHash(Database& db, const char* section, ContentHash hash)
{
    Statement s(db, "SELECT revision, checksum FROM sections WHERE name = ?");
    s.bind(1, QString::fromLatin1(section));
    if (!s.next())
        throw DamagedSection{tr("the %1 section is missing").arg(QLatin1String(section))};
    hash.add(s.text(0));
    if (s.integer(1) != hash.value())
        throw DamagedSection{tr("checksum mismatch in the %1 section").arg(QLatin1String(section))};
}

QJsonObject countsJson(const gpu::PrimitiveCounts& c)
{
    return {{QStringLiteral("fv"), qint64(c.faceVertex)},
            {QStringLiteral("vf"), qint64(c.vertexFace)},
            {QStringLiteral("ee"), qint64(c.edgeEdge)}};
}

gpu::PrimitiveCounts countsFromJson(const QJsonObject& o)
{
    return {std::size_t(o[QStringLiteral("fv")].toInteger()), std::size_t(o[QStringLiteral("vf")].toInteger()),
            std::size_t(o[QStringLiteral("ee")].toInteger())};
}

// Seconds and exhaustion are stored as text with 17 digits so that they read back exactly.
QJsonObject statisticsJson(const gpu::PreprocessStatistics& s)
{
    return {{QStringLiteral("parts"), qint64(s.parts)},
            {QStringLiteral("placed_triangles"), qint64(s.placedTriangles)},
            {QStringLiteral("catalog_entries"), qint64(s.catalogEntries)},
            {QStringLiteral("pairs"), qint64(s.pairs)},
            {QStringLiteral("exhaustion"), number(s.exhaustion)},
            {QStringLiteral("entries_with_primitives"), qint64(s.entriesWithPrimitives)},
            {QStringLiteral("pairs_sampled"), qint64(s.pairsSampled)},
            {QStringLiteral("primitives_candidates"), countsJson(s.primitivesCandidates)},
            {QStringLiteral("primitives_kept"), countsJson(s.primitivesKept)},
            {QStringLiteral("seconds"),
             QJsonArray{number(s.secondsPreparation), number(s.secondsCatalog), number(s.secondsContacts),
                        number(s.secondsSampling), number(s.secondsTotal)}},
            {QStringLiteral("backend"), QLatin1String(gpu::backendName(s.backend))}};
}

gpu::PreprocessStatistics statisticsFromJson(const QJsonObject& o)
{
    gpu::PreprocessStatistics s;
    s.parts = std::size_t(o[QStringLiteral("parts")].toInteger());
    s.placedTriangles = std::size_t(o[QStringLiteral("placed_triangles")].toInteger());
    s.catalogEntries = std::size_t(o[QStringLiteral("catalog_entries")].toInteger());
    s.pairs = std::size_t(o[QStringLiteral("pairs")].toInteger());
    s.exhaustion = o[QStringLiteral("exhaustion")].toString().toDouble();
    s.entriesWithPrimitives = std::size_t(o[QStringLiteral("entries_with_primitives")].toInteger());
    s.pairsSampled = std::size_t(o[QStringLiteral("pairs_sampled")].toInteger());
    s.primitivesCandidates = countsFromJson(o[QStringLiteral("primitives_candidates")].toObject());
    s.primitivesKept = countsFromJson(o[QStringLiteral("primitives_kept")].toObject());
    const QJsonArray seconds = o[QStringLiteral("seconds")].toArray();
    double* fields[] = {&s.secondsPreparation, &s.secondsCatalog, &s.secondsContacts, &s.secondsSampling,
                        &s.secondsTotal};
    for (qsizetype i = 0; i < 5 && i < seconds.size(); ++i)
        *fields[i] = seconds[i].toString().toDouble();
    s.backend =
        o[QStringLiteral("backend")].toString() == QLatin1String("cuda") ? gpu::Backend::Cuda : gpu::Backend::Cpu;
    return s;
}

void putKeyValues(Database& db, const char* table, const std::vector<std::pair<QString, QString>>& rows,
                  ContentHash* hash)
{
    Statement s(db, (std::string("INSERT INTO ") + table + " (key, value) VALUES (?, ?)").c_str());
    s.hashInto(hash);
    for (const auto& [key, value] : rows)
        s.bind(1, key).bind(2, value).run();
}

std::map<QString, QString> keyValues(Database& db, const char* table, ContentHash* hash)
{
    Statement s(db, (std::string("SELECT key, value FROM ") + table + " ORDER BY rowid").c_str());
    s.hashInto(hash);
    std::map<QString, QString> values;
    while (s.next()) {
        const QString key = s.text(0);
        values[key] = s.text(1);
    }
    return values;
}

QString optionalNumber(const std::optional<double>& x)
{
    return x ? number(*x) : QString();
}

std::optional<double> optionalNumberFrom(const QString& text)
{
    if (text.isEmpty())
        return std::nullopt;
    return text.toDouble();
}

}  // namespace

QString tr(const char* text)
{
    return QCoreApplication::translate("unbolt::model::ProjectFile", text);
}

QJsonArray stepKeyJson(const StepKey& key)
{
    QJsonArray parts;
    for (std::uint32_t p : key)
        parts.append(qint64(p));
    return parts;
}

StepKey stepKeyFrom(const QJsonValue& parts, std::size_t partCount, const DamagedSection& damaged)
{
    StepKey key;
    for (const QJsonValue& p : parts.toArray()) {
        const qint64 part = p.toInteger(-1);
        if (part < 0 || std::size_t(part) >= partCount || (!key.empty() && std::uint32_t(part) <= key.back()))
            throw damaged;
        key.push_back(std::uint32_t(part));
    }
    return key;
}

void createTables(Database& db)
{
    for (const char* statement : kSchema)
        db.exec(statement);
}

void writeMeta(Database& db, const std::vector<std::pair<QString, QString>>& extra)
{
    clear(db, {"meta"});
    std::vector<std::pair<QString, QString>> rows{
        {QStringLiteral("schema_version"), QString::number(kProjectSchemaVersion)},
        {QStringLiteral("application"), QStringLiteral("Unbolt")}};
    rows.insert(rows.end(), extra.begin(), extra.end());
    putKeyValues(db, "meta", rows, nullptr);
}

std::optional<QString> metaValue(Database& db, const QString& key)
{
    Statement s(db, "SELECT value FROM meta WHERE key = ?");
    s.bind(1, key);
    if (!s.next())
        return std::nullopt;
    return s.text(0);
}

int schemaVersion(Database& db)
{
    Statement tables(db, "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'meta'");
    if (!tables.next() || tables.integer(0) == 0)
        return -1;
    const std::optional<QString> value = metaValue(db, QStringLiteral("schema_version"));
    bool ok = false;
    const int version = value ? value->toInt(&ok) : -1;
    return ok ? version : -1;
}

std::optional<QString> sectionRevision(Database& db, const char* section)
{
    Statement s(db, "SELECT revision FROM sections WHERE name = ?");
    s.bind(1, QString::fromLatin1(section));
    if (!s.next())
        return std::nullopt;
    return s.text(0);
}

namespace {

// The parts' official building steps (LDraw "0 STEP"), space-separated; empty when none has one.
QString officialSteps(const Assembly& a)
{
    QStringList steps;
    bool any = false;
    for (const Part& part : a.parts) {
        steps << QString::number(part.officialStep);
        any = any || part.officialStep >= 0;
    }
    return any ? steps.join(QLatin1Char(' ')) : QString();
}

// A geometry's vertex and triangle blobs, checked (whole records, indices in range, finite).
gpu::TriangleMesh meshFrom(std::span<const std::uint8_t> vertices, std::span<const std::uint8_t> triangles,
                           std::size_t geometry)
{
    const QString where = tr("mesh data of geometry %1").arg(geometry);
    if (vertices.size() % sizeof(Eigen::Vector3d) != 0 || triangles.size() % sizeof(gpu::Triangle) != 0)
        throw DamagedSection{where};
    gpu::TriangleMesh mesh;
    mesh.vertices = fromBytes<Eigen::Vector3d>(vertices);
    mesh.triangles = fromBytes<gpu::Triangle>(triangles);
    for (const gpu::Triangle& t : mesh.triangles)
        for (std::uint32_t v : t)
            if (v >= mesh.vertices.size())
                throw DamagedSection{where};
    for (const Eigen::Vector3d& v : mesh.vertices)
        if (!v.allFinite())
            throw DamagedSection{tr("non-finite coordinates in geometry %1").arg(geometry)};
    return mesh;
}

// The closed copies of open geometries (a table files before schema version 4 lack).
void readBlockingMeshes(Database& db, ContentHash& hash, std::vector<Geometry>& geometries)
{
    Statement table(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'blocking_meshes'");
    if (!table.next())
        return;
    Statement closed(db,
                     "SELECT geometry, vertices, triangles, voxel, deviation FROM blocking_meshes ORDER BY geometry");
    closed.hashInto(&hash);
    while (closed.next()) {
        const std::int64_t g = closed.integer(0);
        if (g < 0 || g >= std::int64_t(geometries.size()))
            throw DamagedSection{tr("geometry numbering")};
        Geometry& geometry = geometries[std::size_t(g)];
        const std::span<const std::uint8_t> vertices = closed.blob(1), triangles = closed.blob(2);
        geometry.blockingMesh = meshFrom(vertices, triangles, std::size_t(g));
        geometry.closingVoxel = closed.real(3);
        geometry.closingDeviation = closed.real(4);
    }
    Statement erosionTable(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'blocking_mesh_erosions'");
    if (!erosionTable.next())
        return;
    Statement erosions(db, "SELECT geometry, erosion FROM blocking_mesh_erosions ORDER BY geometry");
    erosions.hashInto(&hash);
    while (erosions.next()) {
        const std::int64_t g = erosions.integer(0);
        if (g < 0 || g >= std::int64_t(geometries.size()) || geometries[std::size_t(g)].blockingMesh.triangles.empty())
            throw DamagedSection{tr("geometry numbering")};
        geometries[std::size_t(g)].closingErosion = erosions.real(1);
    }
}

}  // namespace

void writeModel(Database& db, const ProjectData& data)
{
    clear(db, {"model_info", "geometries", "blocking_meshes", "blocking_mesh_erosions", "placements", "dropped_parts",
               "import_warnings"});
    const Assembly& a = data.assembly;
    ContentHash hash;
    putKeyValues(
        db, "model_info",
        {{QStringLiteral("source"), a.sourcePath},
         {QStringLiteral("format"), a.format},
         {QStringLiteral("units"), a.units},
         {QStringLiteral("up"), QStringLiteral("%1 %2 %3").arg(number(a.up.x()), number(a.up.y()), number(a.up.z()))},
         {QStringLiteral("file_instances"), QString::number(a.instancing.fileInstances)},
         {QStringLiteral("detected_instances"), QString::number(a.instancing.detectedInstances)},
         {QStringLiteral("official_steps"), officialSteps(a)},
         {QStringLiteral("import_erosion"), number(a.importErosion)}},
        &hash);
    Statement geometries(db, "INSERT INTO geometries VALUES (?, ?, ?, ?, ?)");
    geometries.hashInto(&hash);
    for (std::size_t g = 0; g < a.geometries.size(); ++g) {
        const Geometry& geometry = a.geometries[g];
        const gpu::MeshPreparationReport& r = geometry.preparation;
        const QJsonObject preparation{{QStringLiteral("closed"), r.closed},
                                      {QStringLiteral("boundary_edges"), qint64(r.boundaryEdges)},
                                      {QStringLiteral("non_manifold_edges"), qint64(r.nonManifoldEdges)},
                                      {QStringLiteral("shells"), qint64(r.shells)}};
        geometries.bind(1, std::int64_t(g))
            .bind(2, geometry.name)
            .bind(3, bytesOf(geometry.mesh.vertices))
            .bind(4, bytesOf(geometry.mesh.triangles))
            .bind(5, json(preparation))
            .run();
    }
    Statement closed(db, "INSERT INTO blocking_meshes VALUES (?, ?, ?, ?, ?)");
    closed.hashInto(&hash);
    for (std::size_t g = 0; g < a.geometries.size(); ++g) {
        const Geometry& geometry = a.geometries[g];
        if (!geometry.blockingMesh.triangles.empty())
            closed.bind(1, std::int64_t(g))
                .bind(2, bytesOf(geometry.blockingMesh.vertices))
                .bind(3, bytesOf(geometry.blockingMesh.triangles))
                .bind(4, geometry.closingVoxel)
                .bind(5, geometry.closingDeviation)
                .run();
    }
    Statement erosions(db, "INSERT INTO blocking_mesh_erosions VALUES (?, ?)");
    erosions.hashInto(&hash);
    for (std::size_t g = 0; g < a.geometries.size(); ++g) {
        const Geometry& geometry = a.geometries[g];
        if (!geometry.blockingMesh.triangles.empty() && geometry.closingErosion != 0)
            erosions.bind(1, std::int64_t(g)).bind(2, geometry.closingErosion).run();
    }
    Statement placements(db, "INSERT INTO placements VALUES (?, ?, ?, ?)");
    placements.hashInto(&hash);
    for (std::size_t p = 0; p < a.parts.size(); ++p) {
        const Part& part = a.parts[p];
        std::vector<double> placement(part.transform.rotation.data(), part.transform.rotation.data() + 9);
        placement.insert(placement.end(), part.transform.translation.data(), part.transform.translation.data() + 3);
        placements.bind(1, std::int64_t(p))
            .bind(2, part.nodePath)
            .bind(3, std::int64_t(part.geometry))
            .bind(4, bytesOf(placement))
            .run();
    }
    Statement dropped(db, "INSERT INTO dropped_parts (node_path, reason) VALUES (?, ?)");
    dropped.hashInto(&hash);
    for (const DroppedPart& d : a.dropped)
        dropped.bind(1, d.nodePath).bind(2, d.reason).run();
    Statement warnings(db, "INSERT INTO import_warnings (text) VALUES (?)");
    warnings.hashInto(&hash);
    for (const QString& w : a.warnings)
        warnings.bind(1, w).run();
    storeSection(db, "model", data.modelRevision, hash);
}

namespace {

// Streams the store into rows of blocking_chunks of `chunkBytes` each (the last shorter), fed
// to `hash` in order. A store that fits in one chunk never reaches the table: one() hands it
// to the blocking row, as files have held it since schema version 1.
class StoreChunks {
public:
    StoreChunks(Database& db, std::size_t chunkBytes, ContentHash& hash)
        : m_insert(db, "INSERT INTO blocking_chunks (id, bytes) VALUES (?, ?)"), m_chunkBytes(chunkBytes)
    {
        m_insert.hashInto(&hash);
        m_chunk.reserve(chunkBytes);
    }
    void add(std::span<const std::uint8_t> piece)
    {
        while (!piece.empty()) {
            if (m_chunk.size() == m_chunkBytes)
                insertChunk();
            const std::size_t n = std::min(piece.size(), m_chunkBytes - m_chunk.size());
            m_chunk.insert(m_chunk.end(), piece.begin(), piece.begin() + std::ptrdiff_t(n));
            piece = piece.subspan(n);
        }
    }
    // The whole store when it took one chunk; otherwise writes the last chunk and returns none.
    std::span<const std::uint8_t> one()
    {
        if (m_rows == 0)
            return m_chunk;
        insertChunk();
        return {};
    }

private:
    void insertChunk()
    {
        m_insert.bind(1, m_rows++).bind(2, std::span<const std::uint8_t>(m_chunk)).run();
        m_chunk.clear();
    }

    Statement m_insert;
    std::size_t m_chunkBytes;
    std::vector<std::uint8_t> m_chunk;
    std::int64_t m_rows = 0;
};

// Hashes every chunk of the store into `hash`; returns their total size.
std::uint64_t hashStoreChunks(Database& db, ContentHash& hash)
{
    Statement table(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'blocking_chunks'");
    if (!table.next())
        throw DamagedSection{tr("a part of the blocking data is missing")};
    Statement chunks(db, "SELECT id, bytes FROM blocking_chunks ORDER BY id");
    chunks.hashInto(&hash);
    std::uint64_t total = 0;
    for (std::int64_t expected = 0; chunks.next(); ++expected) {
        if (chunks.integer(0) != expected)
            throw DamagedSection{tr("a part of the blocking data is missing")};
        total += chunks.blob(1).size();
    }
    return total;
}

gpu::BlockingStore readStoreChunks(Database& db, std::uint64_t totalBytes)
{
    Statement chunks(db, "SELECT bytes FROM blocking_chunks ORDER BY id");
    return gpu::BlockingStore::deserialize(
        totalBytes, [&chunks]() { return chunks.next() ? chunks.blob(0) : std::span<const std::uint8_t>(); });
}

}  // namespace

void writeBlocking(Database& db, const ProjectData& data, std::size_t storeChunkBytes)
{
    clear(db, {"blocking", "blocking_chunks"});
    ContentHash hash;
    if (data.blocking) {
        const BlockingData& b = *data.blocking;
        const QJsonObject settings{{QStringLiteral("epsilon"), number(b.epsilon)},
                                   {QStringLiteral("contact_delta"), number(b.contactDelta)},
                                   {QStringLiteral("broad_resolution"), b.broadResolution},
                                   {QStringLiteral("dense_resolution"), b.denseResolution},
                                   {QStringLiteral("cone_angle"), number(b.coneAngle)},
                                   {QStringLiteral("dual_midpoints"), b.dualMidpoints},
                                   {QStringLiteral("catalog"), b.catalog},
                                   {QStringLiteral("filter"), b.filter}};
        QJsonArray reports;
        for (const gpu::GeometryReport& r : b.geometryReports)
            reports.append(QJsonObject{{QStringLiteral("geometry"), qint64(r.geometry)},
                                       {QStringLiteral("epsilon"), number(r.epsilon)},
                                       {QStringLiteral("status"), int(r.status)},
                                       {QStringLiteral("thin"), r.thin},
                                       {QStringLiteral("problem"), QString::fromStdString(r.problem)},
                                       {QStringLiteral("simplification"), number(r.simplification)}});
        QJsonArray overlaps;
        for (const gpu::OverlapReport& o : b.overlaps)
            overlaps.append(QJsonArray{qint64(o.a), qint64(o.b), number(o.depth)});
        // The chunks' hash joins the row's after it, as the reader can only check it then.
        ContentHash chunkHash;
        StoreChunks chunks(db, storeChunkBytes, chunkHash);
        b.store.serialize([&chunks](std::span<const std::uint8_t> piece) { chunks.add(piece); });
        const std::span<const std::uint8_t> store = chunks.one();
        const std::vector<std::uint8_t> contacts = gpu::serializeContacts(b.contacts);
        Statement s(db, "INSERT INTO blocking VALUES (1, ?, ?, ?, ?, ?)");
        s.hashInto(&hash)
            .bind(1, json(settings))
            .bind(2, json(statisticsJson(b.statistics)))
            .bind(3, json({{QStringLiteral("geometries"), reports}, {QStringLiteral("overlaps"), overlaps}}))
            .bind(4, store)
            .bind(5, std::span<const std::uint8_t>(contacts))
            .run();
        if (store.empty())
            hash.add(chunkHash.value());
    }
    storeSection(db, "blocking", data.blocking ? data.blockingRevision : QString(), hash);
}

namespace {

// Switched-off constraints are kept as settings ("0,3": the indices of those off), so files
// without these keys (every constraint on) read as before and need no new schema version.
template <typename Constraint>
QString disabledIndices(const std::vector<Constraint>& constraints)
{
    QStringList indices;
    for (std::size_t i = 0; i < constraints.size(); ++i)
        if (!constraints[i].enabled)
            indices << QString::number(i);
    return indices.join(QLatin1Char(','));
}

template <typename Constraint>
void readDisabledIndices(const QString& text, std::vector<Constraint>& constraints)
{
    for (const QString& field : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const qulonglong i = field.toULongLong(&ok);
        if (!ok || i >= constraints.size())
            throw DamagedSection{tr("the disabled constraints")};
        constraints[std::size_t(i)].enabled = false;
    }
}

// The author's arrangement of the steps as one setting: authored steps separated by ";", the
// plan steps of one by "|", their parts by "," ("3|4;1,2": steps {3} and {4} shown as one, then
// {1, 2}). No key: no arrangement, as in files written before there was one.
QString stepEditsText(const StepEdits& edits)
{
    QStringList steps;
    for (const std::vector<StepKey>& step : edits.steps) {
        QStringList keys;
        for (const StepKey& key : step) {
            QStringList parts;
            for (std::uint32_t p : key)
                parts << QString::number(p);
            keys << parts.join(QLatin1Char(','));
        }
        steps << keys.join(QLatin1Char('|'));
    }
    return steps.join(QLatin1Char(';'));
}

StepEdits stepEditsFrom(const QString& text, std::size_t partCount)
{
    StepEdits edits;
    for (const QString& step : text.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        std::vector<StepKey>& keys = edits.steps.emplace_back();
        for (const QString& key : step.split(QLatin1Char('|'))) {
            StepKey& parts = keys.emplace_back();
            for (const QString& field : key.split(QLatin1Char(','))) {
                bool ok = false;
                const qulonglong p = field.toULongLong(&ok);
                if (!ok || p >= partCount || (!parts.empty() && p <= parts.back()))
                    throw DamagedSection{tr("the arrangement of the steps")};
                parts.push_back(std::uint32_t(p));
            }
        }
    }
    return edits;
}

// The tools of the steps as one JSON setting: [{"parts": [..], "uses": [[tool, size], ..],
// "directions": [[x, y, z], ..]}, ..], tools by their StepTool value.
QString stepToolsText(const std::map<StepKey, StepTools>& tools)
{
    QJsonArray entries;
    for (const auto& [key, t] : tools) {
        QJsonArray uses, directions;
        for (const ToolUse& use : t.uses)
            uses.append(QJsonArray{int(use.tool), use.size});
        for (const Eigen::Vector3d& d : t.directions)
            directions.append(QJsonArray{d.x(), d.y(), d.z()});
        entries.append(QJsonObject{{QStringLiteral("parts"), stepKeyJson(key)},
                                   {QStringLiteral("uses"), uses},
                                   {QStringLiteral("directions"), directions}});
    }
    return entries.isEmpty() ? QString() : QString::fromUtf8(QJsonDocument(entries).toJson(QJsonDocument::Compact));
}

std::map<StepKey, StepTools> stepToolsFrom(const QString& text, std::size_t partCount)
{
    std::map<StepKey, StepTools> tools;
    if (text.isEmpty())
        return tools;
    const QJsonDocument document = QJsonDocument::fromJson(text.toUtf8());
    const DamagedSection damaged{tr("the tools of the steps")};
    if (!document.isArray())
        throw damaged;
    for (const QJsonValue& entry : document.array()) {
        const QJsonObject o = entry.toObject();
        const StepKey key = stepKeyFrom(o.value(QStringLiteral("parts")), partCount, damaged);
        StepTools t;
        for (const QJsonValue& u : o.value(QStringLiteral("uses")).toArray()) {
            const QJsonArray use = u.toArray();
            const int tool = use.at(0).toInt(-1);
            if (use.size() != 2 || tool < 0 || tool > int(StepTool::Wrench))
                throw damaged;
            t.uses.push_back({StepTool(tool), use.at(1).toString()});
        }
        for (const QJsonValue& d : o.value(QStringLiteral("directions")).toArray()) {
            const QJsonArray xyz = d.toArray();
            if (xyz.size() != 3)
                throw damaged;
            t.directions.emplace_back(xyz.at(0).toDouble(), xyz.at(1).toDouble(), xyz.at(2).toDouble());
        }
        if (key.empty() || t.uses.empty())
            throw damaged;
        tools[std::move(key)] = std::move(t);
    }
    return tools;
}

QString unavailableToolsText(const std::vector<StepTool>& tools)
{
    QStringList values;
    for (StepTool t : tools)
        values << QString::number(int(t));
    return values.join(QLatin1Char(','));
}

std::vector<StepTool> unavailableToolsFrom(const QString& text)
{
    std::vector<StepTool> tools;
    for (const QString& field : text.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        const int t = field.toInt(&ok);
        if (!ok || t < 0 || t > int(StepTool::Wrench) || (!tools.empty() && int(tools.back()) >= t))
            throw DamagedSection{tr("the unavailable tools")};
        tools.push_back(StepTool(t));
    }
    return tools;
}

}  // namespace

void writeDocument(Database& db, const ProjectData& data)
{
    clear(db, {"parts", "partitions", "designated", "excluded", "targets", "settings", "sequence", "step_notes"});
    ContentHash hash;
    Statement parts(db, "INSERT INTO parts VALUES (?, ?, ?, ?)");
    parts.hashInto(&hash);
    for (std::size_t p = 0; p < data.assembly.parts.size(); ++p) {
        const Part& part = data.assembly.parts[p];
        parts.bind(1, std::int64_t(p))
            .bind(2, part.name)
            .bind(3, bytesOf(std::vector<float>(part.colour.begin(), part.colour.end())))
            .bind(4, std::int64_t(part.visible))
            .run();
    }
    Statement partitions(db, "INSERT INTO partitions VALUES (?, ?, ?)");
    partitions.hashInto(&hash);
    for (std::size_t i = 0; i < data.partitions.size(); ++i)
        partitions.bind(1, std::int64_t(i))
            .bind(2, data.partitions[i].name)
            .bind(3, std::span<const std::uint8_t>(codec::encodeParts(data.partitions[i].parts)))
            .run();
    Statement designated(db, "INSERT INTO designated VALUES (?, ?, ?)");
    designated.hashInto(&hash);
    for (std::size_t i = 0; i < data.constraints.designated.size(); ++i) {
        const DesignatedMotion& d = data.constraints.designated[i];
        designated.bind(1, std::int64_t(i))
            .bind(2, std::span<const std::uint8_t>(codec::encodeParts(d.parts)))
            .bind(3, std::span<const std::uint8_t>(codec::encodeMotion(d.motion)))
            .run();
    }
    Statement excluded(db, "INSERT INTO excluded VALUES (?, ?, ?, ?, ?)");
    excluded.hashInto(&hash);
    for (std::size_t i = 0; i < data.constraints.excluded.size(); ++i) {
        const ExcludedDirection& e = data.constraints.excluded[i];
        excluded.bind(1, std::int64_t(i))
            .bind(2, e.direction.x())
            .bind(3, e.direction.y())
            .bind(4, e.direction.z())
            .bind(5, e.tolerance)
            .run();
    }
    Statement targets(db, "INSERT INTO targets VALUES (?)");
    targets.hashInto(&hash);
    for (std::uint32_t t : data.constraints.targets)
        targets.bind(1, std::int64_t(t)).run();
    const PreprocessingSettings& pre = data.preprocessing;
    const PlanningSettings& plan = data.planning;
    putKeyValues(
        db, "settings",
        {{QStringLiteral("preprocess.epsilon"), optionalNumber(pre.epsilon)},
         {QStringLiteral("preprocess.broad_resolution"), QString::number(pre.broadResolution)},
         {QStringLiteral("preprocess.dense_resolution"), QString::number(pre.denseResolution)},
         {QStringLiteral("preprocess.cone_angle"), number(pre.coneAngle)},
         {QStringLiteral("preprocess.dual_midpoints"), QString::number(pre.dualMidpoints)},
         {QStringLiteral("preprocess.catalog"), QString::number(int(pre.catalog))},
         {QStringLiteral("preprocess.filter"), QString::number(int(pre.filter))},
         {QStringLiteral("preprocess.contact_delta"), optionalNumber(pre.contactDelta)},
         {QStringLiteral("plan.base"), plan.base ? QString::number(*plan.base) : QString()},
         {QStringLiteral("plan.base_enabled"), QString::number(int(plan.baseEnabled))},
         {QStringLiteral("constraints.disabled_partitions"), disabledIndices(data.partitions)},
         {QStringLiteral("constraints.disabled_designated"), disabledIndices(data.constraints.designated)},
         {QStringLiteral("constraints.disabled_excluded"), disabledIndices(data.constraints.excluded)},
         {QStringLiteral("constraints.targets_enabled"), QString::number(int(data.constraints.targetsEnabled))},
         {QStringLiteral("plan.dual_motions"), QString::number(int(plan.dualMotions))},
         {QStringLiteral("authoring.steps"), stepEditsText(data.stepEdits)},
         {QStringLiteral("authoring.tools"), stepToolsText(data.stepTools)},
         {QStringLiteral("authoring.unavailable_tools"), unavailableToolsText(data.unavailableTools)},
         {QStringLiteral("authoring.views"), stepViewsText(data.stepViews)},
         {QStringLiteral("authoring.display"), stepDisplayText(data.stepDisplay)}},
        &hash);
    if (data.sequence) {
        Statement sequence(db, "INSERT INTO sequence VALUES (1, ?)");
        sequence.hashInto(&hash).bind(1, std::span<const std::uint8_t>(codec::encodePlan(*data.sequence))).run();
    }
    Statement notes(db, "INSERT INTO step_notes VALUES (?, ?, ?, ?)");
    notes.hashInto(&hash);
    std::int64_t id = 0;
    for (const auto& [key, annotation] : data.annotations)
        notes.bind(1, id++)
            .bind(2, std::span<const std::uint8_t>(codec::encodeParts(key)))
            .bind(3, annotation.title)
            .bind(4, annotation.notes)
            .run();
    storeSection(db, "document", QString(), hash);
}

void readModel(Database& db, ProjectData& data)
{
    ContentHash hash;
    Assembly& a = data.assembly;
    a = Assembly();
    data.modelRevision = sectionRevision(db, "model").value_or(QString());
    std::map<QString, QString> info = keyValues(db, "model_info", &hash);
    a.sourcePath = info[QStringLiteral("source")];
    a.format = info[QStringLiteral("format")];
    a.units = info[QStringLiteral("units")];
    const QStringList xyz = info[QStringLiteral("up")].split(QLatin1Char(' '));
    if (xyz.size() == 3)
        a.up = Eigen::Vector3d(xyz[0].toDouble(), xyz[1].toDouble(), xyz[2].toDouble());
    a.instancing.fileInstances = info[QStringLiteral("file_instances")].toInt();
    a.instancing.detectedInstances = info[QStringLiteral("detected_instances")].toInt();
    a.importErosion = info[QStringLiteral("import_erosion")].toDouble();  // absent (0) in older files

    Statement geometries(db, "SELECT id, name, vertices, triangles, preparation FROM geometries ORDER BY id");
    geometries.hashInto(&hash);
    while (geometries.next()) {
        if (geometries.integer(0) != std::int64_t(a.geometries.size()))
            throw DamagedSection{tr("geometry numbering")};
        Geometry geometry;
        geometry.name = geometries.text(1);
        // The blobs in column order: reading them feeds the checksum.
        const std::span<const std::uint8_t> vertices = geometries.blob(2), triangles = geometries.blob(3);
        geometry.mesh = meshFrom(vertices, triangles, a.geometries.size());
        const QJsonObject prep = parseJson(geometries.text(4));
        geometry.preparation.closed = prep[QStringLiteral("closed")].toBool();
        geometry.preparation.boundaryEdges = std::size_t(prep[QStringLiteral("boundary_edges")].toInteger());
        geometry.preparation.nonManifoldEdges = std::size_t(prep[QStringLiteral("non_manifold_edges")].toInteger());
        geometry.preparation.shells = std::size_t(prep[QStringLiteral("shells")].toInteger());
        a.geometries.push_back(std::move(geometry));
    }
    readBlockingMeshes(db, hash, a.geometries);
    Statement placements(db, "SELECT id, node_path, geometry, placement FROM placements ORDER BY id");
    placements.hashInto(&hash);
    while (placements.next()) {
        const QString where = tr("placement of part %1").arg(a.parts.size());
        Part part;
        const std::int64_t id = placements.integer(0);
        part.nodePath = placements.text(1);
        const std::int64_t geometry = placements.integer(2);
        const std::vector<double> placement = fromBytes<double>(placements.blob(3));
        if (id != std::int64_t(a.parts.size()) || placement.size() != 12 || geometry < 0 ||
            geometry >= std::int64_t(a.geometries.size()))
            throw DamagedSection{where};
        part.geometry = int(geometry);
        part.transform.rotation = Eigen::Map<const Eigen::Matrix3d>(placement.data());
        part.transform.translation = Eigen::Map<const Eigen::Vector3d>(placement.data() + 9);
        if (!part.transform.rotation.allFinite() || !part.transform.translation.allFinite() ||
            std::abs(part.transform.rotation.determinant() - 1) > 1e-6)
            throw DamagedSection{where};
        a.parts.push_back(std::move(part));
    }
    if (a.parts.empty())
        throw DamagedSection{tr("no parts")};
    if (const QString steps = info[QStringLiteral("official_steps")]; !steps.isEmpty()) {
        const QStringList fields = steps.split(QLatin1Char(' '));
        if (fields.size() != qsizetype(a.parts.size()))
            throw DamagedSection{tr("official building steps")};
        for (std::size_t p = 0; p < a.parts.size(); ++p)
            a.parts[p].officialStep = fields[qsizetype(p)].toInt();
    }
    Statement dropped(db, "SELECT node_path, reason FROM dropped_parts ORDER BY id");
    dropped.hashInto(&hash);
    while (dropped.next()) {
        DroppedPart d;
        d.nodePath = dropped.text(0);
        d.reason = dropped.text(1);
        a.dropped.push_back(std::move(d));
    }
    Statement warnings(db, "SELECT text FROM import_warnings ORDER BY id");
    warnings.hashInto(&hash);
    while (warnings.next())
        a.warnings << warnings.text(0);
    checkHash(db, "model", hash);
}

void readBlocking(Database& db, ProjectData& data)
{
    ContentHash hash;
    data.blocking.reset();
    data.blockingRevision.clear();
    Statement s(db, "SELECT settings, statistics, reports, store, contacts FROM blocking WHERE id = 1");
    s.hashInto(&hash);
    if (!s.next()) {
        checkHash(db, "blocking", hash);
        return;
    }
    BlockingData b;
    const QJsonObject settings = parseJson(s.text(0));
    b.epsilon = settings[QStringLiteral("epsilon")].toString().toDouble();
    b.contactDelta = settings[QStringLiteral("contact_delta")].toString().toDouble();
    b.broadResolution = settings[QStringLiteral("broad_resolution")].toInt();
    b.denseResolution = settings[QStringLiteral("dense_resolution")].toInt();
    b.coneAngle = settings[QStringLiteral("cone_angle")].toString().toDouble();
    b.dualMidpoints = settings[QStringLiteral("dual_midpoints")].toInt();
    b.catalog = settings[QStringLiteral("catalog")].toBool(true);
    b.filter = settings[QStringLiteral("filter")].toBool(true);
    b.statistics = statisticsFromJson(parseJson(s.text(1)));
    const QJsonObject reports = parseJson(s.text(2));
    const std::span<const std::uint8_t> store = s.blob(3), contacts = s.blob(4);
    // An empty store: it is in blocking_chunks (a table files before schema version 3 lack).
    std::uint64_t chunkedBytes = 0;
    if (store.empty()) {
        ContentHash chunkHash;
        chunkedBytes = hashStoreChunks(db, chunkHash);
        hash.add(chunkHash.value());
    }
    // The checksum first: the decoders below then only ever see the bytes that were written.
    checkHash(db, "blocking", hash);
    for (const QJsonValue& v : reports[QStringLiteral("geometries")].toArray()) {
        const QJsonObject r = v.toObject();
        b.geometryReports.push_back({std::uint32_t(r[QStringLiteral("geometry")].toInteger()),
                                     r[QStringLiteral("epsilon")].toString().toDouble(),
                                     gpu::ErosionStatus(r[QStringLiteral("status")].toInt()),
                                     r[QStringLiteral("thin")].toBool(),
                                     r[QStringLiteral("problem")].toString().toStdString(),
                                     // absent in projects saved before the fallback: 0
                                     r[QStringLiteral("simplification")].toString().toDouble()});
    }
    for (const QJsonValue& v : reports[QStringLiteral("overlaps")].toArray()) {
        const QJsonArray o = v.toArray();
        b.overlaps.push_back(
            {std::uint32_t(o[0].toInteger()), std::uint32_t(o[1].toInteger()), o[2].toString().toDouble()});
    }
    try {
        b.store = store.empty() ? readStoreChunks(db, chunkedBytes) : gpu::BlockingStore::deserialize(store);
        b.contacts = gpu::deserializeContacts(contacts);
    } catch (const gpu::StoreFormatError& error) {
        throw DamagedSection{QString::fromUtf8(error.what())};
    }
    if (b.store.partCount() != data.assembly.parts.size() || b.contacts.partCount != data.assembly.parts.size())
        throw DamagedSection{tr("blocking data for another number of parts")};
    data.blocking = std::move(b);
    data.blockingRevision = sectionRevision(db, "blocking").value_or(QString());
}

void readDocument(Database& db, ProjectData& data)
{
    ContentHash hash;
    const std::size_t partCount = data.assembly.parts.size();
    try {
        Statement parts(db, "SELECT id, name, colour, visible FROM parts ORDER BY id");
        parts.hashInto(&hash);
        std::size_t count = 0;
        while (parts.next()) {
            const std::int64_t id = parts.integer(0);
            if (id != std::int64_t(count) || count >= partCount)
                throw DamagedSection{tr("part %1").arg(count)};
            Part& part = data.assembly.parts[count++];
            part.name = parts.text(1);
            const std::vector<float> colour = fromBytes<float>(parts.blob(2));
            if (colour.size() != 4)
                throw DamagedSection{tr("colour of part %1").arg(id)};
            std::copy(colour.begin(), colour.end(), part.colour.begin());
            part.visible = parts.integer(3) != 0;
        }
        if (count != partCount)
            throw DamagedSection{tr("the parts do not match the model")};
        data.partitions.clear();
        Statement partitions(db, "SELECT id, name, parts FROM partitions ORDER BY id");
        partitions.hashInto(&hash);
        while (partitions.next()) {
            partitions.integer(0);
            Partition p;
            p.name = partitions.text(1);
            p.parts = codec::decodeParts(partitions.blob(2), partCount);
            data.partitions.push_back(std::move(p));
        }
        PlanningConstraints& c = data.constraints;
        c = PlanningConstraints();
        Statement designated(db, "SELECT id, parts, motion FROM designated ORDER BY id");
        designated.hashInto(&hash);
        while (designated.next()) {
            designated.integer(0);
            DesignatedMotion d;
            d.parts = codec::decodeParts(designated.blob(1), partCount);
            d.motion = codec::decodeMotion(designated.blob(2));
            c.designated.push_back(std::move(d));
        }
        Statement excluded(db, "SELECT id, x, y, z, tolerance FROM excluded ORDER BY id");
        excluded.hashInto(&hash);
        while (excluded.next()) {
            excluded.integer(0);
            ExcludedDirection e;
            const double x = excluded.real(1), y = excluded.real(2), z = excluded.real(3);
            e.direction = Eigen::Vector3d(x, y, z);
            e.tolerance = excluded.real(4);
            c.excluded.push_back(e);
        }
        Statement targets(db, "SELECT part FROM targets ORDER BY part");
        targets.hashInto(&hash);
        while (targets.next()) {
            const std::int64_t t = targets.integer(0);
            if (t < 0 || t >= std::int64_t(partCount))
                throw DamagedSection{tr("targets")};
            c.targets.push_back(std::uint32_t(t));
        }
        std::map<QString, QString> settings = keyValues(db, "settings", &hash);
        auto value = [&](const char* key) { return settings[QString::fromLatin1(key)]; };
        PreprocessingSettings& pre = data.preprocessing;
        pre.epsilon = optionalNumberFrom(value("preprocess.epsilon"));
        pre.broadResolution = value("preprocess.broad_resolution").toInt();
        pre.denseResolution = value("preprocess.dense_resolution").toInt();
        pre.coneAngle = value("preprocess.cone_angle").toDouble();
        pre.dualMidpoints = value("preprocess.dual_midpoints").toInt();
        pre.catalog = value("preprocess.catalog") != QLatin1String("0");
        pre.filter = value("preprocess.filter") != QLatin1String("0");
        pre.contactDelta = optionalNumberFrom(value("preprocess.contact_delta"));
        const QString base = value("plan.base");
        data.planning.base = base.isEmpty() ? std::nullopt : std::optional<std::uint32_t>(base.toUInt());
        data.planning.dualMotions = value("plan.dual_motions") != QLatin1String("0");
        data.planning.baseEnabled = value("plan.base_enabled") != QLatin1String("0");
        c.targetsEnabled = value("constraints.targets_enabled") != QLatin1String("0");
        readDisabledIndices(value("constraints.disabled_partitions"), data.partitions);
        readDisabledIndices(value("constraints.disabled_designated"), c.designated);
        readDisabledIndices(value("constraints.disabled_excluded"), c.excluded);
        data.stepEdits = stepEditsFrom(value("authoring.steps"), partCount);
        data.stepTools = stepToolsFrom(value("authoring.tools"), partCount);
        data.unavailableTools = unavailableToolsFrom(value("authoring.unavailable_tools"));
        data.stepViews = stepViewsFrom(value("authoring.views"), partCount);
        data.stepDisplay = stepDisplayFrom(value("authoring.display"));
        if (data.planning.base && *data.planning.base >= partCount)
            throw DamagedSection{tr("the base part")};
        data.sequence.reset();
        Statement sequence(db, "SELECT plan FROM sequence WHERE id = 1");
        sequence.hashInto(&hash);
        if (sequence.next())
            data.sequence = codec::decodePlan(sequence.blob(0), partCount);
        data.annotations.clear();
        Statement notes(db, "SELECT id, parts, title, notes FROM step_notes ORDER BY id");
        notes.hashInto(&hash);
        while (notes.next()) {
            notes.integer(0);
            StepKey key = codec::decodeParts(notes.blob(1), partCount);
            StepAnnotation annotation;
            annotation.title = notes.text(2);
            annotation.notes = notes.text(3);
            data.annotations[std::move(key)] = std::move(annotation);
        }
    } catch (const codec::CodecError& error) {
        throw DamagedSection{tr("document data (%1)").arg(QString::fromUtf8(error.what()))};
    }
    checkHash(db, "document", hash);
}

}  // namespace unbolt::model::sections
