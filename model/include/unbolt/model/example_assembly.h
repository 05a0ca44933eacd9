// Turns a generated example (examples/) into an Assembly, for `unbolt-cli generate` and tests.
#pragma once

#include "unbolt/examples/assembly.h"
#include "unbolt/gpu/contact_graph.h"
#include "unbolt/model/assembly.h"

namespace unbolt::model {

Assembly assemblyFromExample(const examples::Assembly& example);

// The contacts the generator documents (Facts::contacts) as a contact graph, without areas or
// normals: for tests and benchmarks of graph searches on models whose computed contact graph
// takes long to build.
gpu::ContactGraph documentedContacts(const examples::Assembly& example);

}  // namespace unbolt::model
