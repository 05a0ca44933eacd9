// The example-assembly generators: deterministic, exact, each with its documented facts.
#pragma once

#include "unbolt/examples/assembly.h"

#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace unbolt::examples {

// A numeric parameter a generator accepts, with its default and allowed range.
struct ParameterSpec {
    std::string name;
    double defaultValue = 0;
    double minValue = 0;
    double maxValue = 0;
    bool integer = true;
    std::string description;
};

struct GeneratorSpec {
    std::string kind;
    std::string description;
    std::vector<ParameterSpec> parameters;
};

// Thrown for an unknown kind, an unknown parameter or a value out of range.
class GeneratorError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

using Parameters = std::map<std::string, double, std::less<>>;

// Every generator, in a fixed order: container, press, valve, wall, studs, tower, engine,
// radial, interlock.
const std::vector<GeneratorSpec>& generatorSpecs();

// Builds the assembly of `kind`; parameters not given take their defaults.
Assembly generate(std::string_view kind, const Parameters& parameters = {});

}  // namespace unbolt::examples
