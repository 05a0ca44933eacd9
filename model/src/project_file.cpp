// SQLite persistence of projects (see project_file.h).
#include "unbolt/model/project_file.h"

#include "unbolt/gpu/contact_serialization.h"

#include <Eigen/LU>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QUuid>
#include <QVariant>

#include <cstring>

namespace unbolt::model {
namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("unbolt::model::ProjectFile", text);
}

std::uint64_t checksum(const QByteArray& bytes)
{
    std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a
    for (char c : bytes) {
        h ^= std::uint8_t(c);
        h *= 0x100000001b3ull;
    }
    return h;
}

// A running FNV-1a hash over every value written, in write order; the reader recomputes it
// over what it reads, so any damage that SQLite itself does not notice is still caught.
class ContentHash {
public:
    void add(const QByteArray& bytes)
    {
        const qint64 size = bytes.size();
        mix(reinterpret_cast<const char*>(&size), sizeof size);
        mix(bytes.constData(), std::size_t(bytes.size()));
    }
    void add(const QString& text) { add(text.toUtf8()); }
    void add(qint64 value) { mix(reinterpret_cast<const char*>(&value), sizeof value); }
    void add(const QVariant& value)
    {
        if (value.typeId() == QMetaType::QByteArray)
            add(value.toByteArray());
        else if (value.typeId() == QMetaType::QString)
            add(value.toString());
        else
            add(qint64(value.toLongLong()));
    }
    qint64 value() const { return qint64(m_hash); }

private:
    void mix(const char* data, std::size_t size)
    {
        for (std::size_t i = 0; i < size; ++i) {
            m_hash ^= std::uint8_t(data[i]);
            m_hash *= 0x100000001b3ull;
        }
    }
    std::uint64_t m_hash = 0xcbf29ce484222325ull;
};

// Binds the values to the prepared query, feeds them to the hash and executes.
void insertRow(QSqlQuery& query, ContentHash& hash, const QVariantList& values, const QString& path)
{
    for (qsizetype i = 0; i < values.size(); ++i) {
        query.bindValue(int(i), values[i]);
        hash.add(values[i]);
    }
    if (!query.exec())
        throw ProjectFileError(QCoreApplication::translate("unbolt::model::ProjectFile", "%1: cannot save (%2)")
                                   .arg(path, query.lastError().text())
                                   .toStdString());
}

template <typename T>
QByteArray toBlob(const std::vector<T>& values)
{
    return QByteArray(reinterpret_cast<const char*>(values.data()), qsizetype(values.size() * sizeof(T)));
}

template <typename T>
std::vector<T> fromBlob(const QByteArray& blob)
{
    std::vector<T> values(std::size_t(blob.size()) / sizeof(T));
    if (!values.empty())
        std::memcpy(static_cast<void*>(values.data()), blob.constData(), values.size() * sizeof(T));
    return values;
}

QByteArray bytesBlob(const std::vector<std::uint8_t>& bytes)
{
    return QByteArray(reinterpret_cast<const char*>(bytes.data()), qsizetype(bytes.size()));
}

// One uniquely named connection, closed and removed when it goes out of scope.
class Connection {
public:
    explicit Connection(const QString& path) : m_name(QUuid::createUuid().toString())
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), m_name);
        db.setDatabaseName(path);
        m_open = db.open();
        if (!m_open)
            m_error = db.lastError().text();
    }
    ~Connection()
    {
        {
            QSqlDatabase db = QSqlDatabase::database(m_name, false);
            db.close();
        }
        QSqlDatabase::removeDatabase(m_name);
    }
    Connection(const Connection&) = delete;
    Connection& operator=(const Connection&) = delete;
    QSqlDatabase database() const { return QSqlDatabase::database(m_name, false); }
    bool isOpen() const { return m_open; }
    QString error() const { return m_error; }

private:
    QString m_name;
    bool m_open = false;
    QString m_error;
};

