// Screws, bolts, washers and nuts shared by several generators. All are built about the y axis
// with polygons starting at kRoundPhase, so they fit GridSolid holes of the same segment count.
#pragma once

#include "unbolt/examples/assembly.h"

namespace unbolt::examples {

// Cap screw: round head from y = 0 up to headHeight, shank from y = 0 down to -length with
// `crests` thread crests (radius `radius`) and roots slightly inside, chamfered tip.
Mesh capScrew(double radius, double length, double headRadius, double headHeight, int segments, int crests,
              std::string name);
// Flat washer from y = 0 to thickness.
Mesh flatWasher(double outerRadius, double innerRadius, double thickness, int segments, std::string name);
// Nut from y = 0 to height: hexagonal (sides = 6) or square (sides = 4) outside with circumradius
// `outerRadius`, round hole; segments must be a multiple of sides and of 4.
Mesh polygonNut(int sides, double outerRadius, double holeRadius, double height, int segments, std::string name);

}  // namespace unbolt::examples
