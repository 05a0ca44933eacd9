// engine — a twin-bank engine of `cylinders` cylinders per bank (default 10: 495 parts, about
// half a million triangles). The block is a GridSolid with a crankcase cavity open to the oil
// pan, two rows of bores, end-wall bearing holes and blind tapped holes; pistons with three rings
// in each bore; a crankshaft through the bearing holes with a gear and a pulley at the front and a
// flywheel with a toothed ring gear at the back; per bank a head (through holes for the head bolts,
// side holes for spark plugs, tapped holes for the cover) and a hollow valve cover over a
// valvetrain of springs, stems, retainers, keepers and rocker bridges; screws and washers
// everywhere. The second bank is the first turned half a turn about the block's vertical axis.
//
// Facts: contacts by construction; basePart = block; recurringGroups = every cylinder's set
// (piston, rings, plug, valvetrain) and every screw with its washer.
#include "assembly_builder.h"
#include "fasteners.h"

#include "unbolt/examples/grid_solid.h"

#include <cmath>

namespace unbolt::examples {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Eigen::Vector2d> gearOutline(int teeth, double root, double tip, double phase)
{
    std::vector<Eigen::Vector2d> outline;
    const double pitch = 2 * kPi / teeth;
    for (int t = 0; t < teeth; ++t) {
        const double c = phase + pitch * (t + 0.5);
        for (const auto& [r, a] :
             {std::pair{root, -0.32}, std::pair{tip, -0.16}, std::pair{tip, 0.16}, std::pair{root, 0.32}})
            outline.emplace_back(r * std::cos(c + a * pitch), r * std::sin(c + a * pitch));
    }
    return outline;
}

}  // namespace

