// Convolution primitives and the conservative filter (see cspace_primitives.h).
#include "unbolt/gpu/cspace_primitives.h"

#include <Eigen/Geometry>

namespace unbolt::gpu {
namespace {

// True when no edge (v, w) at vertex v descends against `normal`: v is extreme along −normal.
bool extremeAgainst(const PreparedGeometry& g, const std::vector<Eigen::Vector3d>& vertices, std::uint32_t v,
                    const Eigen::Vector3d& normal, double tolerance)
{
    if (g.irregularVertex[v])
        return true;  // open or non-manifold: keep every pair that touches it
    for (std::uint32_t w : g.neighbours[v]) {
        const Eigen::Vector3d edge = vertices[w] - vertices[v];
        if (edge.dot(normal) < -tolerance * edge.norm())
            return false;
    }
    return true;
}

}  // namespace

EntryPrimitives generatePrimitives(const PreparedGeometry& a, const PreparedGeometry& b, const Eigen::Matrix3d& k,
                                   const PrimitiveOptions& options)
{
    EntryPrimitives out;
    const double tol = options.tolerance;
    // B in A's frame: vertices, face normals and in-face edge directions rotated by K.
    std::vector<Eigen::Vector3d> bVertices(b.mesh.vertices.size());
    for (std::size_t i = 0; i < bVertices.size(); ++i)
        bVertices[i] = k * b.mesh.vertices[i];
    const std::vector<Eigen::Vector3d>& aVertices = a.mesh.vertices;

    // FV: facet f of B shifted by −v; kept when v is extreme in A against n_f.
    for (std::size_t f = 0; f < b.mesh.triangles.size(); ++f) {
        const Triangle& tri = b.mesh.triangles[f];
        const Eigen::Vector3d normal = k * b.faceNormals[f];
        for (std::uint32_t v = 0; v < aVertices.size(); ++v) {
            ++out.candidates.faceVertex;
            if (options.filter && !extremeAgainst(a, aVertices, v, normal, tol))
                continue;
            CSpacePrimitive p;
            p.kind = PrimitiveKind::FaceVertex;
            for (int c = 0; c < 3; ++c)
                p.corners[std::size_t(c)] = bVertices[tri[std::size_t(c)]] - aVertices[v];
            p.corners[3] = p.corners[2];
            p.normal = normal;
            out.primitives.push_back(p);
            ++out.kept.faceVertex;
        }
    }

    // VF: vertex w of B minus facet f of A; kept when w is extreme in B against n^A_f.
    for (std::size_t f = 0; f < a.mesh.triangles.size(); ++f) {
        const Triangle& tri = a.mesh.triangles[f];
        const Eigen::Vector3d& normal = a.faceNormals[f];
        for (std::uint32_t w = 0; w < bVertices.size(); ++w) {
            ++out.candidates.vertexFace;
            if (options.filter && !extremeAgainst(b, bVertices, w, normal, tol))
                continue;
            CSpacePrimitive p;
            p.kind = PrimitiveKind::VertexFace;
            // −A reverses the facet's orientation.
            p.corners[0] = bVertices[w] - aVertices[tri[0]];
            p.corners[1] = bVertices[w] - aVertices[tri[2]];
            p.corners[2] = bVertices[w] - aVertices[tri[1]];
            p.corners[3] = p.corners[2];
            p.normal = -normal;
            out.primitives.push_back(p);
            ++out.kept.vertexFace;
        }
    }

    // EE: edge e of B minus edge e' of A, a parallelogram; kept when B's in-face directions lie
    // on one side of m = e × e' and A's on the other (zero counts as either side).
    std::vector<std::array<Eigen::Vector3d, 2>> bInFace(b.edges.size());
    for (std::size_t e = 0; e < b.edges.size(); ++e)
        bInFace[e] = {k * b.edges[e].inFace[0], k * b.edges[e].inFace[1]};
    for (std::size_t eb = 0; eb < b.edges.size(); ++eb) {
        const EdgeFeature& edgeB = b.edges[eb];
        const Eigen::Vector3d p0 = bVertices[edgeB.v0], p1 = bVertices[edgeB.v1];
        const Eigen::Vector3d dirB = p1 - p0;
        for (std::size_t ea = 0; ea < a.edges.size(); ++ea) {
            const EdgeFeature& edgeA = a.edges[ea];
            const Eigen::Vector3d q0 = aVertices[edgeA.v0], q1 = aVertices[edgeA.v1];
            const Eigen::Vector3d dirA = q1 - q0;
            const Eigen::Vector3d m = dirB.cross(dirA);
            const double mNorm = m.norm();
            if (!(mNorm > 1e-12 * dirB.norm() * dirA.norm()))
                continue;  // parallel edges: degenerate
            ++out.candidates.edgeEdge;
            bool positive = true, negative = true;  // σ = +1: B's on the + side, A's on the − side
            if (options.filter) {
                if ((edgeB.reflex && !edgeB.irregular) || (edgeA.reflex && !edgeA.irregular))
                    continue;
                const Eigen::Vector3d unit = m / mNorm;
                if (!edgeB.irregular)
                    for (const Eigen::Vector3d& t : bInFace[eb]) {
                        const double s = t.dot(unit);
                        positive = positive && s >= -tol;
                        negative = negative && s <= tol;
                    }
                if (!edgeA.irregular)
                    for (const Eigen::Vector3d& t : edgeA.inFace) {
                        const double s = t.dot(unit);
                        positive = positive && s <= tol;
                        negative = negative && s >= -tol;
                    }
                if (!positive && !negative)
                    continue;
            }
            CSpacePrimitive p;
            p.kind = PrimitiveKind::EdgeEdge;
            p.corners = {p0 - q0, p1 - q0, p1 - q1, p0 - q1};
            // Outward normal −σ·m; both sides possible (or unfiltered): two-sided.
            p.twoSided = positive == negative;
            p.normal = (positive ? -1.0 : 1.0) * m / mNorm;
            out.primitives.push_back(p);
            ++out.kept.edgeEdge;
        }
    }
    return out;
}

}  // namespace unbolt::gpu
