// interlock — a chain of rectangular links, each a frame of four box bars (one shell, an extruded
// annulus between two rectangles). Link i lies in the xy plane when i is even and in the xz plane
// when odd; each link's end bar passes through the next link's opening and rests against its end
// bar (a bar-by-bar square contact), so consecutive links are topologically linked: no
// translation (no motion at all) separates them, although they never overlap.
//
// Facts: contacts = interlockingPairs = consecutive links; basePart = link 0; recurringGroups =
// consecutive pairs (i, i+1) for even i (same mesh, same relative transform).
#include "assembly_builder.h"

namespace unbolt::examples {

Assembly buildInterlock(const ResolvedParameters& p)
{
    const int links = p.integer("links");
    // Link: outer 0.10 x 0.05 m, bar 0.01 m square; consecutive centres 0.08 m apart (= L - 2 bar),
    // which puts each end bar against the inner face of the neighbour's end bar.
    const double length = 0.10, width = 0.05, bar = 0.01;
    const double pitch = length - 2 * bar;
    AssemblyBuilder b("interlock");
    const int linkMesh = b.addMesh(
        extrudeAnnulus(rectangleLoop({-length / 2, -width / 2}, {length / 2, width / 2}, 1),
                       rectangleLoop({-length / 2 + bar, -width / 2 + bar}, {length / 2 - bar, width / 2 - bar}, 1),
                       -bar / 2, bar / 2, "chain link"));
    std::vector<int> ids;
    for (int i = 0; i < links; ++i) {
        Pose pose;
        if (i % 2 == 1)
            pose.rotation = quarterTurnX(1);  // into the xz plane
        pose.translation = {pitch * i, 0, 0};
        ids.push_back(b.addPart(numbered("link", i + 1), linkMesh, pose, i % 2 ? palette::brass : palette::steel));
    }
    Facts& facts = b.facts();
    for (int i = 0; i + 1 < links; ++i) {
        b.addContact(ids[std::size_t(i)], ids[std::size_t(i + 1)]);
        facts.interlockingPairs.push_back({ids[std::size_t(i)], ids[std::size_t(i + 1)]});
        if (i % 2 == 0)
            facts.recurringGroups.push_back({ids[std::size_t(i)], ids[std::size_t(i + 1)]});
    }
    if (facts.recurringGroups.size() < 2)
        facts.recurringGroups.clear();
    facts.basePart = ids[0];
    return b.finish();
}

}  // namespace unbolt::examples
