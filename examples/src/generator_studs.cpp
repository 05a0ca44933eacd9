// studs — interlocking LEGO-like 2x4 bricks in a tower: `layers` layers of `columns` x `rows`
// bricks in running bond (odd layers shifted by two studs along x) on a studded base plate.
// Each brick is a GridSolid block with eight blind round sockets in its underside plus eight stud
// shells standing on its top face (shells touch face to face, never share vertices). A socket has
// the stud's radius and polygon, so a stud fills it exactly: a stud-locked brick can only come
// out upward. Bricks are inset 0.15 mm from their 8 mm pitch cell, so bricks side by side do not
// touch.
//
// Facts: contacts (base plate with layer 0; each brick with the one or two bricks above and
// below whose footprints overlap); basePart = base plate; recurringGroups = {brick (L, c, r),
// brick (L + 1, c, r)} for every even L (same mesh, same relative translation).
#include "assembly_builder.h"

#include "unbolt/examples/grid_solid.h"

namespace unbolt::examples {
namespace {

constexpr double kPitch = 0.008;
constexpr double kBrickHeight = 0.0096;
constexpr double kStudRadius = 0.0024;
constexpr double kStudHeight = 0.0017;
constexpr double kInset = 0.00015;
constexpr double kSocketHalfWidth = 0.0032;
constexpr int kStudSegments = 12;

// A block [x0, x1] x [0, height] x [z0, z1] with sockets (if socketDepth > 0) under each stud
// centre and studs on top.
Mesh studdedBlock(double x0, double x1, double z0, double z1, double height, const std::vector<double>& studX,
                  const std::vector<double>& studZ, double socketDepth, const std::string& name)
{
    std::vector<double> xs{x0, x1}, zs{z0, z1}, ys{0, height};
    if (socketDepth > 0) {
        ys.push_back(socketDepth);
        for (const double x : studX) {
            xs.push_back(x - kSocketHalfWidth);
            xs.push_back(x + kSocketHalfWidth);
        }
        for (const double z : studZ) {
            zs.push_back(z - kSocketHalfWidth);
            zs.push_back(z + kSocketHalfWidth);
        }
    }
    GridSolid solid(xs, ys, zs, kStudSegments);
    solid.fill({x0, 0, z0}, {x1, height, z1});
    std::vector<Mesh> shells;
    for (const double x : studX)
        for (const double z : studZ) {
            if (socketDepth > 0)
                solid.drill({x - 1e-9, 0, z - 1e-9}, {x + 1e-9, socketDepth, z + 1e-9}, 1, kStudRadius);
            shells.push_back(transformed(cylinderY(kStudRadius, height, height + kStudHeight, kStudSegments),
                                         translation({x, 0, z})));
        }
    shells.insert(shells.begin(), solid.build(name));
    return merged(shells, name);
}

}  // namespace

Assembly buildStuds(const ResolvedParameters& p)
{
    const int columns = p.integer("columns");
    const int rows = p.integer("rows");
    const int layers = p.integer("layers");
    AssemblyBuilder b("studs");

    const int brickMesh =
        b.addMesh(studdedBlock(-2 * kPitch + kInset, 2 * kPitch - kInset, -kPitch + kInset, kPitch - kInset,
                               kBrickHeight, {-1.5 * kPitch, -0.5 * kPitch, 0.5 * kPitch, 1.5 * kPitch},
                               {-0.5 * kPitch, 0.5 * kPitch}, kStudHeight, "brick 2x4"));
    std::vector<double> plateX, plateZ;
    for (int i = 0; i < 4 * columns; ++i)
        plateX.push_back((i + 0.5) * kPitch);
    for (int i = 0; i < 2 * rows; ++i)
        plateZ.push_back((i + 0.5) * kPitch);
    const double plateThickness = 0.0032;
    const int plateMesh = b.addMesh(studdedBlock(-kPitch, (4 * columns + 1) * kPitch, -kPitch, (2 * rows + 1) * kPitch,
                                                 plateThickness, plateX, plateZ, 0, "base plate"));
    const int plate = b.addPart("base plate", plateMesh, translation({0, -plateThickness, 0}), palette::green);

    const Colour colours[4] = {palette::red, palette::yellow, palette::blue, palette::marble};
    std::vector<int> ids(std::size_t(layers * columns * rows));
    const auto at = [&](int l, int c, int r) -> int& { return ids[std::size_t((l * rows + r) * columns + c)]; };
    for (int l = 0; l < layers; ++l)
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < columns; ++c) {
                const double x = (4 * c + 2 + (l % 2 ? 2 : 0)) * kPitch;
                const double z = (2 * r + 1) * kPitch;
                at(l, c, r) = b.addPart(
                    "brick.L" + std::to_string(l) + ".c" + std::to_string(c) + ".r" + std::to_string(r), brickMesh,
                    translation({x, l * kBrickHeight, z}), colours[(l + c + r) % 4], "layer." + std::to_string(l));
            }
    Facts& facts = b.facts();
    for (int l = 0; l < layers; ++l)
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < columns; ++c) {
                if (l == 0)
                    b.addContact(plate, at(l, c, r));
                if (l + 1 >= layers)
                    continue;
                // The brick above overlaps this one and its neighbour on the shifted side.
                const int other = l % 2 == 0 ? c - 1 : c + 1;
                b.addContact(at(l, c, r), at(l + 1, c, r));
                if (other >= 0 && other < columns)
                    b.addContact(at(l, c, r), at(l + 1, other, r));
                if (l % 2 == 0)
                    facts.recurringGroups.push_back({at(l, c, r), at(l + 1, c, r)});
            }
    facts.basePart = plate;
    return b.finish();
}

}  // namespace unbolt::examples