Assembly buildEngine(const ResolvedParameters& p)
{
    const int c = p.integer("cylinders");
    AssemblyBuilder b("engine");
    const int N = 32;
    const double length = 0.04 + 0.1 * c;
    std::vector<double> boltZ, boreZ;
    for (int i = 0; i <= c; ++i)
        boltZ.push_back(0.02 + 0.1 * i);
    for (int i = 0; i < c; ++i)
        boreZ.push_back(0.07 + 0.1 * i);
    const double e = 1e-6;

    // --- block ---------------------------------------------------------------------------
    std::vector<double> xs;
    for (const double x : {0.2, 0.193, 0.177, 0.17, 0.168, 0.152, 0.14, 0.06, 0.048, 0.032, 0.03}) {
        xs.push_back(x);
        xs.push_back(-x);
    }
    std::vector<double> zs{0, length, 0.03, length - 0.03};
    for (const double z : boltZ) {
        zs.push_back(z - 0.008);
        zs.push_back(z + 0.008);
    }
    for (const double z : boreZ) {
        zs.push_back(z - 0.04);
        zs.push_back(z + 0.04);
    }
    GridSolid block(xs, {0, 0.02, 0.08, 0.1, 0.26, 0.3}, zs, N);
    block.fill({-1e9, -1e9, -1e9}, {1e9, 1e9, 1e9});
    block.fill({-0.17, 0, 0.03}, {0.17, 0.1, length - 0.03}, false);
    for (const double s : {-1.0, 1.0})
        for (const double z : boreZ)
            block.drill({s * 0.1 - e, 0.1, z - e}, {s * 0.1 + e, 0.3, z + e}, 1, 0.038);
    for (const double z : boltZ)
        for (const double x : {-0.16, -0.04, 0.04, 0.16})
            block.drill({x - e, 0.26, z - e}, {x + e, 0.3, z + e}, 1, 0.005);
    for (const double z : boltZ)
        for (const double x : {-0.185, 0.185})
            block.drill({x - e, 0, z - e}, {x + e, 0.02, z + e}, 1, 0.005);
    block.drill({-e, 0.05 - e, 0}, {e, 0.05 + e, 0.03}, 2, 0.025);
    block.drill({-e, 0.05 - e, length - 0.03}, {e, 0.05 + e, length}, 2, 0.025);
    const int blockMesh = b.addMesh(block.build("engine block"));

    GridSolid pan(
        {-0.2, -0.193, -0.177, -0.17, 0.17, 0.177, 0.193, 0.2}, {-0.12, -0.11, 0},
        [&] {
            std::vector<double> z{0, length, 0.03, length - 0.03};
            for (const double bz : boltZ) {
                z.push_back(bz - 0.008);
                z.push_back(bz + 0.008);
            }
            return z;
        }(),
        N);
    pan.fill({-1e9, -1e9, -1e9}, {1e9, 1e9, 1e9});
    pan.fill({-0.17, -0.11, 0.03}, {0.17, 0, length - 0.03}, false);
    for (const double z : boltZ)
        for (const double x : {-0.185, 0.185})
            pan.drill({x - e, -1, z - e}, {x + e, 1, z + e}, 1, 0.005);
    const int panMesh = b.addMesh(pan.build("oil pan"));

    // --- head and cover of the +x bank (the other bank is the same, turned) -----------------
    std::vector<double> headZ{0, length};
    for (const double z : boltZ) {
        headZ.push_back(z - 0.008);
        headZ.push_back(z + 0.008);
    }
    for (const double z : boreZ) {
        headZ.push_back(z - 0.012);
        headZ.push_back(z + 0.012);
    }
    GridSolid head({0.01, 0.012, 0.028, 0.032, 0.048, 0.152, 0.168, 0.17, 0.172, 0.188, 0.2},
                   {0.3, 0.328, 0.352, 0.36, 0.38}, headZ, N);
    head.fill({-1e9, -1e9, -1e9}, {1e9, 1e9, 1e9});
    for (std::size_t i = 0; i < boltZ.size(); ++i) {
        const double z = boltZ[i];
        for (const double x : {0.04, 0.16})
            head.drill({x - e, 0.3, z - e}, {x + e, 0.38, z + e}, 1, 0.005);
        if (i > 0 && i + 1 < boltZ.size())
            for (const double x : {0.02, 0.18})
                head.drill({x - e, 0.36, z - e}, {x + e, 0.38, z + e}, 1, 0.004);
    }
    for (const double z : boreZ)
        head.drill({0.17, 0.34 - e, z - e}, {0.2, 0.34 + e, z + e}, 0, 0.007);
    const int headMesh = b.addMesh(head.build("cylinder head"));

    std::vector<double> coverZ{0.035, 0.05, 0.1 * c - 0.01, 0.1 * c + 0.005};
    for (std::size_t i = 1; i + 1 < boltZ.size(); ++i) {
        coverZ.push_back(boltZ[i] - 0.008);
        coverZ.push_back(boltZ[i] + 0.008);
    }
    GridSolid cover({0.01, 0.012, 0.028, 0.03, 0.17, 0.172, 0.188, 0.19}, {0.38, 0.42, 0.44}, coverZ, N);
    cover.fill({-1e9, -1e9, -1e9}, {1e9, 1e9, 1e9});
    cover.fill({0.03, 0.38, 0.05}, {0.17, 0.42, 0.1 * c - 0.01}, false);
    for (std::size_t i = 1; i + 1 < boltZ.size(); ++i)
        for (const double x : {0.02, 0.18})
            cover.drill({x - e, 0, boltZ[i] - e}, {x + e, 1, boltZ[i] + e}, 1, 0.004);
    const int coverMesh = b.addMesh(cover.build("valve cover"));

    // --- rotating parts ------------------------------------------------------------------
    std::vector<Eigen::Vector2d> crankProfile{{0, -0.06}, {0.025, -0.06}, {0.025, 0.035}};
    for (const double z : boreZ) {
        const double w0 = z - 0.03, w1 = z + 0.03;
        for (const auto& q : {Eigen::Vector2d(0.02, w0), Eigen::Vector2d(0.04, w0), Eigen::Vector2d(0.045, w0 + 0.005),
                              Eigen::Vector2d(0.045, w1 - 0.005), Eigen::Vector2d(0.04, w1), Eigen::Vector2d(0.02, w1)})
            crankProfile.push_back(q);
    }
    crankProfile.emplace_back(0.025, length - 0.035);
    crankProfile.emplace_back(0.025, length + 0.03);
    crankProfile.emplace_back(0, length + 0.03);
    const int crankMesh = b.addMesh(lathe(crankProfile, N, kRoundPhase, false, "crankshaft"));
    const int gearMesh = b.addMesh(
        extrudeAnnulus(gearOutline(40, 0.05, 0.058, 0), circleLoop({0, 0}, 0.025, 160), -0.02, -0.005, "crank gear"));
    const int pulleyMesh =
        b.addMesh(extrudeAnnulus(circleLoop({0, 0}, 0.07, N), circleLoop({0, 0}, 0.025, N), -0.05, -0.02, "pulley"));
    const int flywheelMesh = b.addMesh(extrudeAnnulus(circleLoop({0, 0}, 0.12, 96), circleLoop({0, 0}, 0.025, 96),
                                                      length + 0.005, length + 0.025, "flywheel"));
    const int ringGearMesh = b.addMesh(extrudeAnnulus(gearOutline(96, 0.13, 0.136, 0), circleLoop({0, 0}, 0.12, 384),
                                                      length + 0.005, length + 0.025, "ring gear"));

    // --- per-cylinder parts --------------------------------------------------------------
    std::vector<Eigen::Vector2d> pistonProfile{{0, 0.17}, {0.038, 0.17}};
    for (const double g : {0.235, 0.243, 0.251}) {
        pistonProfile.emplace_back(0.038, g);
        pistonProfile.emplace_back(0.034, g);
        pistonProfile.emplace_back(0.034, g + 0.003);
        pistonProfile.emplace_back(0.038, g + 0.003);
    }
    for (const auto& q : {Eigen::Vector2d(0.038, 0.27), Eigen::Vector2d(0.03, 0.27), Eigen::Vector2d(0.025, 0.267),
                          Eigen::Vector2d(0.015, 0.265), Eigen::Vector2d(0, 0.265)})
        pistonProfile.push_back(q);
    const int pistonMesh = b.addMesh(lathe(pistonProfile, N, kRoundPhase, false, "piston"));
    const int ringMesh = b.addMesh(tubeY(0.038, 0.034, 0, 0.003, N, kRoundPhase, "piston ring"));
    const int plugMesh = b.addMesh(capScrew(0.007, 0.02, 0.011, 0.04, N, 6, "spark plug"));
    const int VS = 48;  // valvetrain segments (no GridSolid holes involved)
    std::vector<Eigen::Vector2d> spring{{0.008, 0.38}, {0.012, 0.38}};
    for (int k = 0; k < 12; ++k) {
        const double y = 0.38 + 0.03 * (k + 0.5) / 12;
        spring.emplace_back(k % 2 ? 0.012 : 0.0105, y);
    }
    spring.emplace_back(0.012, 0.41);
    spring.emplace_back(0.008, 0.41);
    const int springMesh = b.addMesh(lathe(spring, VS, kRoundPhase, true, "valve spring"));
    const int stemMesh = b.addMesh(cylinderY(0.008, 0.38, 0.416, VS, kRoundPhase, "valve stem"));
    const int retainerMesh = b.addMesh(tubeY(0.014, 0.008, 0.41, 0.414, VS, kRoundPhase, "spring retainer"));
    const int keeperMesh = b.addMesh(tubeY(0.010, 0.008, 0.414, 0.416, VS, kRoundPhase, "valve keeper"));
    const int bridgeMesh = b.addMesh(box({-0.035, 0.416, -0.015}, {0.035, 0.4185, 0.015}, "rocker bridge"));
    const int headBoltMesh = b.addMesh(capScrew(0.005, 0.112, 0.0075, 0.008, N, 16, "head bolt M10"));
    const int coverBoltMesh = b.addMesh(capScrew(0.004, 0.077, 0.0065, 0.006, N, 10, "cover screw M8"));
    const int panBoltMesh = b.addMesh(capScrew(0.005, 0.134, 0.0075, 0.007, N, 16, "pan bolt M10"));
    const int washer10Mesh = b.addMesh(flatWasher(0.009, 0.005, 0.002, N, "washer M10"));
    const int washer8Mesh = b.addMesh(flatWasher(0.0075, 0.004, 0.002, N, "washer M8"));

    // --- parts ---------------------------------------------------------------------------
    Facts& facts = b.facts();
    const int blockPart = b.addPart("block", blockMesh, Pose{}, palette::blue);
    facts.basePart = blockPart;
    const int panPart = b.addPart("oil pan", panMesh, Pose{}, palette::darkSteel);
    Pose crankPose;
    crankPose.rotation = quarterTurnX(1);  // lathe axis y -> z
    crankPose.translation = {0, 0.05, 0};
    const int crank = b.addPart("crankshaft", crankMesh, crankPose, palette::steel);
    const int gear = b.addPart("crank gear", gearMesh, translation({0, 0.05, 0}), palette::brass);
    const int pulley = b.addPart("pulley", pulleyMesh, translation({0, 0.05, 0}), palette::black);
    const int flywheel = b.addPart("flywheel", flywheelMesh, translation({0, 0.05, 0}), palette::steel);
    const int ringGear = b.addPart("ring gear", ringGearMesh, translation({0, 0.05, 0}), palette::brass);
    b.addContact(blockPart, panPart);
    b.addContact(blockPart, crank);
    b.addContact(crank, gear);
    b.addContact(crank, pulley);
    b.addContact(gear, pulley);
    b.addContact(crank, flywheel);
    b.addContact(flywheel, ringGear);

    int screwNumber = 0;
    // A screw of `mesh` with its washer, seated at `seat` (washer underside) and pointing along
    // -y of `frame`; the shank enters `through` and ends in `into`.
    const auto screw = [&](const std::string& stem, int screwMesh, int washerMesh, const Pose& frame,
                           const Eigen::Vector3d& seat, int through, int into) {
        ++screwNumber;
        const int w = b.addPart(numbered("washer." + stem, screwNumber), washerMesh, translation(seat).then(frame),
                                palette::steel);
        const int s = b.addPart(numbered("screw." + stem, screwNumber), screwMesh,
                                translation(seat + Eigen::Vector3d(0, 0.002, 0)).then(frame), palette::black);
        b.addContact(through, w);
        b.addContact(w, s);
        b.addContact(s, through);
        b.addContact(s, into);
        facts.recurringGroups.push_back({w, s});
    };
    Pose flip;
    flip.rotation = quarterTurnZ(2);  // heads down
    for (const double z : boltZ)
        for (const double x : {-0.185, 0.185})
            screw("pan", panBoltMesh, washer10Mesh, flip, {-x, 0.12, z}, panPart, blockPart);

    for (int bank = 0; bank < 2; ++bank) {
        Pose bankPose;
        if (bank == 1) {
            bankPose.rotation = quarterTurnY(2);
            bankPose.translation = {0, 0, length};
        }
        const std::string side = bank == 0 ? "right" : "left";
        const int headPart = b.addPart("head." + side, headMesh, bankPose, palette::blue);
        const int coverPart = b.addPart("valve cover." + side, coverMesh, bankPose, palette::red);
        b.addContact(blockPart, headPart);
        b.addContact(headPart, coverPart);
        for (std::size_t i = 0; i < boltZ.size(); ++i) {
            for (const double x : {0.04, 0.16})
                screw("head", headBoltMesh, washer10Mesh, bankPose, {x, 0.38, boltZ[i]}, headPart, blockPart);
            if (i > 0 && i + 1 < boltZ.size())
                for (const double x : {0.02, 0.18})
                    screw("cover", coverBoltMesh, washer8Mesh, bankPose, {x, 0.44, boltZ[i]}, coverPart, headPart);
        }
        for (int i = 0; i < c; ++i) {
            const double z = boreZ[std::size_t(i)];
            const std::string tag = "." + side + "." + std::to_string(i + 1);
            std::vector<int> group;
            const auto add = [&](const std::string& name, int mesh, const Pose& local, const Colour& colour) {
                const int id = b.addPart(name + tag, mesh, local.then(bankPose), colour, "cylinder" + tag);
                group.push_back(id);
                return id;
            };
            const int piston = add("piston", pistonMesh, translation({0.1, 0, z}), palette::steel);
            b.addContact(piston, blockPart);
            for (int r = 0; r < 3; ++r) {
                const int ring = add("ring." + std::to_string(r + 1), ringMesh,
                                     translation({0.1, 0.235 + 0.008 * r, z}), palette::darkSteel);
                b.addContact(ring, piston);
                b.addContact(ring, blockPart);
            }
            Pose plugPose;
            plugPose.rotation = quarterTurnZ(-1);  // plug axis y -> +x
            plugPose.translation = {0.2, 0.34, z};
            b.addContact(add("plug", plugMesh, plugPose, palette::marble), headPart);
            std::vector<int> keepers, stems;
            for (const double dx : {-0.025, 0.025}) {
                const Eigen::Vector3d at(0.1 + dx, 0, z);
                const std::string v = dx < 0 ? ".in" : ".ex";
                const int springPart = add("spring" + v, springMesh, translation(at), palette::green);
                const int stemPart = add("stem" + v, stemMesh, translation(at), palette::steel);
                const int retainer = add("retainer" + v, retainerMesh, translation(at), palette::brass);
                const int keeper = add("keeper" + v, keeperMesh, translation(at), palette::brass);
                b.addContact(springPart, headPart);
                b.addContact(springPart, stemPart);
                b.addContact(stemPart, headPart);
                b.addContact(retainer, springPart);
                b.addContact(retainer, stemPart);
                b.addContact(keeper, retainer);
                b.addContact(keeper, stemPart);
                keepers.push_back(keeper);
                stems.push_back(stemPart);
            }
            const int bridge = add("rocker bridge", bridgeMesh, translation({0.1, 0, z}), palette::darkSteel);
            for (const int k : keepers)
                b.addContact(bridge, k);
            for (const int s : stems)
                b.addContact(bridge, s);
            facts.recurringGroups.push_back(group);
        }
    }
    return b.finish();
}

}  // namespace unbolt::examples
