// unbolt-bench NAME [arguments]: runs one benchmark and prints its table.
#include "bench_table.h"

#include <cstdio>
#include <cstring>

int main(int argc, char** argv)
{
    using unbolt::bench::benchmarks;
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0) {
        std::printf("Usage: unbolt-bench NAME [arguments]\n\nBenchmarks:\n");
        for (const auto& b : benchmarks())
            std::printf("  %-10s %s\n", b.name, b.usage);
        return argc < 2 ? 2 : 0;
    }
    for (const auto& b : benchmarks())
        if (std::strcmp(argv[1], b.name) == 0)
            return b.run(std::vector<std::string>(argv + 2, argv + argc));
    std::fprintf(stderr, "unbolt-bench: unknown benchmark \"%s\"\n", argv[1]);
    return 2;
}
