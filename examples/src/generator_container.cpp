// container — Figure 2 of the paper: a box made of a bottom plate, two side walls, two end
// walls and a lid, with a block inside that touches the left wall and the bottom.
//
// Facts: contacts (walls on the bottom, walls against each other, lid on the walls, the block on
// the bottom and against the left wall); basePart = bottom; locallyFreeGloballyBlocked = the
// block along +Y, blocked by the lid only (its contacts, bottom and left wall, do not oppose +Y).
// Meshes are instanced: bottom and lid share one plate, the end walls are the side wall turned a
// quarter turn about y.
#include "assembly_builder.h"

namespace unbolt::examples {

Assembly buildContainer(const ResolvedParameters& p)
{
    const double f = p.value("size") / 0.5;
    AssemblyBuilder b("container");
    const double halfX = 0.25 * f, halfZ = 0.20 * f, wall = 0.05 * f, plate = 0.05 * f, wallHeight = 0.30 * f;

    const int plateMesh = b.addMesh(box({-halfX, 0, -halfZ}, {halfX, plate, halfZ}, "plate"));
    // Side wall spans the full depth; an end wall is it turned 90 degrees, fitting between the sides.
    const int sideMesh = b.addMesh(box({-wall / 2, 0, -halfZ}, {wall / 2, wallHeight, halfZ}, "side wall"));
    const int endMesh =
        b.addMesh(box({-(halfX - wall), 0, -wall / 2}, {halfX - wall, wallHeight, wall / 2}, "end wall"));
    const int blockMesh = b.addMesh(box({0, 0, 0}, {0.15 * f, 0.15 * f, 0.10 * f}, "inner block"));

    const int bottom = b.addPart("bottom", plateMesh, Pose{}, palette::wood);
    const int left = b.addPart("wall.left", sideMesh, translation({-halfX + wall / 2, plate, 0}), palette::sand);
    const int right = b.addPart("wall.right", sideMesh, translation({halfX - wall / 2, plate, 0}), palette::sand);
    const int front = b.addPart("wall.front", endMesh, translation({0, plate, halfZ - wall / 2}), palette::terracotta);
    const int back = b.addPart("wall.back", endMesh, translation({0, plate, -halfZ + wall / 2}), palette::terracotta);
    const int lid = b.addPart("lid", plateMesh, translation({0, plate + wallHeight, 0}), palette::wood);
    const int inner = b.addPart("inner block", blockMesh, translation({-halfX + wall, plate, -0.05 * f}), palette::red);

    for (const int w : {left, right, front, back}) {
        b.addContact(bottom, w);
        b.addContact(lid, w);
    }
    b.addContact(left, front);
    b.addContact(left, back);
    b.addContact(right, front);
    b.addContact(right, back);
    b.addContact(inner, bottom);
    b.addContact(inner, left);

    Facts& facts = b.facts();
    facts.basePart = bottom;
    facts.locallyFreeGloballyBlocked.push_back({inner, Eigen::Vector3d::UnitY(), {lid}});
    return b.finish();
}

}  // namespace unbolt::examples
