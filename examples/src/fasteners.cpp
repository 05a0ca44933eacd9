// Fasteners as lathes and extruded annuli.
#include "fasteners.h"

#include "unbolt/examples/mesh_builder.h"

#include <stdexcept>

namespace unbolt::examples {

Mesh capScrew(double radius, double length, double headRadius, double headHeight, int segments, int crests,
              std::string name)
{
    // Profile from the tip pole up to the head pole; the thread stays within the nominal radius,
    // so the crests touch the hole's polygon and nothing pokes into it.
    const double root = radius * 0.9;
    const double chamfer = std::min(radius * 0.3, length * 0.1);
    std::vector<Eigen::Vector2d> profile;
    profile.emplace_back(0.0, -length);
    profile.emplace_back(root - chamfer, -length);
    profile.emplace_back(root, -length + chamfer);
    const double threadTop = -length * 0.35;
    const double threadStart = -length + chamfer;
    if (crests > 0) {
        const double pitch = (threadTop - threadStart) / crests;
        for (int c = 0; c < crests; ++c) {
            profile.emplace_back(radius, threadStart + pitch * (c + 0.5));
            profile.emplace_back(root, threadStart + pitch * (c + 1.0));
        }
    }
    profile.emplace_back(radius, threadTop + (0 - threadTop) * 0.1);
    profile.emplace_back(radius, 0.0);
    profile.emplace_back(headRadius, 0.0);
    profile.emplace_back(headRadius, headHeight * 0.85);
    profile.emplace_back(headRadius * 0.85, headHeight);
    profile.emplace_back(0.0, headHeight);
    return lathe(profile, segments, kRoundPhase, false, std::move(name));
}

Mesh flatWasher(double outerRadius, double innerRadius, double thickness, int segments, std::string name)
{
    return tubeY(outerRadius, innerRadius, 0.0, thickness, segments, kRoundPhase, std::move(name));
}

Mesh polygonNut(int sides, double outerRadius, double holeRadius, double height, int segments, std::string name)
{
    if (segments % sides != 0 || segments % 4 != 0)
        throw std::logic_error("polygonNut: segments must be a multiple of sides and of 4");
    const auto outer = regularPolygonLoop({0, 0}, outerRadius, sides, segments / sides, kRoundPhase);
    const auto inner = circleLoop({0, 0}, holeRadius, segments, kRoundPhase);
    Pose zToY;
    zToY.rotation = quarterTurnX(-1);
    Mesh nut = transformed(extrudeAnnulus(outer, inner, 0.0, height), zToY);
    nut.name = std::move(name);
    return nut;
}

}  // namespace unbolt::examples
