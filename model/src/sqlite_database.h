// A thin RAII layer over the SQLite C API for the project file: connections, prepared
// statements and a content hash fed with every value written or read. Failures throw
// SqliteFailure with SQLite's result code, which project_file.cpp turns into one sentence.
#pragma once

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <span>
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace unbolt::model::sqlite {

struct SqliteFailure {
    int code = 0;  // the primary result code (SQLITE_BUSY, SQLITE_FULL, …)
    QString message;
};

// A 64-bit hash of bytes, eight at a time (fast enough for the blocking store's blob).
std::uint64_t hashBytes(std::span<const std::uint8_t> bytes, std::uint64_t seed = 0x9e3779b97f4a7c15ull);

// A running hash over every value written, in write order; the reader recomputes it over
// what it reads, so damage that SQLite itself does not notice is still caught.
class ContentHash {
public:
    void add(std::span<const std::uint8_t> bytes) { mix(hashBytes(bytes) ^ bytes.size()); }
    void add(const QString& text);
    void add(std::int64_t value) { mix(std::uint64_t(value)); }
    void add(double value);
    std::int64_t value() const { return std::int64_t(m_hash); }

private:
    void mix(std::uint64_t word);
    std::uint64_t m_hash = 0xcbf29ce484222325ull;
};

enum class OpenMode { ReadOnly, ReadWrite, Create };

class Database {
public:
    Database(const QString& path, OpenMode mode);
    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    void exec(const char* sql);
    sqlite3* handle() const { return m_db; }
    [[noreturn]] void fail() const;
    // Copies every page of `source` into this database (SQLite's backup API).
    void copyFrom(Database& source);

private:
    sqlite3* m_db = nullptr;
};

class Statement {
public:
    Statement(Database& db, const char* sql);
    ~Statement();
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;

    // Binding feeds the value to `hash` when one is given (see insert()).
    Statement& bind(int index, std::int64_t value);
    Statement& bind(int index, double value);
    Statement& bind(int index, const QString& text);
    Statement& bind(int index, std::span<const std::uint8_t> blob);
    Statement& bind(int index, const QByteArray& blob);
    Statement& hashInto(ContentHash* hash)
    {
        m_hash = hash;
        return *this;
    }
    // Runs an INSERT/UPDATE to completion and resets the statement for the next row.
    void run();
    // Steps a SELECT: true while there is a row.
    bool next();

    // Column accessors; each also feeds the hash when one is set.
    std::int64_t integer(int column);
    double real(int column);
    QString text(int column);
    std::span<const std::uint8_t> blob(int column);
    bool isNull(int column) const;

private:
    Database* m_db;
    sqlite3_stmt* m_statement = nullptr;
    ContentHash* m_hash = nullptr;
};

}  // namespace unbolt::model::sqlite
