// The generator settings every geometry test runs on, with the assemblies built once and cached.
#pragma once

#include "unbolt/examples/generators.h"

#include <string>
#include <vector>

namespace unbolt::examples::test {

struct ExampleCase {
    std::string label;   // a gtest-safe name, e.g. "tower_4193"
    std::string kind;
    Parameters parameters;
};

const std::vector<ExampleCase>& exampleCases();
// The assembly of a case, generated on first use.
const Assembly& assemblyOf(const ExampleCase& c);

}  // namespace unbolt::examples::test
