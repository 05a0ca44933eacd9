// wall — a bridge situation: a ground slab, two square brick piers (two bricks per course, the
// courses turned a quarter turn in turn), a lintel over the gap resting on the inner halves of the
// pier tops, and a running-bond stack of bricks standing on the lintel only.
//
// Facts: contacts by construction; basePart = ground; floatingRemovals:
//   {lintel} -> the whole stack (it rests on the lintel alone);
//   {both top pier courses} -> lintel and stack;
//   {the middle course of both piers} -> every pier brick above it, the lintel and the stack.
// recurringGroups: the two bricks of each pier course (every course of each parity is congruent).
#include "assembly_builder.h"

namespace unbolt::examples {

Assembly buildWall(const ResolvedParameters& p)
{
    const int courses = p.integer("courses");
    const int gapBricks = p.integer("gapBricks");
    const int stackCourses = p.integer("stackCourses");
    const double length = 0.24, height = 0.07, depth = 0.12;
    const double gap = gapBricks * length;
    const double pierCentre = gap / 2 + length / 2;
    const double lintelHeight = 0.10;

    AssemblyBuilder b("wall");
    const double groundHalf = pierCentre + length;
    const int groundMesh = b.addMesh(box({-groundHalf, -0.10, -0.30}, {groundHalf, 0, 0.30}, "ground slab"));
    const int brickMesh = b.addMesh(box({-length / 2, 0, -depth / 2}, {length / 2, height, depth / 2}, "brick"));
    const double lintelHalf = gap / 2 + 0.10;
    const int lintelMesh =
        b.addMesh(box({-lintelHalf, 0, -length / 2}, {lintelHalf, lintelHeight, length / 2}, "lintel"));

    const int ground = b.addPart("ground", groundMesh, Pose{}, palette::slate);
    Facts& facts = b.facts();
    // pier[side][course] = the two bricks
    std::vector<std::vector<std::array<int, 2>>> pier(2);
    for (int side = 0; side < 2; ++side) {
        const double cx = side == 0 ? -pierCentre : pierCentre;
        for (int k = 0; k < courses; ++k) {
            std::array<int, 2> pair{};
            for (int h = 0; h < 2; ++h) {
                const double offset = h == 0 ? -depth / 2 : depth / 2;
                Pose pose;
                if (k % 2 == 0) {
                    pose.translation = {cx, k * height, offset};
                } else {
                    pose.rotation = quarterTurnY(1);
                    pose.translation = {cx + offset, k * height, 0};
                }
                pair[std::size_t(h)] = b.addPart(std::string(side == 0 ? "pier.left" : "pier.right") + ".c" +
                                                     std::to_string(k) + "." + std::to_string(h),
                                                 brickMesh, pose, (k + h) % 2 ? palette::terracotta : palette::copper,
                                                 side == 0 ? "pier.left" : "pier.right");
            }
            b.addContact(pair[0], pair[1]);
            if (k == 0) {
                b.addContact(ground, pair[0]);
                b.addContact(ground, pair[1]);
            } else {
                for (const int below : pier[std::size_t(side)].back())
                    for (const int above : pair)
                        b.addContact(below, above);
            }
            pier[std::size_t(side)].push_back(pair);
            facts.recurringGroups.push_back({pair[0], pair[1]});
        }
    }
    const int lintel = b.addPart("lintel", lintelMesh, translation({0, courses * height, 0}), palette::marble);
    for (int side = 0; side < 2; ++side) {
        const auto& top = pier[std::size_t(side)].back();
        if ((courses - 1) % 2 == 0) {
            b.addContact(lintel, top[0]);
            b.addContact(lintel, top[1]);
        } else {
            // Quarter-turned course: only the brick on the gap side lies under the lintel.
            b.addContact(lintel, top[side == 0 ? 1 : 0]);
        }
    }
    // The stack: even courses m bricks, odd courses m - 1, centred over the gap.
    const int m = gapBricks - 1;
    const double stackBase = courses * height + lintelHeight;
    std::vector<std::vector<int>> stack;
    for (int s = 0; s < stackCourses; ++s) {
        const int count = s % 2 == 0 ? m : m - 1;
        std::vector<int> row;
        for (int i = 0; i < count; ++i) {
            const double x = (i - (count - 1) / 2.0) * length;
            row.push_back(b.addPart("stack.c" + std::to_string(s) + "." + std::to_string(i), brickMesh,
                                    translation({x, stackBase + s * height, 0}),
                                    (s + i) % 2 ? palette::sand : palette::terracotta, "stack"));
            if (i > 0)
                b.addContact(row[std::size_t(i - 1)], row.back());
            if (s == 0)
                b.addContact(lintel, row.back());
            else if (s % 2 == 1) {
                b.addContact(stack.back()[std::size_t(i)], row.back());
                b.addContact(stack.back()[std::size_t(i + 1)], row.back());
            } else {
                if (i > 0)
                    b.addContact(stack.back()[std::size_t(i - 1)], row.back());
                if (i < count - 1)
                    b.addContact(stack.back()[std::size_t(i)], row.back());
            }
        }
        stack.push_back(row);
    }
    std::vector<int> stackParts;
    for (const auto& row : stack)
        stackParts.insert(stackParts.end(), row.begin(), row.end());

    facts.floatingRemovals.push_back({{lintel}, stackParts});
    const auto courseRemoval = [&](int k) {
        FloatingRemoval removal;
        for (int side = 0; side < 2; ++side)
            for (const int id : pier[std::size_t(side)][std::size_t(k)])
                removal.removed.push_back(id);
        for (int side = 0; side < 2; ++side)
            for (int above = k + 1; above < courses; ++above)
                for (const int id : pier[std::size_t(side)][std::size_t(above)])
                    removal.floating.push_back(id);
        removal.floating.push_back(lintel);
        removal.floating.insert(removal.floating.end(), stackParts.begin(), stackParts.end());
        std::sort(removal.floating.begin(), removal.floating.end());
        return removal;
    };
    facts.floatingRemovals.push_back(courseRemoval(courses - 1));
    if (courses / 2 != courses - 1)
        facts.floatingRemovals.push_back(courseRemoval(courses / 2));
    facts.basePart = ground;
    return b.finish();
}

}  // namespace unbolt::examples
