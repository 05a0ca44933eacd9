// The blocking engine's view of an assembly: geometries and rigid placements.
#pragma once

#include "unbolt/gpu/scene.h"
#include "unbolt/model/assembly.h"

namespace unbolt::model {

gpu::Scene blockingScene(const Assembly& assembly);

}  // namespace unbolt::model
