// Store against oracle (see agreement.h). No CGAL here: only oracle.cpp includes it.
#include "agreement.h"

#include "unbolt/gpu/mesh_preparation.h"

#include <sstream>

namespace unbolt::oracle {

std::vector<OracleSolid> placedSolids(const gpu::Scene& scene, const gpu::BlockingModel& model)
{
    std::vector<OracleSolid> solids;
    solids.reserve(scene.parts.size());
    for (const gpu::ScenePart& part : scene.parts)
        solids.emplace_back(placeMesh(model.geometries[part.geometry].mesh, part.rotation, part.translation));
    return solids;
}

std::string Agreement::summary() const
{
    std::ostringstream out;
    out << pairs << " ordered pairs, " << samples << " samples: oracle blocked " << oracleBlocked << " (" << edgeOnly
        << " by edge sweeps alone), engine blocked " << engineBlocked << ", mismatches " << mismatches;
    return out.str();
}

Agreement compareStoreWithOracle(const gpu::Scene& scene, const gpu::BlockingModel& model,
                                 std::size_t reportedMismatches)
{
    Agreement agreement;
    const gpu::CubeMapSampler& sampler = model.store.broadSampler();
    const std::vector<OracleSolid> solids = placedSolids(scene, model);
    std::ostringstream report;
    report.precision(17);
    std::size_t reported = 0;
    for (std::uint32_t a = 0; a < scene.parts.size(); ++a)
        for (std::uint32_t b = 0; b < scene.parts.size(); ++b) {
            if (a == b)
                continue;
            ++agreement.pairs;
            const gpu::SampleMask engine = model.store.broadMask(a, b);
            const std::vector<WitnessKind> kinds = blockedDirections(solids[a], solids[b], sampler.directions());
            gpu::SampleMask unfiltered;
            for (std::uint32_t s = 0; s < sampler.sampleCount(); ++s) {
                const bool oracle = kinds[s] != WitnessKind::None;
                ++agreement.samples;
                agreement.oracleBlocked += oracle ? 1 : 0;
                agreement.edgeOnly += kinds[s] == WitnessKind::EdgeEdge ? 1 : 0;
                agreement.engineBlocked += engine.test(s) ? 1 : 0;
                if (engine.test(s) == oracle)
                    continue;
                ++agreement.mismatches;
                if (reported++ >= reportedMismatches)
                    continue;
                if (unfiltered.size() == 0)
                    unfiltered = gpu::sampleBroadPair(scene, model.geometries, sampler, a, b, {false});
                const Eigen::Vector3d d = sampler.direction(s);
                report << "  moving " << a << " against " << b << ", sample " << s << ", d = (" << d.x() << ", "
                       << d.y() << ", " << d.z() << "): engine " << (engine.test(s) ? "blocked" : "free")
                       << " (unfiltered primitives: " << (unfiltered.test(s) ? "blocked" : "free") << "), oracle "
                       << (oracle ? "blocked" : "free")
                       << "; cases: " << describe(movingVertexRays(solids[a], solids[b], d)) << "; "
                       << describe(staticVertexRays(solids[a], solids[b], d)) << "; "
                       << describe(edgeSweeps(solids[a], solids[b], d)) << "\n";
            }
        }
    agreement.report = report.str();
    return agreement;
}

gpu::Scene sceneFromAssembly(const examples::Assembly& assembly)
{
    gpu::Scene scene;
    for (const examples::Mesh& mesh : assembly.meshes) {
        gpu::TriangleMesh input;
        input.vertices = mesh.vertices;
        input.triangles.assign(mesh.triangles.begin(), mesh.triangles.end());
        scene.geometries.push_back(gpu::prepareMesh(input).mesh);
    }
    for (const examples::Part& part : assembly.parts)
        scene.parts.push_back({std::uint32_t(part.mesh), part.rotation, part.translation});
    return scene;
}

}  // namespace unbolt::oracle
