// unbolt-bench import FILE...: import time, parts, triangles and geometry reuse per file.
#include "bench_table.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/assembly_info.h"

#include <QString>

#include <cstdio>

namespace unbolt::bench {
namespace {

int runImport(const std::vector<std::string>& files)
{
    Table table({"file", "parts", "placed tris", "geometries", "file inst.", "detected", "open", "dropped", "import",
                 "peak MiB"});
    for (const std::string& file : files) {
        try {
            Stopwatch watch;
            const model::Assembly assembly = model::importAssembly(QString::fromStdString(file));
            const double seconds = watch.seconds();
            const model::AssemblyInfo info = model::describeAssembly(assembly);
            table.addRow({file.substr(file.find_last_of('/') + 1), std::to_string(info.parts),
                          formatCount(double(info.placedTriangles)), std::to_string(info.geometries),
                          std::to_string(info.instancing.fileInstances),
                          std::to_string(info.instancing.detectedInstances), std::to_string(info.openParts),
                          std::to_string(info.dropped.size()), formatSeconds(seconds), formatCount(peakMemoryMiB())});
        } catch (const model::ImportError& error) {
            std::fprintf(stderr, "%s\n", error.what());
        }
    }
    std::printf("%s", table.toString().c_str());
    return 0;
}

const bool registered = [] {
    benchmarks().push_back({"import", "FILE...  import time, parts, triangles, geometry reuse", &runImport});
    return true;
}();

}  // namespace
}  // namespace unbolt::bench
