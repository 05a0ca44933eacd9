// press — Figure 3 of the paper: a bench arbor press of 22 parts. A base plate carries a column
// and an anvil with a workpiece; the head sits on the column (two cap screws with washers into
// blind holes of the column) and holds, in a through channel, the ram: a rack touching the
// channel's side and front faces. The pinion (12 teeth, backlash all round) sits on a shaft
// running through round holes of the head; a collar and a hub with the lever and two knobs end
// the shaft. A front cover closes the channel with two screws and washers.
//
// Facts: contacts by construction; basePart = base. Holes and the pins in them share segment
// count and phase, so their polygons coincide; the pinion's 48-gon hole contains the shaft's
// 16-gon (touching along its edges).
#include "assembly_builder.h"
#include "fasteners.h"

#include "unbolt/examples/grid_solid.h"

#include <cmath>

namespace unbolt::examples {
namespace {

constexpr double kPi = 3.14159265358979323846;

Pose along(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& t)
{
    Pose pose;
    pose.rotation = rotation;
    pose.translation = t;
    return pose;
}

}  // namespace

Assembly buildPress(const ResolvedParameters& p)
{
    AssemblyBuilder b("press");
    const int N = 16;
    const double screwX = 0.035, screwZ = -0.07, screwR = 0.004, cellHalf = 0.006;
    const double shaftY = 0.46, shaftR = 0.006, channel = 0.02;

    // --- meshes -----------------------------------------------------------------------------
    const int baseMesh = b.addMesh(box({-0.15, 0, -0.12}, {0.15, 0.04, 0.14}, "base plate"));
    GridSolid column({-0.05, -screwX - cellHalf, -screwX + cellHalf, screwX - cellHalf, screwX + cellHalf, 0.05},
                     {0.04, 0.37, 0.40}, {-0.11, screwZ - cellHalf, screwZ + cellHalf, -0.03}, N);
    column.fill({-1e9, -1e9, -1e9}, {1e9, 1e9, 1e9});
    for (const double sx : {-screwX, screwX})
        column.drill({sx - 1e-6, 0.37, screwZ - 1e-6}, {sx + 1e-6, 0.40, screwZ + 1e-6}, 1, screwR);
    const int columnMesh = b.addMesh(column.build("column"));

    const double frontWall = 0.059;
    GridSolid head(
        {-0.05, -screwX - cellHalf, -screwX + cellHalf, -channel, channel, screwX - cellHalf, screwX + cellHalf, 0.05},
        {0.40, shaftY - 0.008, shaftY + 0.008, 0.52},
        {-0.11, screwZ - cellHalf, screwZ + cellHalf, -0.03, -0.008, 0.008, frontWall, 0.069, 0.079}, N);
    head.fill({-1e9, -1e9, -1e9}, {1e9, 1e9, 1e9});
    head.fill({-channel, 0, -0.03}, {channel, 1, frontWall}, false);
    head.drill({-0.05, shaftY - 1e-6, -1e-6}, {-channel, shaftY + 1e-6, 1e-6}, 0, shaftR);
    head.drill({channel, shaftY - 1e-6, -1e-6}, {0.05, shaftY + 1e-6, 1e-6}, 0, shaftR);
    for (const double sx : {-screwX, screwX}) {
        head.drill({sx - 1e-6, 0, screwZ - 1e-6}, {sx + 1e-6, 1, screwZ + 1e-6}, 1, screwR);
        head.drill({sx - 1e-6, shaftY - 1e-6, 0.069}, {sx + 1e-6, shaftY + 1e-6, 0.079}, 2, screwR);
    }
    const int headMesh = b.addMesh(head.build("head"));

    GridSolid cover({-0.05, -screwX - cellHalf, -screwX + cellHalf, screwX - cellHalf, screwX + cellHalf, 0.05},
                    {0.40, shaftY - cellHalf, shaftY + cellHalf, 0.52}, {0.079, 0.085}, N);
    cover.fill({-1e9, -1e9, -1e9}, {1e9, 1e9, 1e9});
    for (const double sx : {-screwX, screwX})
        cover.drill({sx - 1e-6, shaftY - 1e-6, 0}, {sx + 1e-6, shaftY + 1e-6, 1}, 2, screwR);
    const int coverMesh = b.addMesh(cover.build("front cover"));

    // Ram: a rack profile in (-z, y) extruded across the channel; teeth face the pinion.
    const double pitch = kPi * 0.004;
    const double rackTip = 0.022, rackRoot = 0.031, rackBack = frontWall;
    std::vector<Eigen::Vector2d> rack{{-rackBack, 0.20}, {-rackRoot, 0.20}};
    for (int i = -5; i <= 4; ++i) {
        const double yt = shaftY + (i + 0.5) * pitch;
        rack.emplace_back(-rackRoot, yt - 0.3 * pitch);
        rack.emplace_back(-rackTip, yt - 0.15 * pitch);
        rack.emplace_back(-rackTip, yt + 0.15 * pitch);
        rack.emplace_back(-rackRoot, yt + 0.3 * pitch);
    }
    rack.emplace_back(-rackRoot, 0.62);
    rack.emplace_back(-rackBack, 0.62);
    const int ramMesh = b.addMesh(extrudePolygon(rack, -channel, channel, "ram"));

    // Pinion: 12 teeth, 4 outline points each, around a 48-gon hole.
    std::vector<Eigen::Vector2d> gear;
    const double rootR = 0.019, tipR = 0.028;
    for (int t = 0; t < 12; ++t) {
        const double c = kPi + 2 * kPi * t / 12;
        const double rootHalf = 9.0 * kPi / 180, tipHalf = 4.0 * kPi / 180;
        gear.emplace_back(rootR * std::cos(c - rootHalf), rootR * std::sin(c - rootHalf));
        gear.emplace_back(tipR * std::cos(c - tipHalf), tipR * std::sin(c - tipHalf));
        gear.emplace_back(tipR * std::cos(c + tipHalf), tipR * std::sin(c + tipHalf));
        gear.emplace_back(rootR * std::cos(c + rootHalf), rootR * std::sin(c + rootHalf));
    }
    const int pinionMesh = b.addMesh(extrudeAnnulus(gear, circleLoop({0, 0}, shaftR, 48), -0.016, 0.016, "pinion"));
    const int shaftMesh = b.addMesh(cylinderY(shaftR, -0.058, 0.075, N, kRoundPhase, "shaft"));
    const int collarMesh = b.addMesh(tubeY(0.012, shaftR, 0, 0.008, N, kRoundPhase, "collar"));

    GridSolid hub({0.05, 0.075}, {0.44, shaftY - 0.008, shaftY + 0.008, 0.48},
                  {-0.012, -0.008, 0.008, 0.010, 0.026, 0.03}, N);
    hub.fill({-1e9, -1e9, -1e9}, {1e9, 1e9, 1e9});
    hub.drill({0, shaftY - 1e-6, -1e-6}, {1, shaftY + 1e-6, 1e-6}, 0, shaftR);
    hub.drill({0, 0, 0.018 - 1e-6}, {1, 1, 0.018 + 1e-6}, 1, 0.005);
    const int hubMesh = b.addMesh(hub.build("hub"));
    const int leverMesh = b.addMesh(cylinderY(0.005, 0.30, 0.62, N, kRoundPhase, "lever"));
    std::vector<Eigen::Vector2d> knobProfile{{0, 0}, {0.009, 0}};
    for (int s = 1; s < 8; ++s) {
        const double a = kPi / 2 * s / 8;
        knobProfile.emplace_back(0.011 * std::cos(a), 0.006 + 0.012 * std::sin(a));
    }
    knobProfile.emplace_back(0, 0.018);
    const int knobMesh = b.addMesh(lathe(knobProfile, N, kRoundPhase, false, "knob"));
    const int anvilMesh = b.addMesh(box({-0.04, 0.04, 0.01}, {0.04, 0.12, 0.07}, "anvil"));
    const int workMesh = b.addMesh(tubeY(0.015, 0.008, 0, 0.03, 32, kRoundPhase, "workpiece"));
    const int screwMesh = b.addMesh(capScrew(screwR, 0.143, 0.0065, 0.008, N, 12, "cap screw M8x143"));
    const int shortScrewMesh = b.addMesh(capScrew(screwR, 0.016, 0.0065, 0.006, N, 3, "cap screw M8x16"));
    const int washerMesh = b.addMesh(flatWasher(0.008, screwR, 0.002, N, "washer M8"));

    // --- parts -------------------------------------------------------------------------------
    const int base = b.addPart("base", baseMesh, Pose{}, palette::castIron);
    const int col = b.addPart("column", columnMesh, Pose{}, palette::blue);
    const int hd = b.addPart("head", headMesh, Pose{}, palette::blue);
    const int ram = b.addPart("ram", ramMesh, along(quarterTurnY(1), {0, 0, 0}), palette::steel);
    const int pinion = b.addPart("pinion", pinionMesh, along(quarterTurnY(1), {0, shaftY, 0}), palette::brass);
    const int shaft = b.addPart("shaft", shaftMesh, along(quarterTurnZ(-1), {0, shaftY, 0}), palette::darkSteel);
    const int collar = b.addPart("collar", collarMesh, along(quarterTurnZ(1), {-0.05, shaftY, 0}), palette::darkSteel);
    const int hubPart = b.addPart("hub", hubMesh, Pose{}, palette::darkSteel);
    const int lever = b.addPart("lever", leverMesh, translation({0.0625, 0, 0.018}), palette::steel);
    const int knobTop = b.addPart("knob.top", knobMesh, translation({0.0625, 0.62, 0.018}), palette::black);
    const int knobBottom =
        b.addPart("knob.bottom", knobMesh, along(quarterTurnZ(2), {0.0625, 0.30, 0.018}), palette::black);
    const int anvil = b.addPart("anvil", anvilMesh, Pose{}, palette::castIron);
    const int work = b.addPart("workpiece", workMesh, translation({0, 0.12, 0.04}), palette::copper);
    const int coverPart = b.addPart("front cover", coverMesh, Pose{}, palette::slate);

    b.addContact(base, col);
    b.addContact(base, anvil);
    b.addContact(anvil, work);
    b.addContact(col, hd);
    b.addContact(hd, ram);
    b.addContact(hd, shaft);
    b.addContact(shaft, pinion);
    b.addContact(shaft, collar);
    b.addContact(collar, hd);
    b.addContact(shaft, hubPart);
    b.addContact(hubPart, hd);
    b.addContact(hubPart, lever);
    b.addContact(lever, knobTop);
    b.addContact(lever, knobBottom);
    b.addContact(hd, coverPart);
    int n = 1;
    for (const double sx : {-screwX, screwX}) {
        const int washer =
            b.addPart(numbered("washer", n), washerMesh, translation({sx, 0.52, screwZ}), palette::steel);
        const int screw =
            b.addPart(numbered("screw.head", n), screwMesh, translation({sx, 0.522, screwZ}), palette::black);
        b.addContact(hd, washer);
        b.addContact(washer, screw);
        b.addContact(screw, hd);
        b.addContact(screw, col);
        const int frontWasher = b.addPart(numbered("washer.front", n), washerMesh,
                                          along(quarterTurnX(1), {sx, shaftY, 0.085}), palette::steel);
        const int frontScrew = b.addPart(numbered("screw.cover", n), shortScrewMesh,
                                         along(quarterTurnX(1), {sx, shaftY, 0.087}), palette::black);
        b.addContact(coverPart, frontWasher);
        b.addContact(frontWasher, frontScrew);
        b.addContact(frontScrew, coverPart);
        b.addContact(frontScrew, hd);
        ++n;
    }
    b.facts().basePart = base;
    b.scaleAll(p.value("scale"));
    return b.finish();
}

}  // namespace unbolt::examples