void exec(QSqlQuery& query, const QString& path)
{
    if (!query.exec())
        throw ProjectFileError(tr("%1: cannot save (%2)").arg(path, query.lastError().text()).toStdString());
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

QJsonObject statisticsJson(const gpu::PreprocessStatistics& s)
{
    return {{QStringLiteral("parts"), qint64(s.parts)},
            {QStringLiteral("placed_triangles"), qint64(s.placedTriangles)},
            {QStringLiteral("catalog_entries"), qint64(s.catalogEntries)},
            {QStringLiteral("pairs"), qint64(s.pairs)},
            {QStringLiteral("exhaustion"), s.exhaustion},
            {QStringLiteral("entries_with_primitives"), qint64(s.entriesWithPrimitives)},
            {QStringLiteral("pairs_sampled"), qint64(s.pairsSampled)},
            {QStringLiteral("primitives_candidates"), countsJson(s.primitivesCandidates)},
            {QStringLiteral("primitives_kept"), countsJson(s.primitivesKept)},
            {QStringLiteral("seconds_preparation"), s.secondsPreparation},
            {QStringLiteral("seconds_catalog"), s.secondsCatalog},
            {QStringLiteral("seconds_contacts"), s.secondsContacts},
            {QStringLiteral("seconds_sampling"), s.secondsSampling},
            {QStringLiteral("seconds_total"), s.secondsTotal},
            {QStringLiteral("backend"), QLatin1String(gpu::backendName(s.backend))}};
}

gpu::PreprocessStatistics statisticsFromJson(const QJsonObject& o)
{
    gpu::PreprocessStatistics s;
    s.parts = std::size_t(o[QStringLiteral("parts")].toInteger());
    s.placedTriangles = std::size_t(o[QStringLiteral("placed_triangles")].toInteger());
    s.catalogEntries = std::size_t(o[QStringLiteral("catalog_entries")].toInteger());
    s.pairs = std::size_t(o[QStringLiteral("pairs")].toInteger());
    s.exhaustion = o[QStringLiteral("exhaustion")].toDouble();
    s.entriesWithPrimitives = std::size_t(o[QStringLiteral("entries_with_primitives")].toInteger());
    s.pairsSampled = std::size_t(o[QStringLiteral("pairs_sampled")].toInteger());
    s.primitivesCandidates = countsFromJson(o[QStringLiteral("primitives_candidates")].toObject());
    s.primitivesKept = countsFromJson(o[QStringLiteral("primitives_kept")].toObject());
    s.secondsPreparation = o[QStringLiteral("seconds_preparation")].toDouble();
    s.secondsCatalog = o[QStringLiteral("seconds_catalog")].toDouble();
    s.secondsContacts = o[QStringLiteral("seconds_contacts")].toDouble();
    s.secondsSampling = o[QStringLiteral("seconds_sampling")].toDouble();
    s.secondsTotal = o[QStringLiteral("seconds_total")].toDouble();
    s.backend =
        o[QStringLiteral("backend")].toString() == QLatin1String("cuda") ? gpu::Backend::Cuda : gpu::Backend::Cpu;
    return s;
}

const char* kSchema[] = {
    "CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    "CREATE TABLE geometries (id INTEGER PRIMARY KEY, name TEXT NOT NULL, vertices BLOB NOT NULL, "
    "triangles BLOB NOT NULL, preparation TEXT NOT NULL, checksum INTEGER NOT NULL)",
    "CREATE TABLE parts (id INTEGER PRIMARY KEY, name TEXT NOT NULL, node_path TEXT NOT NULL, "
    "geometry INTEGER NOT NULL REFERENCES geometries(id), placement BLOB NOT NULL, colour BLOB NOT NULL)",
    "CREATE TABLE dropped_parts (id INTEGER PRIMARY KEY, node_path TEXT NOT NULL, reason TEXT NOT NULL)",
    "CREATE TABLE import_warnings (id INTEGER PRIMARY KEY, text TEXT NOT NULL)",
    "CREATE TABLE blocking (id INTEGER PRIMARY KEY CHECK (id = 1), settings TEXT NOT NULL, statistics TEXT NOT NULL, "
    "reports TEXT NOT NULL, store BLOB NOT NULL, store_checksum INTEGER NOT NULL, contacts BLOB NOT NULL, "
    "contacts_checksum INTEGER NOT NULL)",
};

}  // namespace

BlockingData blockingData(const gpu::BlockingModel& model)
{
    BlockingData data;
    data.epsilon = model.epsilon;
    data.contactDelta = model.contactDelta;
    data.broadResolution = model.settings.broadResolution;
    data.denseResolution = model.settings.denseResolution;
    data.coneAngle = model.settings.coneAngle;
    data.dualMidpoints = model.settings.dualMidpoints;
    data.catalog = model.settings.catalog;
    data.filter = model.settings.primitives.filter;
    data.statistics = model.statistics;
    data.store = model.store;
    data.contacts = model.contacts;
    data.overlaps = model.overlaps;
    data.geometryReports = model.geometryReports;
    return data;
}

void writeProjectFile(const QString& path, const ProjectContents& contents)
{
    const QFileInfo target(path);
    const QString temporary = target.absoluteDir().filePath(
        QStringLiteral(".%1.%2.tmp").arg(target.fileName(), QUuid::createUuid().toString(QUuid::Id128)));
    QFile::remove(temporary);
    {
        Connection connection(temporary);
        if (!connection.isOpen())
            throw ProjectFileError(tr("%1: cannot save (%2)").arg(path, connection.error()).toStdString());
        QSqlDatabase db = connection.database();
        db.transaction();
        QSqlQuery query(db);
        for (const char* statement : kSchema) {
            query.prepare(QLatin1String(statement));
            exec(query, path);
        }
        const Assembly& a = contents.assembly;
        ContentHash hash;
        const std::pair<QString, QString> meta[] = {
            {QStringLiteral("schema_version"), QString::number(kProjectSchemaVersion)},
            {QStringLiteral("application"), QStringLiteral("Unbolt")},
            {QStringLiteral("source"), a.sourcePath},
            {QStringLiteral("format"), a.format},
            {QStringLiteral("units"), a.units},
            {QStringLiteral("up"),
             QStringLiteral("%1 %2 %3").arg(a.up.x(), 0, 'g', 17).arg(a.up.y(), 0, 'g', 17).arg(a.up.z(), 0, 'g', 17)},
            {QStringLiteral("file_instances"), QString::number(a.instancing.fileInstances)},
            {QStringLiteral("detected_instances"), QString::number(a.instancing.detectedInstances)},
        };
        query.prepare(QStringLiteral("INSERT INTO meta (key, value) VALUES (?, ?)"));
        for (const auto& [key, value] : meta)
            insertRow(query, hash, {key, value}, path);
        query.prepare(QStringLiteral("INSERT INTO geometries VALUES (?, ?, ?, ?, ?, ?)"));
        for (std::size_t g = 0; g < a.geometries.size(); ++g) {
            const Geometry& geometry = a.geometries[g];
            const QByteArray vertices = toBlob(geometry.mesh.vertices);
            const QByteArray triangles = toBlob(geometry.mesh.triangles);
            const gpu::MeshPreparationReport& r = geometry.preparation;
            const QJsonObject preparation{{QStringLiteral("closed"), r.closed},
                                          {QStringLiteral("boundary_edges"), qint64(r.boundaryEdges)},
                                          {QStringLiteral("non_manifold_edges"), qint64(r.nonManifoldEdges)},
                                          {QStringLiteral("shells"), qint64(r.shells)}};
            insertRow(query, hash,
                      {qint64(g), geometry.name, vertices, triangles,
                       QString::fromUtf8(QJsonDocument(preparation).toJson(QJsonDocument::Compact)),
                       qint64(checksum(vertices + triangles))},
                      path);
        }
        query.prepare(QStringLiteral("INSERT INTO parts VALUES (?, ?, ?, ?, ?, ?)"));
        for (std::size_t p = 0; p < a.parts.size(); ++p) {
            const Part& part = a.parts[p];
            std::vector<double> placement(part.transform.rotation.data(), part.transform.rotation.data() + 9);
            placement.insert(placement.end(), part.transform.translation.data(), part.transform.translation.data() + 3);
            insertRow(query, hash,
                      {qint64(p), part.name, part.nodePath, qint64(part.geometry), toBlob(placement),
                       toBlob(std::vector<float>(part.colour.begin(), part.colour.end()))},
                      path);
        }
        query.prepare(QStringLiteral("INSERT INTO dropped_parts (node_path, reason) VALUES (?, ?)"));
        for (const DroppedPart& d : a.dropped)
            insertRow(query, hash, {d.nodePath, d.reason}, path);
        query.prepare(QStringLiteral("INSERT INTO import_warnings (text) VALUES (?)"));
        for (const QString& w : a.warnings)
            insertRow(query, hash, {w}, path);
        if (contents.blocking) {
            const BlockingData& b = *contents.blocking;
            const QJsonObject settings{{QStringLiteral("epsilon"), b.epsilon},
                                       {QStringLiteral("contact_delta"), b.contactDelta},
                                       {QStringLiteral("broad_resolution"), b.broadResolution},
                                       {QStringLiteral("dense_resolution"), b.denseResolution},
                                       {QStringLiteral("cone_angle"), b.coneAngle},
                                       {QStringLiteral("dual_midpoints"), b.dualMidpoints},
                                       {QStringLiteral("catalog"), b.catalog},
                                       {QStringLiteral("filter"), b.filter}};
            QJsonArray reports;
            for (const gpu::GeometryReport& r : b.geometryReports)
                reports.append(QJsonObject{{QStringLiteral("geometry"), qint64(r.geometry)},
                                           {QStringLiteral("epsilon"), r.epsilon},
                                           {QStringLiteral("status"), int(r.status)},
                                           {QStringLiteral("thin"), r.thin},
                                           {QStringLiteral("problem"), QString::fromStdString(r.problem)}});
            QJsonArray overlaps;
            for (const gpu::OverlapReport& o : b.overlaps)
                overlaps.append(QJsonArray{qint64(o.a), qint64(o.b), o.depth});
            const QJsonObject reportObject{{QStringLiteral("geometries"), reports},
                                           {QStringLiteral("overlaps"), overlaps}};
            const QByteArray store = bytesBlob(b.store.serialize());
            const QByteArray contacts = bytesBlob(gpu::serializeContacts(b.contacts));
            query.prepare(QStringLiteral("INSERT INTO blocking VALUES (1, ?, ?, ?, ?, ?, ?, ?)"));
            insertRow(query, hash,
                      {QString::fromUtf8(QJsonDocument(settings).toJson(QJsonDocument::Compact)),
                       QString::fromUtf8(QJsonDocument(statisticsJson(b.statistics)).toJson(QJsonDocument::Compact)),
                       QString::fromUtf8(QJsonDocument(reportObject).toJson(QJsonDocument::Compact)), store,
                       qint64(checksum(store)), contacts, qint64(checksum(contacts))},
                      path);
        }
        ContentHash unused;
        query.prepare(QStringLiteral("INSERT INTO meta (key, value) VALUES (?, ?)"));
        insertRow(query, unused, {QStringLiteral("content_checksum"), QString::number(hash.value())}, path);
        if (!db.commit()) {
            const QString error = db.lastError().text();
            throw ProjectFileError(tr("%1: cannot save (%2)").arg(path, error).toStdString());
        }
    }
    QFile::remove(path);
    if (!QFile::rename(temporary, path)) {
        QFile::remove(temporary);
        throw ProjectFileError(tr("%1: cannot replace the file").arg(path).toStdString());
    }
}

ProjectContents readProjectFile(const QString& path)
{
    const QFileInfo file(path);
    if (!file.exists())
        throw ProjectFileError(tr("%1: no such file").arg(path).toStdString());
    if (!file.isFile() || !file.isReadable())
        throw ProjectFileError(tr("%1: not a readable file").arg(path).toStdString());
    {
        QFile header(path);
        if (!header.open(QIODevice::ReadOnly) || !header.read(16).startsWith("SQLite format 3"))
            throw ProjectFileError(tr("%1: not an Unbolt project (no SQLite header)").arg(path).toStdString());
    }
    Connection connection(path);
    if (!connection.isOpen())
        throw ProjectFileError(tr("%1: cannot open (%2)").arg(path, connection.error()).toStdString());
    QSqlDatabase db = connection.database();
    auto fail = [&](const QString& what) -> ProjectFileError {
        return ProjectFileError(tr("%1: damaged project (%2)").arg(path, what).toStdString());
    };
    QSqlQuery query(db);
    query.setForwardOnly(true);
    if (!query.exec(QStringLiteral("PRAGMA quick_check")) || !query.next() ||
        query.value(0).toString() != QLatin1String("ok"))
        throw fail(tr("the database is damaged"));
    ContentHash hash;
    auto feed = [&](int columns) {
        for (int c = 0; c < columns; ++c)
            hash.add(query.value(c));
    };
    if (!query.exec(QStringLiteral("SELECT key, value FROM meta ORDER BY rowid")))
        throw fail(query.lastError().text());
    ProjectContents contents;
    Assembly& a = contents.assembly;
    int version = -1;
    std::optional<qint64> storedHash;
    while (query.next()) {
        const QString key = query.value(0).toString(), value = query.value(1).toString();
        if (key == QLatin1String("content_checksum")) {
            bool ok = false;
            storedHash = value.toLongLong(&ok);
            if (!ok)
                throw fail(tr("content checksum"));
            continue;
        }
        feed(2);
        if (key == QLatin1String("schema_version"))
            version = value.toInt();
        else if (key == QLatin1String("source"))
            a.sourcePath = value;
        else if (key == QLatin1String("format"))
            a.format = value;
        else if (key == QLatin1String("units"))
            a.units = value;
        else if (key == QLatin1String("up")) {
            const QStringList xyz = value.split(QLatin1Char(' '));
            if (xyz.size() == 3)
                a.up = Eigen::Vector3d(xyz[0].toDouble(), xyz[1].toDouble(), xyz[2].toDouble());
        } else if (key == QLatin1String("file_instances"))
            a.instancing.fileInstances = value.toInt();
        else if (key == QLatin1String("detected_instances"))
            a.instancing.detectedInstances = value.toInt();
    }
    if (version < 0)
        throw fail(tr("no schema version"));
    if (version > kProjectSchemaVersion)
        throw ProjectFileError(tr("%1: made by a newer Unbolt (schema version %2; this version reads up to %3)")
                                   .arg(path)
                                   .arg(version)
                                   .arg(kProjectSchemaVersion)
                                   .toStdString());

    if (!query.exec(
            QStringLiteral("SELECT id, name, vertices, triangles, preparation, checksum FROM geometries ORDER BY id")))
        throw fail(query.lastError().text());
    while (query.next()) {
        feed(6);
        if (query.value(0).toLongLong() != qint64(a.geometries.size()))
            throw fail(tr("geometry numbering"));
        const QByteArray vertices = query.value(2).toByteArray(), triangles = query.value(3).toByteArray();
        if (qint64(checksum(vertices + triangles)) != query.value(5).toLongLong() || vertices.size() % 24 != 0 ||
            triangles.size() % 12 != 0)
            throw fail(tr("mesh data of geometry %1").arg(a.geometries.size()));
        Geometry geometry;
        geometry.name = query.value(1).toString();
        geometry.mesh.vertices = fromBlob<Eigen::Vector3d>(vertices);
        geometry.mesh.triangles = fromBlob<gpu::Triangle>(triangles);
        for (const gpu::Triangle& t : geometry.mesh.triangles)
            for (std::uint32_t v : t)
                if (v >= geometry.mesh.vertices.size())
                    throw fail(tr("mesh data of geometry %1").arg(a.geometries.size()));
        for (const Eigen::Vector3d& v : geometry.mesh.vertices)
            if (!v.allFinite())
                throw fail(tr("non-finite coordinates in geometry %1").arg(a.geometries.size()));
        const QJsonObject prep = QJsonDocument::fromJson(query.value(4).toString().toUtf8()).object();
        geometry.preparation.closed = prep[QStringLiteral("closed")].toBool();
        geometry.preparation.boundaryEdges = std::size_t(prep[QStringLiteral("boundary_edges")].toInteger());
        geometry.preparation.nonManifoldEdges = std::size_t(prep[QStringLiteral("non_manifold_edges")].toInteger());
        geometry.preparation.shells = std::size_t(prep[QStringLiteral("shells")].toInteger());
        a.geometries.push_back(std::move(geometry));
    }
    if (!query.exec(QStringLiteral("SELECT id, name, node_path, geometry, placement, colour FROM parts ORDER BY id")))
        throw fail(query.lastError().text());
    while (query.next()) {
        feed(6);
        const std::vector<double> placement = fromBlob<double>(query.value(4).toByteArray());
        const std::vector<float> colour = fromBlob<float>(query.value(5).toByteArray());
        const qint64 geometry = query.value(3).toLongLong();
        if (query.value(0).toLongLong() != qint64(a.parts.size()) || placement.size() != 12 || colour.size() != 4 ||
            geometry < 0 || geometry >= qint64(a.geometries.size()))
            throw fail(tr("part %1").arg(a.parts.size()));
        Part part;
        part.name = query.value(1).toString();
        part.nodePath = query.value(2).toString();
        part.geometry = int(geometry);
        part.transform.rotation = Eigen::Map<const Eigen::Matrix3d>(placement.data());
        part.transform.translation = Eigen::Map<const Eigen::Vector3d>(placement.data() + 9);
        if (!part.transform.rotation.allFinite() || !part.transform.translation.allFinite() ||
            std::abs(part.transform.rotation.determinant() - 1) > 1e-6)
            throw fail(tr("placement of part %1").arg(a.parts.size()));
        std::copy(colour.begin(), colour.end(), part.colour.begin());
        a.parts.push_back(std::move(part));
    }
    if (a.parts.empty())
        throw fail(tr("no parts"));
    if (!query.exec(QStringLiteral("SELECT node_path, reason FROM dropped_parts ORDER BY id")))
        throw fail(query.lastError().text());
    while (query.next()) {
        feed(2);
        a.dropped.push_back({query.value(0).toString(), query.value(1).toString()});
    }
    if (!query.exec(QStringLiteral("SELECT text FROM import_warnings ORDER BY id")))
        throw fail(query.lastError().text());
    while (query.next()) {
        feed(1);
        a.warnings << query.value(0).toString();
    }

    if (!query.exec(QStringLiteral("SELECT settings, statistics, reports, store, store_checksum, contacts, "
                                   "contacts_checksum FROM blocking WHERE id = 1")))
        throw fail(query.lastError().text());
    if (query.next()) {
        feed(7);
        BlockingData b;
        const QJsonObject settings = QJsonDocument::fromJson(query.value(0).toString().toUtf8()).object();
        b.epsilon = settings[QStringLiteral("epsilon")].toDouble();
        b.contactDelta = settings[QStringLiteral("contact_delta")].toDouble();
        b.broadResolution = settings[QStringLiteral("broad_resolution")].toInt();
        b.denseResolution = settings[QStringLiteral("dense_resolution")].toInt();
        b.coneAngle = settings[QStringLiteral("cone_angle")].toDouble();
        b.dualMidpoints = settings[QStringLiteral("dual_midpoints")].toInt();
        b.catalog = settings[QStringLiteral("catalog")].toBool(true);
        b.filter = settings[QStringLiteral("filter")].toBool(true);
        b.statistics = statisticsFromJson(QJsonDocument::fromJson(query.value(1).toString().toUtf8()).object());
        const QJsonObject reports = QJsonDocument::fromJson(query.value(2).toString().toUtf8()).object();
        for (const QJsonValue& v : reports[QStringLiteral("geometries")].toArray()) {
            const QJsonObject r = v.toObject();
            b.geometryReports.push_back(
                {std::uint32_t(r[QStringLiteral("geometry")].toInteger()), r[QStringLiteral("epsilon")].toDouble(),
                 gpu::ErosionStatus(r[QStringLiteral("status")].toInt()), r[QStringLiteral("thin")].toBool(),
                 r[QStringLiteral("problem")].toString().toStdString()});
        }
        for (const QJsonValue& v : reports[QStringLiteral("overlaps")].toArray()) {
            const QJsonArray o = v.toArray();
            b.overlaps.push_back({std::uint32_t(o[0].toInteger()), std::uint32_t(o[1].toInteger()), o[2].toDouble()});
        }
        const QByteArray store = query.value(3).toByteArray(), contacts = query.value(5).toByteArray();
        if (qint64(checksum(store)) != query.value(4).toLongLong())
            throw fail(tr("blocking data checksum"));
        if (qint64(checksum(contacts)) != query.value(6).toLongLong())
            throw fail(tr("contact data checksum"));
        try {
            b.store = gpu::BlockingStore::deserialize(
                std::span(reinterpret_cast<const std::uint8_t*>(store.constData()), std::size_t(store.size())));
            b.contacts = gpu::deserializeContacts(
                std::span(reinterpret_cast<const std::uint8_t*>(contacts.constData()), std::size_t(contacts.size())));
        } catch (const gpu::StoreFormatError& error) {
            throw fail(QString::fromUtf8(error.what()));
        }
        if (b.store.partCount() != a.parts.size() || b.contacts.partCount != a.parts.size())
            throw fail(tr("blocking data for another number of parts"));
        contents.blocking = std::move(b);
    }
    if (!storedHash || *storedHash != hash.value())
        throw fail(tr("content checksum mismatch"));
    return contents;
}

}  // namespace unbolt::model
