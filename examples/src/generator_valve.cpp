// valve — Figure 7(a): a gate-valve body (a GridSolid block with a through bore along x, a blind
// stem hole and four corner pockets under its top face), a bonnet bolted on top with four bolts,
// washers and square nuts, pipe flanges with pipes on both sides (four cap screws and washers each),
// a stem through the bonnet with a gland nut, a handwheel and a wheel nut: 38 parts.
//
// Pocket geometry (per pocketed nut, opening toward the nearer z face of the body): the pocket is
// 20 mm wide around the 16 mm square nut, 13 mm tall; the nut hangs on the bolt touching the
// pocket ceiling (y 65..73 mm over a floor at 60 mm). The body face is open below a lip: the
// window reaches from the floor up to 70 mm, the lip from 70 to 73 mm starts 1 mm in front of
// the nut. With the bolt gone, any upward motion hits the ceiling, any sideways or backward one a
// wall, forward the lip, and a straight downward-forward line would have to drop 3 mm within
// 1 mm of travel and then meets the floor under the nut: no straight removal. The L-shaped motion
// down 3..5 mm along the nut's own y, then along its own x (out of the window), is free. The
// nut's local x points out of its pocket.
//
// Facts: contacts by construction; basePart = body; needsDualMove = the pocketed nuts (the first
// `pocketNuts` of the four; the others sit in open recesses without lip); recurringGroups = each
// bonnet bolt with its washer and nut, each flange screw with its washer.
#include "assembly_builder.h"
#include "fasteners.h"

#include "unbolt/examples/grid_solid.h"

#include <cmath>

