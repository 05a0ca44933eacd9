// The fault-injecting SQLite VFS (see sqlite_fault_vfs.h).
#include "sqlite_fault_vfs.h"

#include <QFileInfo>

#include <sqlite3.h>

#include <string>

namespace unbolt::model::test {
namespace {

sqlite3_vfs* g_real = nullptr;
std::int64_t g_budget = -1;
std::int64_t g_written = 0;
std::string g_readOnlyPath;

struct FaultFile {
    sqlite3_file base;
    sqlite3_file* real;
};

sqlite3_file* real(sqlite3_file* file)
{
    return reinterpret_cast<FaultFile*>(file)->real;
}

int faultClose(sqlite3_file* f)
{
    return real(f)->pMethods->xClose(real(f));
}
int faultRead(sqlite3_file* f, void* buffer, int amount, sqlite3_int64 offset)
{
    return real(f)->pMethods->xRead(real(f), buffer, amount, offset);
}
int faultWrite(sqlite3_file* f, const void* buffer, int amount, sqlite3_int64 offset)
{
    sqlite3_int64 size = 0;
    if (const int rc = real(f)->pMethods->xFileSize(real(f), &size); rc != SQLITE_OK)
        return rc;
    const sqlite3_int64 growth = offset + amount > size ? offset + amount - size : 0;
    if (g_budget >= 0) {
        if (growth > g_budget)
            return SQLITE_FULL;
        g_budget -= growth;
    }
    g_written += amount;
    return real(f)->pMethods->xWrite(real(f), buffer, amount, offset);
}
int faultTruncate(sqlite3_file* f, sqlite3_int64 size)
{
    return real(f)->pMethods->xTruncate(real(f), size);
}
int faultSync(sqlite3_file* f, int flags)
{
    return real(f)->pMethods->xSync(real(f), flags);
}
int faultFileSize(sqlite3_file* f, sqlite3_int64* size)
{
    return real(f)->pMethods->xFileSize(real(f), size);
}
int faultLock(sqlite3_file* f, int level)
{
    return real(f)->pMethods->xLock(real(f), level);
}
int faultUnlock(sqlite3_file* f, int level)
{
    return real(f)->pMethods->xUnlock(real(f), level);
}
int faultCheckReservedLock(sqlite3_file* f, int* out)
{
    return real(f)->pMethods->xCheckReservedLock(real(f), out);
}
int faultFileControl(sqlite3_file* f, int op, void* arg)
{
    return real(f)->pMethods->xFileControl(real(f), op, arg);
}
int faultSectorSize(sqlite3_file* f)
{
    return real(f)->pMethods->xSectorSize(real(f));
}
int faultDeviceCharacteristics(sqlite3_file* f)
{
    return real(f)->pMethods->xDeviceCharacteristics(real(f));
}

// Version 1: no shared memory and no memory mapping, so every write passes through xWrite.
const sqlite3_io_methods kMethods = {1,
                                     faultClose,
                                     faultRead,
                                     faultWrite,
                                     faultTruncate,
                                     faultSync,
                                     faultFileSize,
                                     faultLock,
                                     faultUnlock,
                                     faultCheckReservedLock,
                                     faultFileControl,
                                     faultSectorSize,
                                     faultDeviceCharacteristics,
                                     nullptr,
                                     nullptr,
                                     nullptr,
                                     nullptr,
                                     nullptr,
                                     nullptr};

int faultOpen(sqlite3_vfs*, sqlite3_filename name, sqlite3_file* file, int flags, int* outFlags)
{
    auto* f = reinterpret_cast<FaultFile*>(file);
    f->real = reinterpret_cast<sqlite3_file*>(f + 1);
    if (name && (flags & SQLITE_OPEN_MAIN_DB) && !g_readOnlyPath.empty() &&
        QFileInfo(QString::fromUtf8(name)).absoluteFilePath().toStdString() == g_readOnlyPath)
        flags = (flags & ~(SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE)) | SQLITE_OPEN_READONLY;
    const int rc = g_real->xOpen(g_real, name, f->real, flags, outFlags);
    f->base.pMethods = rc == SQLITE_OK ? &kMethods : nullptr;
    return rc;
}
int faultDelete(sqlite3_vfs*, const char* name, int syncDir)
{
    return g_real->xDelete(g_real, name, syncDir);
}
int faultAccess(sqlite3_vfs*, const char* name, int flags, int* out)
{
    return g_real->xAccess(g_real, name, flags, out);
}
int faultFullPathname(sqlite3_vfs*, const char* name, int size, char* out)
{
    return g_real->xFullPathname(g_real, name, size, out);
}
int faultRandomness(sqlite3_vfs*, int size, char* out)
{
    return g_real->xRandomness(g_real, size, out);
}
int faultSleep(sqlite3_vfs*, int microseconds)
{
    return g_real->xSleep(g_real, microseconds);
}
int faultCurrentTime(sqlite3_vfs*, double* out)
{
    return g_real->xCurrentTime(g_real, out);
}
int faultGetLastError(sqlite3_vfs*, int size, char* out)
{
    return g_real->xGetLastError(g_real, size, out);
}
int faultCurrentTimeInt64(sqlite3_vfs*, sqlite3_int64* out)
{
    return g_real->xCurrentTimeInt64(g_real, out);
}

sqlite3_vfs g_vfs;

}  // namespace

FaultVfs::FaultVfs()
{
    g_real = sqlite3_vfs_find(nullptr);
    g_budget = -1;
    g_written = 0;
    g_readOnlyPath.clear();
    g_vfs = sqlite3_vfs{};
    g_vfs.iVersion = 2;
    g_vfs.szOsFile = int(sizeof(FaultFile)) + g_real->szOsFile;
    g_vfs.mxPathname = g_real->mxPathname;
    g_vfs.zName = "unbolt-fault";
    g_vfs.xOpen = faultOpen;
    g_vfs.xDelete = faultDelete;
    g_vfs.xAccess = faultAccess;
    g_vfs.xFullPathname = faultFullPathname;
    g_vfs.xRandomness = faultRandomness;
    g_vfs.xSleep = faultSleep;
    g_vfs.xCurrentTime = faultCurrentTime;
    g_vfs.xGetLastError = faultGetLastError;
    g_vfs.xCurrentTimeInt64 = faultCurrentTimeInt64;
    sqlite3_vfs_register(&g_vfs, 1);
}

FaultVfs::~FaultVfs()
{
    sqlite3_vfs_register(g_real, 1);
    sqlite3_vfs_unregister(&g_vfs);
}

void FaultVfs::limitGrowth(std::int64_t bytes)
{
    g_budget = bytes;
}

void FaultVfs::openReadOnly(const QString& path)
{
    g_readOnlyPath = path.isEmpty() ? std::string() : QFileInfo(path).absoluteFilePath().toStdString();
}

std::int64_t FaultVfs::bytesWritten() const
{
    return g_written;
}

}  // namespace unbolt::model::test
