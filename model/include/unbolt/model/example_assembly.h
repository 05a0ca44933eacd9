// Turns a generated example (examples/) into an Assembly, for `unbolt-cli generate` and tests.
#pragma once

#include "unbolt/examples/assembly.h"
#include "unbolt/model/assembly.h"

namespace unbolt::model {

Assembly assemblyFromExample(const examples::Assembly& example);

}  // namespace unbolt::model
