// tower — the paper's Leaning Tower case: a tower of `levels` storeys around `bays` bays, leaning
// `tilt` degrees about a horizontal axis (so no part is world-axis aligned). Per bay and storey:
// a floor segment (annular sector), a column (moulded base, tapering shaft, square capital), an
// arch of two springers and a keystone spanning to the next column, four courses of cella wall
// blocks in running bond, and on every floor above the ground a lamp: a flat bracket frame lying
// on the floor edge with a ring frame hung through it (the two are interlocked). A roof ring of
// floor segments closes the top; everything stands on a round ground slab.
//
// Parts: 1 + bays * (13 * levels + 1); levels = 10, bays = 32 gives exactly 4,193 parts and
// about 0.50 M triangles (tested to lie in 450k..550k).
// Facts: contacts by construction; basePart = ground; interlockingPairs = every (bracket, ring);
// recurringGroups = each column (base, shaft, capital), each arch (springer, keystone, springer)
// and each lamp (bracket, ring).
#include "assembly_builder.h"

#include <cmath>

namespace unbolt::examples {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Eigen::Vector2d> sector(double rIn, double rOut, double halfAngle, double offset, int pieces)
{
    std::vector<Eigen::Vector2d> outline;
    for (int i = 0; i <= pieces; ++i) {
        const double a = offset - halfAngle + 2 * halfAngle * i / pieces;
        outline.emplace_back(rOut * std::cos(a), rOut * std::sin(a));
    }
    for (int i = pieces; i >= 0; --i) {
        const double a = offset - halfAngle + 2 * halfAngle * i / pieces;
        outline.emplace_back(rIn * std::cos(a), rIn * std::sin(a));
    }
    return outline;
}

// A horizontal annular sector (y from 0 to height) centred on +x.
Mesh flatSector(double rIn, double rOut, double halfAngle, int pieces, double height, std::string name)
{
    Pose upright;
    upright.rotation = quarterTurnX(-1);  // extrusion z -> y
    Mesh m = transformed(extrudePolygon(sector(rIn, rOut, halfAngle, 0, pieces), 0, height), upright);
    m.name = std::move(name);
    return m;
}

Pose pose(const Eigen::Matrix3d& r, const Eigen::Vector3d& t)
{
    Pose p;
    p.rotation = r;
    p.translation = t;
    return p;
}

}  // namespace

