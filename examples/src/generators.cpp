// The generator table: specs with documented parameters, validation and dispatch.
#include "unbolt/examples/generators.h"

#include "assembly_builder.h"

namespace unbolt::examples {
namespace {

using Builder = Assembly (*)(const ResolvedParameters&);

struct GeneratorEntry {
    GeneratorSpec spec;
    Builder build;
};

const std::vector<GeneratorEntry>& entries()
{
    static const std::vector<GeneratorEntry> table{
        {{"container",
          "Figure 2 of the paper: a box of bottom, four walls and a lid with a block inside touching one wall; "
          "locally free upward, globally blocked by the lid.",
          {{"size", 0.5, 0.05, 10.0, false, "outer width of the box in metres"}}},
         &buildContainer},
        {{"press",
          "Figure 3: an arbor press of 22 parts (base, column, head, ram rack, pinion on a shaft, handle, "
          "screws, washers, collar, anvil).",
          {{"scale", 1.0, 0.1, 10.0, false, "uniform scale (1 = a 0.5 m tall bench press)"}}},
         &buildPress},
        {{"valve",
          "Figure 7(a): a valve body with bonnet, pipe flanges, screws, and square nuts in pockets that "
          "only a dual (down, then sideways) translation frees.",
          {{"pocketNuts", 4, 0, 4, true,
            "how many of the four bonnet nuts sit in lipped pockets (the rest sit in open recesses)"}}},
         &buildValve},
        {{"wall",
          "Two brick piers on a ground slab, a lintel over the gap and a stack of bricks on the lintel: "
          "removing the lintel or a pier course leaves parts floating.",
          {{"courses", 6, 2, 40, true, "courses of each pier"},
           {"gapBricks", 3, 3, 12, true, "width of the gap in brick lengths"},
           {"stackCourses", 3, 1, 12, true, "courses of the stack resting on the lintel"}}},
         &buildWall},
        {{"studs",
          "A tower of stud-locked 2x4 bricks in running bond on a studded base plate.",
          {{"columns", 4, 1, 32, true, "bricks along x per layer"},
           {"rows", 5, 1, 32, true, "bricks along z per layer"},
           {"layers", 25, 1, 200, true, "layers of bricks"}}},
         &buildStuds},
        {{"tower",
          "The Leaning Tower case: a tilted tower of floor rings, columns, arches, cella walls and interlocked "
          "lamp rings; levels = 10, bays = 32 gives 4,193 parts and about 500k triangles.",
          {{"levels", 10, 1, 40, true, "storeys of the colonnade"},
           {"bays", 32, 8, 64, true, "columns (and arches) per ring"},
           {"tilt", 3.97, 0.0, 10.0, false, "lean of the tower in degrees"}}},
         &buildTower},
        {{"engine",
          "A twin-bank engine: block, pistons and rings, heads, valve covers over a valvetrain, oil pan, crankshaft, "
          "gear, pulley, flywheel with ring gear, many screws and washers (10 per bank: 495 parts, about 500k "
          "triangles).",
          {{"cylinders", 10, 1, 12, true, "cylinders per bank (two banks)"}}},
         &buildEngine},
        {{"radial",
          "A radial engine: finned cylinders with heads, clamp bolts and plugs repeated around the crankcase.",
          {{"cylinders", 9, 3, 24, true, "cylinders around the crankcase"}}},
         &buildRadial},
        {{"interlock",
          "A chain of links made of box bars: consecutive links are interlocked, no translation separates them.",
          {{"links", 2, 2, 50, true, "links in the chain"}}},
         &buildInterlock},
    };
    return table;
}

}  // namespace

const std::vector<GeneratorSpec>& generatorSpecs()
{
    static const std::vector<GeneratorSpec> specs = [] {
        std::vector<GeneratorSpec> result;
        for (const auto& entry : entries())
            result.push_back(entry.spec);
        return result;
    }();
    return specs;
}

Assembly generate(std::string_view kind, const Parameters& parameters)
{
    for (const auto& entry : entries())
        if (entry.spec.kind == kind)
            return entry.build(ResolvedParameters(entry.spec, parameters));
    throw GeneratorError("unknown example kind '" + std::string(kind) + "'");
}

}  // namespace unbolt::examples
