// Generated examples for the recurrence and split-stack tests: the model assembly with either
// the contact graph computed from its geometry or the contacts the generator documents.
#pragma once

#include "unbolt/examples/generators.h"
#include "unbolt/gpu/contact_graph.h"
#include "unbolt/model/assembly.h"

#include <QString>

#include <cstdint>
#include <vector>

namespace unbolt::model::test {

struct ExampleWithContacts {
    examples::Assembly example;
    Assembly assembly;
    gpu::ContactGraph contacts;
};

// `computed`: contacts from the geometry (model::contactGraph); else the generator's facts
// (model::documentedContacts).
ExampleWithContacts exampleWithContacts(const char* kind, const examples::Parameters& parameters, bool computed);

// Groups of generator part indices as sorted part lists.
std::vector<std::uint32_t> sortedParts(const std::vector<int>& group);

// The index of the part named `name`; fails the test when there is none.
std::uint32_t partNamed(const Assembly& assembly, const QString& name);

}  // namespace unbolt::model::test