Assembly buildTower(const ResolvedParameters& p)
{
    const int levels = p.integer("levels");
    const int bays = p.integer("bays");
    const double tilt = p.value("tilt") * kPi / 180;
    AssemblyBuilder b("tower");

    const double halfBay = kPi / bays;
    const double columnRadius = std::max(0.686 / std::sin(halfBay), 3.5);
    const double chord = 2 * columnRadius * std::sin(halfBay);
    const double chordDistance = columnRadius * std::cos(halfBay);
    const double outerRadius = columnRadius + 0.5;
    const double wallOut = columnRadius - 1.0, wallIn = wallOut - 0.8;
    const double floorT = 0.3;
    const double baseH = 0.25, shaftH = 2.8, capitalH = 0.3;
    const double capitalHalf = 0.45 * std::cos(kPi / 4);  // square capital top half-size
    const double archT = 0.5;
    const double footEnd = chord / 2 - ((archT / 2) * std::tan(halfBay) + 0.05);
    const double intrados = chord / 2 - 0.8 * capitalHalf;
    const double archH = intrados + 0.35;
    const double colonnadeH = baseH + shaftH + capitalH;
    const double storeyH = floorT + colonnadeH + archH;
    const int arcPieces = 4;

    // --- meshes --------------------------------------------------------------------------
    const int groundMesh = b.addMesh(cylinderY(outerRadius + 0.4, -0.5, 0, 4 * bays, 0, "ground slab"));
    const int floorMesh = b.addMesh(flatSector(wallIn, outerRadius, halfBay, arcPieces, floorT, "floor segment"));
    const double courseH = (colonnadeH + archH) / 4;
    const int blockMesh = b.addMesh(flatSector(wallIn, wallOut, halfBay, arcPieces, courseH, "wall block"));
    const int baseMesh = b.addMesh(lathe({{0, 0},
                                          {0.30, 0},
                                          {0.30, 0.06},
                                          {0.28, 0.08},
                                          {0.26, 0.10},
                                          {0.26, 0.15},
                                          {0.24, 0.17},
                                          {0.22, 0.21},
                                          {0.22, baseH},
                                          {0, baseH}},
                                         32, kRoundPhase, false, "column base"));
    std::vector<Eigen::Vector2d> shaftProfile{{0, 0}};
    for (int i = 0; i <= 8; ++i) {
        const double t = double(i) / 8;
        // Entasis: a slight swelling a third of the way up, tapering to 0.16 m at the top.
        shaftProfile.emplace_back(0.18 - 0.02 * t * t + 0.006 * std::sin(kPi * t), shaftH * t);
    }
    shaftProfile.emplace_back(0, shaftH);
    const int shaftMesh = b.addMesh(lathe(shaftProfile, 32, kRoundPhase, false, "column shaft"));
    const int capitalMesh = b.addMesh(
        lathe({{0, 0}, {0.25, 0}, {0.45, 0.2}, {0.45, capitalH}, {0, capitalH}}, 4, kRoundPhase, false, "capital"));
    // Arch stones in the (u = along the chord, v = up) plane, extruded across the wall thickness.
    const double gamma = 10.0 * kPi / 180;
    const double split = kPi / 2 + gamma;
    std::vector<Eigen::Vector2d> springer{{-footEnd, 0}, {-intrados, 0}};
    const int springerPieces = 10;
    for (int i = 1; i <= springerPieces; ++i) {
        const double a = i == springerPieces ? split : kPi + (split - kPi) * i / springerPieces;
        springer.emplace_back(intrados * std::cos(a), intrados * std::sin(a));
    }
    springer.emplace_back(-archH * std::tan(gamma), archH);
    springer.emplace_back(-footEnd, archH);
    std::vector<Eigen::Vector2d> keystone;
    const int keyPieces = 3;
    for (int i = 0; i <= keyPieces; ++i) {
        const double a = i == 0 ? split : i == keyPieces ? kPi - split : split + (kPi - 2 * split) * i / keyPieces;
        keystone.emplace_back(intrados * std::cos(a), intrados * std::sin(a));
    }
    keystone.emplace_back(archH * std::tan(gamma), archH);
    keystone.emplace_back(-archH * std::tan(gamma), archH);
    // Local x -> world -z, local z -> world x: the stone's plane faces the tower axis.
    const Pose stoneFrame = pose(quarterTurnY(1), Eigen::Vector3d::Zero());
    Mesh springerShape = transformed(extrudePolygon(springer, -archT / 2, archT / 2), stoneFrame);
    springerShape.name = "arch springer";
    Mesh keystoneShape = transformed(extrudePolygon(keystone, -archT / 2, archT / 2), stoneFrame);
    keystoneShape.name = "arch keystone";
    const int springerMesh = b.addMesh(std::move(springerShape));
    const int keystoneMesh = b.addMesh(std::move(keystoneShape));
    // Lamp: bracket frame lying flat (0.6 x 0.2 m, 0.04 m bars), ring frame hung through it.
    const double bar = 0.04;
    Mesh bracketShape =
        transformed(extrudeAnnulus(rectangleLoop({-0.3, -0.1}, {0.3, 0.1}, 1),
                                   rectangleLoop({-0.3 + bar, -0.1 + bar}, {0.3 - bar, 0.1 - bar}, 1), 0, bar),
                    pose(quarterTurnX(-1), Eigen::Vector3d::Zero()));
    bracketShape.name = "lamp bracket";
    const int bracketMesh = b.addMesh(std::move(bracketShape));
    const int ringMesh = b.addMesh(extrudeAnnulus(
        rectangleLoop({-0.15, -0.15}, {0.15, 0.15}, 1),
        rectangleLoop({-0.15 + bar, -0.15 + bar}, {0.15 - bar, 0.15 - bar}, 1), -bar / 2, bar / 2, "lamp ring"));

    // --- parts ---------------------------------------------------------------------------
    const Pose lean = rotationAbout(Eigen::Vector3d(std::cos(0.35), 0, std::sin(0.35)), tilt);
    const auto place = [&](const Pose& local) { return local.then(lean); };
    // Bay frame j: +x along the bisector of bay j, rotated about the tower axis.
    const auto bayTurn = [&](double angle) { return rotationAbout(Eigen::Vector3d::UnitY(), -angle).rotation; };
    Facts& facts = b.facts();
    const int ground = b.addPart("ground", groundMesh, place(Pose{}), palette::slate);
    facts.basePart = ground;

    std::vector<std::vector<int>> floors(std::size_t(levels + 1), std::vector<int>(std::size_t(bays)));
    for (int k = 0; k <= levels; ++k)
        for (int j = 0; j < bays; ++j) {
            const Eigen::Matrix3d r = bayTurn(2 * halfBay * j + halfBay);
            floors[std::size_t(k)][std::size_t(j)] =
                b.addPart((k == levels ? "roof." : "floor.L" + std::to_string(k) + ".") + std::to_string(j), floorMesh,
                          place(pose(r, {0, k * storeyH, 0})), k == levels ? palette::terracotta : palette::sand,
                          k == levels ? "roof" : "level." + std::to_string(k));
            if (k == 0)
                b.addContact(ground, floors[0][std::size_t(j)]);
            if (j > 0)
                b.addContact(floors[std::size_t(k)][std::size_t(j - 1)], floors[std::size_t(k)][std::size_t(j)]);
        }
    for (int k = 0; k <= levels; ++k)
        b.addContact(floors[std::size_t(k)][0], floors[std::size_t(k)][std::size_t(bays - 1)]);

    const auto wrap = [&](int j) { return std::size_t(((j % bays) + bays) % bays); };
    for (int k = 0; k < levels; ++k) {
        const double y0 = k * storeyH + floorT;
        const std::string level = "level." + std::to_string(k);
        const std::string tag = ".L" + std::to_string(k) + ".";
        const auto& floorHere = floors[std::size_t(k)];
        const auto& floorAbove = floors[std::size_t(k + 1)];
        std::vector<int> capitals(static_cast<std::size_t>(bays));
        for (int j = 0; j < bays; ++j) {
            const Eigen::Matrix3d r = bayTurn(2 * halfBay * j);
            const Eigen::Vector3d at = r * Eigen::Vector3d(columnRadius, 0, 0);
            const int base = b.addPart("column.base" + tag + std::to_string(j), baseMesh,
                                       place(pose(r, at + Eigen::Vector3d(0, y0, 0))), palette::marble, level);
            const int shaft = b.addPart("column.shaft" + tag + std::to_string(j), shaftMesh,
                                        place(pose(r, at + Eigen::Vector3d(0, y0 + baseH, 0))), palette::marble, level);
            const int capital =
                b.addPart("column.capital" + tag + std::to_string(j), capitalMesh,
                          place(pose(r, at + Eigen::Vector3d(0, y0 + baseH + shaftH, 0))), palette::marble, level);
            capitals[std::size_t(j)] = capital;
            b.addContact(base, floorHere[wrap(j - 1)]);
            b.addContact(base, floorHere[wrap(j)]);
            b.addContact(base, shaft);
            b.addContact(shaft, capital);
            facts.recurringGroups.push_back({base, shaft, capital});
        }
        for (int j = 0; j < bays; ++j) {
            const Eigen::Matrix3d r = bayTurn(2 * halfBay * j + halfBay);
            const Eigen::Vector3d centre =
                r * Eigen::Vector3d(chordDistance, 0, 0) + Eigen::Vector3d(0, y0 + colonnadeH, 0);
            // Springer 1 lies toward column j + 1 (local -z maps to it after the turn); springer 2
            // is the same stone turned half a turn about the arch's vertical axis.
            const int s1 = b.addPart("arch.springer" + tag + std::to_string(j) + ".a", springerMesh,
                                     place(pose(r, centre)), palette::sand, level);
            const int key = b.addPart("arch.keystone" + tag + std::to_string(j), keystoneMesh, place(pose(r, centre)),
                                      palette::terracotta, level);
            const int s2 = b.addPart("arch.springer" + tag + std::to_string(j) + ".b", springerMesh,
                                     place(pose(r * quarterTurnY(2), centre)), palette::sand, level);
            facts.recurringGroups.push_back({s1, key, s2});
            b.addContact(s1, key);
            b.addContact(s2, key);
            for (const int stone : {s1, key, s2})
                b.addContact(stone, floorAbove[std::size_t(j)]);
            // Local u < 0 is world -z in the bay frame: the side of column j + 1? Decide by position.
            const Eigen::Vector3d s1Foot = r * quarterTurnY(1) * Eigen::Vector3d(-(footEnd + intrados) / 2, 0, 0);
            const Eigen::Vector3d towardNext = bayTurn(2 * halfBay * (j + 1)) * Eigen::Vector3d::UnitX();
            const bool s1Next = s1Foot.dot(towardNext) > 0;
            b.addContact(s1, capitals[s1Next ? wrap(j + 1) : wrap(j)]);
            b.addContact(s2, capitals[s1Next ? wrap(j) : wrap(j + 1)]);
        }
        // Cella wall: four courses; odd courses shifted half a bay.
        std::vector<int> below;
        for (int c = 0; c < 4; ++c) {
            std::vector<int> course(static_cast<std::size_t>(bays));
            for (int j = 0; j < bays; ++j) {
                const double angle = 2 * halfBay * j + halfBay + (c % 2 ? halfBay : 0);
                course[std::size_t(j)] = b.addPart("wall" + tag + "c" + std::to_string(c) + "." + std::to_string(j),
                                                   blockMesh, place(pose(bayTurn(angle), {0, y0 + c * courseH, 0})),
                                                   c % 2 ? palette::sand : palette::marble, level);
            }
            for (int j = 0; j < bays; ++j) {
                b.addContact(course[std::size_t(j)], course[wrap(j + 1)]);
                if (c == 0) {
                    // Aligned with the floor segments: the neighbours touch along the joint line.
                    b.addContact(course[std::size_t(j)], floorHere[std::size_t(j)]);
                    b.addContact(course[std::size_t(j)], floorHere[wrap(j - 1)]);
                    b.addContact(course[std::size_t(j)], floorHere[wrap(j + 1)]);
                } else if (c % 2 == 1) {  // odd block j spans bays j and j + 1 of the course below
                    b.addContact(course[std::size_t(j)], below[std::size_t(j)]);
                    b.addContact(course[std::size_t(j)], below[wrap(j + 1)]);
                } else {
                    b.addContact(course[std::size_t(j)], below[std::size_t(j)]);
                    b.addContact(course[std::size_t(j)], below[wrap(j - 1)]);
                }
                if (c == 3) {
                    b.addContact(course[std::size_t(j)], floorAbove[std::size_t(j)]);
                    b.addContact(course[std::size_t(j)], floorAbove[wrap(j + 1)]);
                }
            }
            below = course;
        }
    }
    // Lamps on every floor above the ground.
    for (int k = 1; k <= levels; ++k)
        for (int j = 0; j < bays; ++j) {
            const Eigen::Matrix3d r = bayTurn(2 * halfBay * j + halfBay);
            const double top = k * storeyH + floorT;
            const std::string tag = ".L" + std::to_string(k) + "." + std::to_string(j);
            const int bracket =
                b.addPart("lamp.bracket" + tag, bracketMesh, place(pose(r, r * Eigen::Vector3d(outerRadius, top, 0))),
                          palette::darkSteel, "lamps");
            const int ring = b.addPart("lamp.ring" + tag, ringMesh,
                                       place(pose(r, r * Eigen::Vector3d(outerRadius + 0.25, top + 2 * bar - 0.15, 0))),
                                       palette::brass, "lamps");
            b.addContact(bracket, floors[std::size_t(k)][std::size_t(j)]);
            b.addContact(bracket, ring);
            facts.interlockingPairs.push_back({std::min(bracket, ring), std::max(bracket, ring)});
            facts.recurringGroups.push_back({bracket, ring});
        }
    return b.finish();
}

}  // namespace unbolt::examples
