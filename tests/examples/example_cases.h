// The generator settings every geometry test runs on, with the assemblies built once and cached.
#pragma once

#include "unbolt/examples/generators.h"

#include <ostream>
#include <string>
#include <vector>

namespace unbolt::examples::test {

struct ExampleCase {
    std::string label;  // a gtest-safe name, e.g. "tower_4193"
    std::string kind;
    Parameters parameters;
};

// gtest prints the case by its label instead of its bytes.
inline void PrintTo(const ExampleCase& c, std::ostream* out)
{
    *out << c.label;
}

const std::vector<ExampleCase>& exampleCases();
// The assembly of a case, generated on first use.
const Assembly& assemblyOf(const ExampleCase& c);

}  // namespace unbolt::examples::test
