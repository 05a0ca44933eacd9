// Generator settings under test: every default and a few others, the tower at 4,193 parts.
#include "example_cases.h"

#include <map>
#include <memory>

namespace unbolt::examples::test {

const std::vector<ExampleCase>& exampleCases()
{
    static const std::vector<ExampleCase> cases{
        {"container_default", "container", {}},
        {"container_size2", "container", {{"size", 2.0}}},
        {"press_default", "press", {}},
        {"press_half", "press", {{"scale", 0.5}}},
        {"valve_default", "valve", {}},
        {"valve_two_pockets", "valve", {{"pocketNuts", 2}}},
        {"wall_default", "wall", {}},
        {"wall_wide", "wall", {{"courses", 5}, {"gapBricks", 5}, {"stackCourses", 4}}},
        {"studs_default", "studs", {}},
        {"studs_small", "studs", {{"columns", 2}, {"rows", 1}, {"layers", 3}}},
        {"tower_small", "tower", {{"levels", 2}, {"bays", 8}}},
        {"tower_4193", "tower", {{"levels", 10}, {"bays", 32}}},
        {"engine_default", "engine", {}},
        {"engine_v4", "engine", {{"cylinders", 2}}},
        {"radial_default", "radial", {}},
        {"radial_five", "radial", {{"cylinders", 5}}},
        {"interlock_default", "interlock", {}},
        {"interlock_chain", "interlock", {{"links", 5}}},
    };
    return cases;
}

const Assembly& assemblyOf(const ExampleCase& c)
{
    static std::map<std::string, std::unique_ptr<Assembly>> cache;
    auto& slot = cache[c.label];
    if (!slot)
        slot = std::make_unique<Assembly>(generate(c.kind, c.parameters));
    return *slot;
}

}  // namespace unbolt::examples::test
