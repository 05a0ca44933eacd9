#include "assembly_builder.h"
namespace unbolt::examples {
Assembly buildEngine(const ResolvedParameters&) { throw GeneratorError("todo"); }
}
