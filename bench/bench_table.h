// Plain-text tables for benchmark output, and a monotonic stopwatch.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace unbolt::bench {

class Table {
public:
    explicit Table(std::vector<std::string> header) : m_header(std::move(header)) {}
    void addRow(std::vector<std::string> row) { m_rows.push_back(std::move(row)); }
    std::string toString() const;  // columns padded, numbers right-aligned

private:
    std::vector<std::string> m_header;
    std::vector<std::vector<std::string>> m_rows;
};

class Stopwatch {
public:
    Stopwatch() : m_start(std::chrono::steady_clock::now()) {}
    double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count(); }

private:
    std::chrono::steady_clock::time_point m_start;
};

std::string formatSeconds(double seconds);
std::string formatCount(double value);
// Peak resident memory of this process in MiB (from /proc/self/status), 0 if unknown.
double peakMemoryMiB();
// Starts a new peak for peakMemoryMiB() (Linux: /proc/self/clear_refs).
void resetPeakMemory();

// Benchmarks register here; main() dispatches on the first argument.
struct Benchmark {
    const char* name;
    const char* usage;
    int (*run)(const std::vector<std::string>& arguments);
};
std::vector<Benchmark>& benchmarks();

}  // namespace unbolt::bench
