// radial — a radial engine lying on its back: an n-sided crankcase (a lathe with one flat facet
// per cylinder) carries `cylinders` identical units turned about the vertical crank axis. A unit
// is a finely finned barrel with a base flange standing on its facet, a domed head with a spark
// plug, and four clamp bolts whose heads hold the flange rim down while their shank tips rest on
// the facet. On top sit a nose case, a hexagonal propeller shaft, a hexagonal hub and three
// blades; a rear cover sits under the crankcase.
//
// Facts: contacts by construction; basePart = crankcase; recurringGroups = each cylinder unit
// (barrel, head, plug, four bolts), the same constellation at `cylinders` relative rotations.
#include "assembly_builder.h"
#include "fasteners.h"

#include <cmath>

namespace unbolt::examples {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

Assembly buildRadial(const ResolvedParameters& p)
{
    const int n = p.integer("cylinders");
    AssemblyBuilder b("radial");
    const double footprint = 0.076, margin = 0.014;
    const double facet = std::max(0.12, (footprint + margin) / std::tan(kPi / n));
    const double caseRadius = facet / std::cos(kPi / n);
    const double caseHalfHeight = 0.1;

    const int caseMesh = b.addMesh(
        lathe({{0, -caseHalfHeight}, {caseRadius, -caseHalfHeight}, {caseRadius, caseHalfHeight}, {0, caseHalfHeight}},
              n, -kPi / n, false, "crankcase"));
    std::vector<Eigen::Vector2d> barrel{{0, 0}, {0.055, 0}, {0.055, 0.01}, {0.045, 0.01}};
    for (double y = 0.03; y + 0.004 < 0.165; y += 0.008) {
        barrel.emplace_back(0.045, y);
        barrel.emplace_back(0.065, y + 0.0005);
        barrel.emplace_back(0.065, y + 0.0035);
        barrel.emplace_back(0.045, y + 0.004);
    }
    barrel.emplace_back(0.045, 0.165);
    barrel.emplace_back(0.05, 0.165);
    barrel.emplace_back(0.05, 0.17);
    barrel.emplace_back(0, 0.17);
    const int barrelMesh = b.addMesh(lathe(barrel, 48, kRoundPhase, false, "cylinder barrel"));
    const int headMesh =
        b.addMesh(lathe({{0, 0}, {0.05, 0}, {0.055, 0.02}, {0.05, 0.05}, {0.035, 0.07}, {0.02, 0.08}, {0, 0.08}}, 48,
                        kRoundPhase, false, "cylinder head"));
    const int plugMesh =
        b.addMesh(lathe({{0, 0}, {0.011, 0}, {0.011, 0.012}, {0.007, 0.014}, {0.006, 0.05}, {0.003, 0.055}, {0, 0.055}},
                        24, kRoundPhase, false, "spark plug"));
    const int boltMesh = b.addMesh(capScrew(0.005, 0.01, 0.012, 0.008, 24, 0, "clamp bolt"));
    const int noseMesh =
        b.addMesh(lathe({{0, 0}, {0.1, 0}, {0.08, 0.08}, {0.05, 0.1}, {0, 0.1}}, 48, kRoundPhase, false, "nose case"));
    const int shaftMesh = b.addMesh(cylinderY(0.02, 0, 0.1, 6, -kPi / 6, "propeller shaft"));
    const int hubMesh = b.addMesh(tubeY(0.045, 0.02, 0, 0.08, 6, -kPi / 6, "propeller hub"));
    const double hubFacet = 0.045 * std::cos(kPi / 6);
    Pose upright;
    upright.rotation = quarterTurnX(-1);
    Mesh blade = transformed(
        extrudePolygon(
            {{hubFacet, -0.015}, {0.1, -0.035}, {0.5, -0.02}, {0.52, 0}, {0.5, 0.02}, {0.1, 0.035}, {hubFacet, 0.015}},
            0.01, 0.07),
        upright);
    blade.name = "propeller blade";
    const int bladeMesh = b.addMesh(std::move(blade));
    const int rearMesh =
        b.addMesh(lathe({{0, -0.05}, {0.1, -0.05}, {0.1, 0}, {0, 0}}, 48, kRoundPhase, false, "rear cover"));

    const int crankcase = b.addPart("crankcase", caseMesh, Pose{}, palette::darkSteel);
    Facts& facts = b.facts();
    facts.basePart = crankcase;
    for (int i = 0; i < n; ++i) {
        const double theta = 2 * kPi * i / n;
        Pose unit;
        unit.rotation = rotationAbout(Eigen::Vector3d::UnitY(), -theta).rotation * quarterTurnZ(-1);
        unit.translation = unit.rotation * Eigen::Vector3d(0, facet, 0);
        const auto at = [&](const Eigen::Vector3d& local) {
            Pose q = translation(local).then(unit);
            return q;
        };
        const std::string tag = "." + std::to_string(i + 1);
        const int barrelPart = b.addPart("barrel" + tag, barrelMesh, unit, palette::steel, "cylinder" + tag);
        const int head = b.addPart("head" + tag, headMesh, at({0, 0.17, 0}), palette::copper, "cylinder" + tag);
        const int plug = b.addPart("plug" + tag, plugMesh, at({0, 0.25, 0}), palette::marble, "cylinder" + tag);
        b.addContact(crankcase, barrelPart);
        b.addContact(barrelPart, head);
        b.addContact(head, plug);
        std::vector<int> group{barrelPart, head, plug};
        for (int k = 0; k < 4; ++k) {
            const double a = kPi / 4 + kPi / 2 * k;
            const int bolt =
                b.addPart(numbered("clamp bolt" + tag, k + 1), boltMesh,
                          at({0.064 * std::cos(a), 0.01, 0.064 * std::sin(a)}), palette::black, "cylinder" + tag);
            b.addContact(bolt, barrelPart);
            b.addContact(bolt, crankcase);
            group.push_back(bolt);
        }
        facts.recurringGroups.push_back(group);
    }
    const int nose = b.addPart("nose case", noseMesh, translation({0, caseHalfHeight, 0}), palette::darkSteel);
    const int shaft =
        b.addPart("propeller shaft", shaftMesh, translation({0, caseHalfHeight + 0.1, 0}), palette::steel);
    const int hub = b.addPart("propeller hub", hubMesh, translation({0, caseHalfHeight + 0.1, 0}), palette::wood);
    const int rear = b.addPart("rear cover", rearMesh, translation({0, -caseHalfHeight, 0}), palette::darkSteel);
    b.addContact(crankcase, nose);
    b.addContact(crankcase, rear);
    b.addContact(nose, shaft);
    b.addContact(nose, hub);
    b.addContact(shaft, hub);
    for (int k = 0; k < 3; ++k) {
        Pose bladePose = rotationAbout(Eigen::Vector3d::UnitY(), -2 * kPi * k / 3);
        bladePose.translation = {0, caseHalfHeight + 0.1, 0};
        const int bladePart = b.addPart(numbered("blade", k + 1), bladeMesh, bladePose, palette::wood);
        b.addContact(hub, bladePart);
    }
    return b.finish();
}

}  // namespace unbolt::examples
