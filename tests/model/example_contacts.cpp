// Generated examples with contact graphs (see example_contacts.h).
#include "example_contacts.h"

#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/example_assembly.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace unbolt::model::test {

ExampleWithContacts exampleWithContacts(const char* kind, const examples::Parameters& parameters, bool computed)
{
    ExampleWithContacts result;
    result.example = examples::generate(kind, parameters);
    result.assembly = assemblyFromExample(result.example);
    result.contacts = computed ? contactGraph(result.assembly) : documentedContacts(result.example);
    return result;
}

std::vector<std::uint32_t> sortedParts(const std::vector<int>& group)
{
    std::vector<std::uint32_t> parts(group.begin(), group.end());
    std::sort(parts.begin(), parts.end());
    return parts;
}

std::uint32_t partNamed(const Assembly& assembly, const QString& name)
{
    for (std::uint32_t p = 0; p < assembly.parts.size(); ++p)
        if (assembly.parts[p].name == name)
            return p;
    ADD_FAILURE() << "no part named " << name.toStdString();
    return 0;
}

}  // namespace unbolt::model::test