namespace unbolt::examples {

Assembly buildValve(const ResolvedParameters& p)
{
    const int pocketNuts = p.integer("pocketNuts");
    AssemblyBuilder b("valve");
    const int N = 24;
    const double half = 0.05, top = 0.09;
    const double c = 0.03;  // pocket/bolt centres at (±c, ±c)
    const double boltR = 0.005, boltCell = 0.007;
    const double floorY = 0.060, windowY = 0.070, ceilingY = 0.073;
    const double nutHalf = 0.008, nutHeight = 0.008;
    const double pocketHalf = 0.010, lipZ = c + nutHalf + 0.001;
    const double boreY = 0.03, boreR = 0.012, boreCellY = 0.014, boreCellZ = 0.016;
    const double stemR = 0.006, stemBottom = 0.06;
    const double screwR = 0.004, screwYs[2] = {0.009, 0.051}, screwCell = 0.006;

    std::vector<double> xs{-half, half}, zs{-half, half};
    for (const double s : {-1.0, 1.0}) {
        for (const double d : {pocketHalf, boltCell, -boltCell, -pocketHalf}) {
            xs.push_back(s * c + d);
            zs.push_back(s * c + d);
        }
        zs.push_back(s * lipZ);
        xs.push_back(s * boreCellZ);
        zs.push_back(s * boreCellZ);
    }
    std::vector<double> ys{0, top, boreY - boreCellY, boreY + boreCellY, stemBottom, floorY, windowY, ceilingY};
    for (const double y : screwYs) {
        ys.push_back(y - screwCell);
        ys.push_back(y + screwCell);
    }
    GridSolid body(xs, ys, zs, N);
    body.fill({-1e9, -1e9, -1e9}, {1e9, 1e9, 1e9});
    int corner = 0;
    for (const double sz : {1.0, -1.0})
        for (const double sx : {1.0, -1.0}) {
            const double cx = sx * c, cz = sz * c;
            const double zBack = cz - sz * pocketHalf;
            const double zFace = sz * half;
            const auto zRange = [](double a, double bb) {
                return std::array<double, 2>{std::min(a, bb), std::max(a, bb)};
            };
            const auto pocketZ = zRange(zBack, zFace);
            body.fill({cx - pocketHalf, floorY, pocketZ[0]}, {cx + pocketHalf, ceilingY, pocketZ[1]}, false);
            if (corner < pocketNuts) {
                const auto lip = zRange(sz * lipZ, zFace);
                body.fill({cx - pocketHalf, windowY, lip[0]}, {cx + pocketHalf, ceilingY, lip[1]}, true);
            }
            body.drill({cx - 1e-6, ceilingY, cz - 1e-6}, {cx + 1e-6, top, cz + 1e-6}, 1, boltR);
            ++corner;
        }
    body.drill({-1, boreY - 1e-6, -1e-6}, {1, boreY + 1e-6, 1e-6}, 0, boreR);
    body.drill({-1e-6, stemBottom, -1e-6}, {1e-6, top, 1e-6}, 1, stemR);
    for (const double sx : {-1.0, 1.0})
        for (const double y : screwYs)
            for (const double sz : {-1.0, 1.0}) {
                const double x0 = sx > 0 ? c + boltCell : -half, x1 = sx > 0 ? half : -c - boltCell;
                body.drill({x0, y - 1e-6, sz * c - 1e-6}, {x1, y + 1e-6, sz * c + 1e-6}, 0, screwR);
            }
    const int bodyMesh = b.addMesh(body.build("valve body"));

    GridSolid bonnet({-half, -c - boltCell, -c + boltCell, -boreCellZ, boreCellZ, c - boltCell, c + boltCell, half},
                     {top, top + 0.01},
                     {-half, -c - boltCell, -c + boltCell, -boreCellZ, boreCellZ, c - boltCell, c + boltCell, half}, N);
    bonnet.fill({-1e9, -1e9, -1e9}, {1e9, 1e9, 1e9});
    for (const double sx : {-c, c})
        for (const double sz : {-c, c})
            bonnet.drill({sx - 1e-6, 0, sz - 1e-6}, {sx + 1e-6, 1, sz + 1e-6}, 1, boltR);
    bonnet.drill({-1e-6, 0, -1e-6}, {1e-6, 1, 1e-6}, 1, stemR);
    const int bonnetMesh = b.addMesh(bonnet.build("bonnet"));

    // Flange for the +x side, in the body's frame; the -x flange is it turned half a turn about y.
    const double flangeT = 0.012;
    GridSolid flange({half, half + flangeT},
                     {0, screwYs[0] - screwCell, screwYs[0] + screwCell, boreY - boreCellY, boreY + boreCellY,
                      screwYs[1] - screwCell, screwYs[1] + screwCell, 0.06},
                     {-half, -c - boltCell, -c + boltCell, -boreCellZ, boreCellZ, c - boltCell, c + boltCell, half}, N);
    flange.fill({-1e9, -1e9, -1e9}, {1e9, 1e9, 1e9});
    flange.drill({0, boreY - 1e-6, -1e-6}, {1, boreY + 1e-6, 1e-6}, 0, boreR);
    for (const double y : screwYs)
        for (const double sz : {-c, c})
            flange.drill({0, y - 1e-6, sz - 1e-6}, {1, y + 1e-6, sz + 1e-6}, 0, screwR);
    const int flangeMesh = b.addMesh(flange.build("pipe flange"));

    const int pipeMesh = b.addMesh(tubeY(0.02, boreR, 0, 0.06, N, kRoundPhase, "pipe"));
    const double boltLength = 0.002 + 0.01 + (top - ceilingY) + nutHeight + 0.002;
    const int boltMesh = b.addMesh(capScrew(boltR, boltLength, 0.008, 0.006, N, 8, "bolt M10"));
    const int washerMesh = b.addMesh(flatWasher(0.009, boltR, 0.002, N, "washer M10"));
    const int squareNutMesh = b.addMesh(polygonNut(4, nutHalf * std::sqrt(2.0), boltR, nutHeight, N, "square nut M10"));
    const int screwMesh = b.addMesh(capScrew(screwR, 0.024, 0.0065, 0.005, N, 6, "cap screw M8x24"));
    const int screwWasherMesh = b.addMesh(flatWasher(0.007, screwR, 0.002, N, "washer M8"));
    const int stemMesh = b.addMesh(cylinderY(stemR, stemBottom + 0.002, 0.14, N, kRoundPhase, "stem"));
    const int glandMesh = b.addMesh(polygonNut(6, 0.011, stemR, 0.008, N, "gland nut"));
    const int wheelMesh = b.addMesh(tubeY(0.025, stemR, 0.125, 0.133, N, kRoundPhase, "handwheel"));
    const int wheelNutMesh = b.addMesh(polygonNut(6, 0.010, stemR, 0.006, N, "wheel nut"));

    const int bodyPart = b.addPart("body", bodyMesh, Pose{}, palette::castIron);
    const int bonnetPart = b.addPart("bonnet", bonnetMesh, Pose{}, palette::castIron);
    b.addContact(bodyPart, bonnetPart);
    Facts& facts = b.facts();
    corner = 0;
    for (const double sz : {1.0, -1.0})
        for (const double sx : {1.0, -1.0}) {
            const double cx = sx * c, cz = sz * c;
            const int n = corner + 1;
            // Bolt and washer turn with the nut (their polygons map onto themselves), so the four
            // bolt/washer/nut groups are congruent.
            const Eigen::Matrix3d turn = quarterTurnY(sz > 0 ? -1 : 1);  // nut's local x out of the pocket
            Pose washerPose{turn, {cx, top + 0.01, cz}};
            Pose boltPose{turn, {cx, top + 0.012, cz}};
            const int washer = b.addPart(numbered("washer.bonnet", n), washerMesh, washerPose, palette::steel);
            const int bolt = b.addPart(numbered("bolt.bonnet", n), boltMesh, boltPose, palette::darkSteel);
            Pose nutPose{turn, {cx, ceilingY - nutHeight, cz}};
            const bool pocketed = corner < pocketNuts;
            const int nut = b.addPart(pocketed ? numbered("nut.pocket", n) : numbered("nut.recess", n), squareNutMesh,
                                      nutPose, pocketed ? palette::red : palette::brass);
            b.addContact(bonnetPart, washer);
            b.addContact(washer, bolt);
            b.addContact(bolt, bonnetPart);
            b.addContact(bolt, bodyPart);
            b.addContact(bolt, nut);
            b.addContact(nut, bodyPart);
            if (pocketed)
                facts.needsDualMove.push_back(nut);
            facts.recurringGroups.push_back({washer, bolt, nut});
            ++corner;
        }
    int screwNumber = 1;
    for (const double sx : {1.0, -1.0}) {
        const Eigen::Matrix3d turn = sx > 0 ? Eigen::Matrix3d::Identity() : quarterTurnY(2);
        Pose flangePose;
        flangePose.rotation = turn;
        const int fl = b.addPart(sx > 0 ? "flange.right" : "flange.left", flangeMesh, flangePose, palette::slate);
        Pose pipePose;
        pipePose.rotation = turn * quarterTurnZ(-1);
        pipePose.translation = turn * Eigen::Vector3d(half + flangeT, boreY, 0);
        const int pipe = b.addPart(sx > 0 ? "pipe.right" : "pipe.left", pipeMesh, pipePose, palette::copper);
        b.addContact(bodyPart, fl);
        b.addContact(fl, pipe);
        for (const double y : screwYs)
            for (const double sz : {-c, c}) {
                Pose washerPose;
                washerPose.rotation = turn * quarterTurnZ(-1);
                washerPose.translation = turn * Eigen::Vector3d(half + flangeT, y, sz);
                Pose screwPose = washerPose;
                screwPose.translation = turn * Eigen::Vector3d(half + flangeT + 0.002, y, sz);
                const int w =
                    b.addPart(numbered("washer.flange", screwNumber), screwWasherMesh, washerPose, palette::steel);
                const int s =
                    b.addPart(numbered("screw.flange", screwNumber), screwMesh, screwPose, palette::darkSteel);
                b.addContact(fl, w);
                b.addContact(w, s);
                b.addContact(s, fl);
                b.addContact(s, bodyPart);
                facts.recurringGroups.push_back({w, s});
                ++screwNumber;
            }
    }
    const int stem = b.addPart("stem", stemMesh, Pose{}, palette::steel);
    const int gland = b.addPart("gland nut", glandMesh, translation({0, top + 0.01, 0}), palette::brass);
    const int wheel = b.addPart("handwheel", wheelMesh, Pose{}, palette::red);
    const int wheelNut = b.addPart("wheel nut", wheelNutMesh, translation({0, 0.133, 0}), palette::brass);
    b.addContact(stem, bodyPart);
    b.addContact(stem, bonnetPart);
    b.addContact(stem, gland);
    b.addContact(gland, bonnetPart);
    b.addContact(stem, wheel);
    b.addContact(stem, wheelNut);
    b.addContact(wheel, wheelNut);
    facts.basePart = bodyPart;
    return b.finish();
}

}  // namespace unbolt::examples
