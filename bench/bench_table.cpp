// Table formatting and process measurements for unbolt-bench.
#include "bench_table.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace unbolt::bench {

std::string Table::toString() const
{
    std::vector<std::size_t> width(m_header.size(), 0);
    for (std::size_t c = 0; c < m_header.size(); ++c)
        width[c] = m_header[c].size();
    for (const auto& row : m_rows)
        for (std::size_t c = 0; c < row.size() && c < width.size(); ++c)
            width[c] = std::max(width[c], row[c].size());
    auto numeric = [](const std::string& s) {
        return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-');
    };
    std::ostringstream out;
    auto line = [&](const std::vector<std::string>& row) {
        out << '|';
        for (std::size_t c = 0; c < width.size(); ++c) {
            const std::string cell = c < row.size() ? row[c] : std::string();
            const std::string pad(width[c] - cell.size(), ' ');
            out << ' ' << (numeric(cell) ? pad + cell : cell + pad) << " |";
        }
        out << '\n';
    };
    line(m_header);
    out << '|';
    for (std::size_t w : width)
        out << std::string(w + 2, '-') << '|';
    out << '\n';
    for (const auto& row : m_rows)
        line(row);
    return out.str();
}

std::string formatSeconds(double seconds)
{
    char text[32];
    if (seconds < 1e-3)
        std::snprintf(text, sizeof text, "%.1f us", seconds * 1e6);
    else if (seconds < 1)
        std::snprintf(text, sizeof text, "%.1f ms", seconds * 1e3);
    else
        std::snprintf(text, sizeof text, "%.2f s", seconds);
    return text;
}

std::string formatCount(double value)
{
    char text[32];
    if (value >= 1e6)
        std::snprintf(text, sizeof text, "%.2fM", value / 1e6);
    else if (value >= 1e4)
        std::snprintf(text, sizeof text, "%.1fk", value / 1e3);
    else
        std::snprintf(text, sizeof text, "%.0f", value);
    return text;
}

void resetPeakMemory()
{
    std::ofstream("/proc/self/clear_refs") << "5";
}

double peakMemoryMiB()
{
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == "VmHWM:") {
            double kib = 0;
            status >> kib;
            return kib / 1024.0;
        }
        status.ignore(1 << 12, '\n');
    }
    return 0;
}

std::vector<Benchmark>& benchmarks()
{
    static std::vector<Benchmark> all;
    return all;
}

}  // namespace unbolt::bench
