// A SQLite VFS shim for the file tests: installed as the default VFS while it lives, it can
// refuse to let files grow beyond a byte budget (a disk that fills up: overwriting existing
// bytes still works, as on a real disk) and open one file read-only (as for a write-protected
// file, which root's tests cannot make with chmod).
#pragma once

#include <QString>

#include <cstdint>

namespace unbolt::model::test {

class FaultVfs {
public:
    FaultVfs();
    ~FaultVfs();
    FaultVfs(const FaultVfs&) = delete;
    FaultVfs& operator=(const FaultVfs&) = delete;

    // Files may grow by `bytes` in all from now on; negative: no limit.
    void limitGrowth(std::int64_t bytes);
    // Opens the database at `path` read-only whatever the caller asks; empty: none.
    void openReadOnly(const QString& path);
    // Bytes written through the shim since construction (every file).
    std::int64_t bytesWritten() const;
};

}  // namespace unbolt::model::test
