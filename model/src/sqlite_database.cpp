// SQLite C API wrapper for the project file (see sqlite_database.h).
#include "sqlite_database.h"

#include <sqlite3.h>

#include <cstring>

namespace unbolt::model::sqlite {

std::uint64_t hashBytes(std::span<const std::uint8_t> bytes, std::uint64_t seed)
{
    // Multiply-xorshift over 64-bit words; the tail is padded with zeros.
    std::uint64_t h = seed ^ (bytes.size() * 0xff51afd7ed558ccdull);
    std::size_t i = 0;
    for (; i + 8 <= bytes.size(); i += 8) {
        std::uint64_t w;
        std::memcpy(&w, bytes.data() + i, 8);
        h = (h ^ w) * 0x9fb21c651e98df25ull;
        h ^= h >> 29;
    }
    if (i < bytes.size()) {
        std::uint64_t w = 0;
        std::memcpy(&w, bytes.data() + i, bytes.size() - i);
        h = (h ^ w) * 0x9fb21c651e98df25ull;
        h ^= h >> 29;
    }
    return h;
}

void ContentHash::add(const QString& text)
{
    const QByteArray utf8 = text.toUtf8();
    add(std::span(reinterpret_cast<const std::uint8_t*>(utf8.constData()), std::size_t(utf8.size())));
}

void ContentHash::add(double value)
{
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    mix(bits);
}

void ContentHash::mix(std::uint64_t word)
{
    m_hash = (m_hash ^ word) * 0x100000001b3ull;
    m_hash ^= m_hash >> 31;
}

Database::Database(const QString& path, OpenMode mode)
{
    const int flags = mode == OpenMode::ReadOnly    ? SQLITE_OPEN_READONLY
                      : mode == OpenMode::ReadWrite ? SQLITE_OPEN_READWRITE
                                                    : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE;
    const int rc = sqlite3_open_v2(path.toUtf8().constData(), &m_db, flags | SQLITE_OPEN_NOMUTEX, nullptr);
    if (rc != SQLITE_OK) {
        SqliteFailure failure{rc & 0xff,
                              m_db ? QString::fromUtf8(sqlite3_errmsg(m_db)) : QString::fromUtf8(sqlite3_errstr(rc))};
        sqlite3_close_v2(m_db);
        m_db = nullptr;
        throw failure;
    }
    sqlite3_extended_result_codes(m_db, 0);
    sqlite3_busy_timeout(m_db, 250);  // another program's short transaction, not a held lock
}

Database::~Database()
{
    sqlite3_close_v2(m_db);
}

void Database::fail() const
{
    throw SqliteFailure{sqlite3_errcode(m_db) & 0xff, QString::fromUtf8(sqlite3_errmsg(m_db))};
}

void Database::exec(const char* sql)
{
    if (sqlite3_exec(m_db, sql, nullptr, nullptr, nullptr) != SQLITE_OK)
        fail();
}

void Database::copyFrom(Database& source)
{
    sqlite3_backup* backup = sqlite3_backup_init(m_db, "main", source.m_db, "main");
    if (!backup)
        fail();
    const int step = sqlite3_backup_step(backup, -1);
    const int finish = sqlite3_backup_finish(backup);
    if (step != SQLITE_DONE)
        throw SqliteFailure{step & 0xff, QString::fromUtf8(sqlite3_errstr(step))};
    if (finish != SQLITE_OK)
        fail();
}

Statement::Statement(Database& db, const char* sql) : m_db(&db)
{
    if (sqlite3_prepare_v2(db.handle(), sql, -1, &m_statement, nullptr) != SQLITE_OK)
        db.fail();
}

Statement::~Statement()
{
    sqlite3_finalize(m_statement);
}

Statement& Statement::bind(int index, std::int64_t value)
{
    if (m_hash)
        m_hash->add(value);
    if (sqlite3_bind_int64(m_statement, index, value) != SQLITE_OK)
        m_db->fail();
    return *this;
}

Statement& Statement::bind(int index, double value)
{
    if (m_hash)
        m_hash->add(value);
    if (sqlite3_bind_double(m_statement, index, value) != SQLITE_OK)
        m_db->fail();
    return *this;
}

Statement& Statement::bind(int index, const QString& text)
{
    if (m_hash)
        m_hash->add(text);
    const QByteArray utf8 = text.toUtf8();
    if (sqlite3_bind_text(m_statement, index, utf8.constData(), int(utf8.size()), SQLITE_TRANSIENT) != SQLITE_OK)
        m_db->fail();
    return *this;
}

Statement& Statement::bind(int index, std::span<const std::uint8_t> blob)
{
    if (m_hash)
        m_hash->add(blob);
    // A zero-length blob, not NULL, even for an empty span.
    if (sqlite3_bind_blob64(m_statement, index, blob.empty() ? "" : static_cast<const void*>(blob.data()), blob.size(),
                            SQLITE_STATIC) != SQLITE_OK)
        m_db->fail();
    return *this;
}

Statement& Statement::bind(int index, const QByteArray& blob)
{
    return bind(index, std::span(reinterpret_cast<const std::uint8_t*>(blob.constData()), std::size_t(blob.size())));
}

void Statement::run()
{
    const int rc = sqlite3_step(m_statement);
    sqlite3_reset(m_statement);
    sqlite3_clear_bindings(m_statement);
    if (rc != SQLITE_DONE && rc != SQLITE_ROW)
        throw SqliteFailure{rc & 0xff, QString::fromUtf8(sqlite3_errmsg(m_db->handle()))};
}

bool Statement::next()
{
    const int rc = sqlite3_step(m_statement);
    if (rc == SQLITE_ROW)
        return true;
    if (rc == SQLITE_DONE)
        return false;
    throw SqliteFailure{rc & 0xff, QString::fromUtf8(sqlite3_errmsg(m_db->handle()))};
}

std::int64_t Statement::integer(int column)
{
    const std::int64_t value = sqlite3_column_int64(m_statement, column);
    if (m_hash)
        m_hash->add(value);
    return value;
}

double Statement::real(int column)
{
    const double value = sqlite3_column_double(m_statement, column);
    if (m_hash)
        m_hash->add(value);
    return value;
}

QString Statement::text(int column)
{
    const auto* bytes = reinterpret_cast<const char*>(sqlite3_column_text(m_statement, column));
    const int size = sqlite3_column_bytes(m_statement, column);
    const QString value = bytes ? QString::fromUtf8(bytes, size) : QString();
    if (m_hash)
        m_hash->add(std::span(reinterpret_cast<const std::uint8_t*>(bytes ? bytes : ""), std::size_t(size)));
    return value;
}

std::span<const std::uint8_t> Statement::blob(int column)
{
    const auto* bytes = static_cast<const std::uint8_t*>(sqlite3_column_blob(m_statement, column));
    const int size = sqlite3_column_bytes(m_statement, column);
    const std::span<const std::uint8_t> value(bytes ? bytes : reinterpret_cast<const std::uint8_t*>(""),
                                              bytes ? std::size_t(size) : 0);
    if (m_hash)
        m_hash->add(value);
    return value;
}

bool Statement::isNull(int column) const
{
    return sqlite3_column_type(m_statement, column) == SQLITE_NULL;
}

}  // namespace unbolt::model::sqlite
