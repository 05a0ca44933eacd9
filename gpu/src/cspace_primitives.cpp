// Convolution primitives and the conservative filter (see cspace_primitives.h). The filtered path
// finds its candidate pairs through the geometries' Gauss-map indexes (gauss_map_index.h) and
// runs the very same per-pair filter as the brute-force loops on them, in the loops' order, so
// both paths return identical primitives.
#include "unbolt/gpu/cspace_primitives.h"

#include "unbolt/gpu/gauss_map_index.h"
#include "unbolt/gpu/thread_pool.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <optional>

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

enum class PairTest : std::uint8_t { Parallel, Rejected, Kept };

static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "vertices are read as arrays of doubles");

const double* doubles(const std::vector<Eigen::Vector3d>& points)
{
    return points.empty() ? nullptr : points.front().data();
}

CSpacePrimitive unpacked(const PackedPrimitive& p, PrimitiveKind kind)
{
    CSpacePrimitive out;
    out.kind = kind;
    for (std::size_t c = 0; c < 4; ++c)
        out.corners[c] = Eigen::Vector3d(p.corners[c][0], p.corners[c][1], p.corners[c][2]);
    out.normal = Eigen::Vector3d(p.normal[0], p.normal[1], p.normal[2]);
    out.twoSided = p.twoSided != 0;
    return out;
}

std::vector<std::uint32_t> edgeEnds(const PreparedGeometry& g)
{
    std::vector<std::uint32_t> ends(2 * g.edges.size());
    for (std::size_t e = 0; e < g.edges.size(); ++e) {
        ends[2 * e] = g.edges[e].v0;
        ends[2 * e + 1] = g.edges[e].v1;
    }
    return ends;
}

// B in A's frame, where the feature pairs and their primitives are formed.
void placeB(const PreparedGeometry& a, const PreparedGeometry& b, const Eigen::Matrix3d& k, EntryFeaturePairs& out)
{
    out.bVertices.resize(b.mesh.vertices.size());
    for (std::size_t i = 0; i < out.bVertices.size(); ++i)
        out.bVertices[i] = k * b.mesh.vertices[i];
    out.bNormals.resize(b.faceNormals.size());
    for (std::size_t f = 0; f < out.bNormals.size(); ++f)
        out.bNormals[f] = k * b.faceNormals[f];
    out.aEdges = edgeEnds(a);
    out.bEdges = edgeEnds(b);
}

// One entry's feature pairs: the filter of a single pair, and its primitive (primitive_assembly.h).
class PairFilter {
public:
    PairFilter(const PreparedGeometry& a, const PreparedGeometry& b, const Eigen::Matrix3d& k,
               const PrimitiveOptions& options, const EntryFeaturePairs& placed)
        : m_a(a), m_b(b), m_filter(options.filter), m_tol(options.tolerance), m_bVertices(placed.bVertices),
          m_bNormals(placed.bNormals), m_arrays(placed.arrays(a, b)), m_bInFace(b.edges.size())
    {
        for (std::size_t e = 0; e < b.edges.size(); ++e)
            m_bInFace[e] = {k * b.edges[e].inFace[0], k * b.edges[e].inFace[1]};
    }

    const Eigen::Vector3d& faceNormalB(std::size_t f) const { return m_bNormals[f]; }

    // FV: facet f of B shifted by −v; kept when v is extreme in A against n_f.
    bool keepsFaceVertex(const Eigen::Vector3d& normal, std::uint32_t v) const
    {
        return !m_filter || extremeAgainst(m_a, m_a.mesh.vertices, v, normal, m_tol);
    }
    CSpacePrimitive faceVertex(std::uint32_t f, std::uint32_t v) const
    {
        PackedPrimitive p;
        assembleFaceVertex(m_arrays, {f, v}, p);
        return unpacked(p, PrimitiveKind::FaceVertex);
    }
    // The same triangle with a normal of the caller's (a tie cover's plane).
    CSpacePrimitive faceVertex(std::uint32_t f, const Eigen::Vector3d& normal, std::uint32_t v) const
    {
        PackedPrimitive p;
        faceVertexCorners(m_arrays, f, v, p);
        CSpacePrimitive out = unpacked(p, PrimitiveKind::FaceVertex);
        out.normal = normal;
        return out;
    }

    // VF: vertex w of B minus facet f of A; kept when w is extreme in B against n^A_f.
    bool keepsVertexFace(std::size_t f, std::uint32_t w) const
    {
        return !m_filter || extremeAgainst(m_b, m_bVertices, w, m_a.faceNormals[f], m_tol);
    }
    CSpacePrimitive vertexFace(std::uint32_t f, std::uint32_t w) const
    {
        PackedPrimitive p;
        assembleVertexFace(m_arrays, {f, w}, p);
        return unpacked(p, PrimitiveKind::VertexFace);
    }

    // The parallelogram (p0, p1) − (q0, q1) of a boundary edge of B's face and one of A's, in
    // their tied plane with its normal; false for parallel edges.
    bool boundaryParallelogram(const std::array<std::uint32_t, 2>& edgeB, const std::array<std::uint32_t, 2>& edgeA,
                               const Eigen::Vector3d& normal, CSpacePrimitive& p) const
    {
        const Eigen::Vector3d p0 = m_bVertices[edgeB[0]], p1 = m_bVertices[edgeB[1]];
        const Eigen::Vector3d q0 = m_a.mesh.vertices[edgeA[0]], q1 = m_a.mesh.vertices[edgeA[1]];
        const Eigen::Vector3d dirB = p1 - p0, dirA = q1 - q0;
        if (!(dirB.cross(dirA).norm() > 1e-12 * dirB.norm() * dirA.norm()))
            return false;
        p.kind = PrimitiveKind::EdgeEdge;
        p.corners = {p0 - q0, p1 - q0, p1 - q1, p0 - q1};
        p.normal = normal;
        p.twoSided = false;
        return true;
    }

    bool parallel(std::size_t eb, std::size_t ea) const
    {
        const Eigen::Vector3d dirB = m_bVertices[m_b.edges[eb].v1] - m_bVertices[m_b.edges[eb].v0];
        const Eigen::Vector3d dirA = m_a.mesh.vertices[m_a.edges[ea].v1] - m_a.mesh.vertices[m_a.edges[ea].v0];
        const Eigen::Vector3d m = dirB.cross(dirA);
        const double mNorm = m.norm();
        return !(mNorm > 1e-12 * dirB.norm() * dirA.norm());
    }

    // EE: edge e of B minus edge e' of A, a parallelogram; kept when B's in-face directions lie
    // on one side of m = e × e' and A's on the other (zero counts as either side). A kept pair's
    // second index carries the sides it was kept for (orientedEdge()).
    PairTest edgeEdge(std::uint32_t eb, std::uint32_t ea, FeaturePair& pair) const
    {
        const EdgeFeature& edgeB = m_b.edges[eb];
        const Eigen::Vector3d dirB = m_bVertices[edgeB.v1] - m_bVertices[edgeB.v0];
        const EdgeFeature& edgeA = m_a.edges[ea];
        const Eigen::Vector3d dirA = m_a.mesh.vertices[edgeA.v1] - m_a.mesh.vertices[edgeA.v0];
        const Eigen::Vector3d m = dirB.cross(dirA);
        const double mNorm = m.norm();
        if (!(mNorm > 1e-12 * dirB.norm() * dirA.norm()))
            return PairTest::Parallel;          // parallel edges: degenerate
        bool positive = true, negative = true;  // σ = +1: B's on the + side, A's on the − side
        if (m_filter) {
            if ((edgeB.reflex && !edgeB.irregular) || (edgeA.reflex && !edgeA.irregular))
                return PairTest::Rejected;
            const Eigen::Vector3d unit = m / mNorm;
            if (!edgeB.irregular)
                for (const Eigen::Vector3d& t : m_bInFace[eb]) {
                    const double s = t.dot(unit);
                    positive = positive && s >= -m_tol;
                    negative = negative && s <= m_tol;
                }
            if (!edgeA.irregular)
                for (const Eigen::Vector3d& t : edgeA.inFace) {
                    const double s = t.dot(unit);
                    positive = positive && s <= m_tol;
                    negative = negative && s >= -m_tol;
                }
            if (!positive && !negative)
                return PairTest::Rejected;
        }
        // Outward normal −σ·m; both sides possible (or unfiltered): two-sided.
        pair = {eb, orientedEdge(ea, positive, negative)};
        return PairTest::Kept;
    }
    CSpacePrimitive edgeEdge(const FeaturePair& pair) const
    {
        PackedPrimitive p;
        assembleEdgeEdge(m_arrays, pair, p);
        return unpacked(p, PrimitiveKind::EdgeEdge);
    }

private:
    const PreparedGeometry& m_a;
    const PreparedGeometry& m_b;
    bool m_filter;
    double m_tol;
    const std::vector<Eigen::Vector3d>& m_bVertices;
    const std::vector<Eigen::Vector3d>& m_bNormals;
    AssemblyArrays m_arrays;
    std::vector<std::array<Eigen::Vector3d, 2>> m_bInFace;
};

// A query direction the index can answer for: unit up to rounding (not a degenerate facet's).
bool indexable(const Eigen::Vector3d& direction)
{
    const double n2 = direction.squaredNorm();
    return n2 > 1 - 1e-6 && n2 < 1 + 1e-6;
}

void everyIndex(std::uint32_t count, std::vector<std::uint32_t>& out)
{
    out.resize(count);
    for (std::uint32_t i = 0; i < count; ++i)
        out[i] = i;
}

// Tied planar faces of one entry: B's face P (rotated by K) antiparallel to A's face Q. Every
// FV, VF and EE pair between P's and Q's features lies in one plane, inside P ⊕ (−Q).
struct PlanarTies {
    std::vector<std::vector<std::uint32_t>> ofB;      // per planar face of B: tied faces of A, ascending
    std::vector<std::vector<std::uint32_t>> ofA;      // per planar face of A: tied faces of B, ascending
    std::vector<std::array<std::uint32_t, 2>> pairs;  // (P of B, Q of A)

    bool tied(std::uint32_t p, std::uint32_t q) const
    {
        if (p == kNoPlanarFace || q == kNoPlanarFace)
            return false;
        const std::vector<std::uint32_t>& list = ofB[p];
        return std::binary_search(list.begin(), list.end(), q);
    }
};

inline constexpr double kTieAngle = 1e-9;  // radians between K·n_P and −n_Q

PlanarTies findTies(const PlanarFaces& facesA, const PlanarFaces& facesB, const Eigen::Matrix3d& k)
{
    PlanarTies ties;
    ties.ofB.resize(facesB.faces.size());
    ties.ofA.resize(facesA.faces.size());
    std::vector<std::pair<double, std::uint32_t>> byX;  // A's faces sorted by normal.x
    for (std::uint32_t q = 0; q < facesA.faces.size(); ++q)
        byX.emplace_back(facesA.faces[q].normal.x(), q);
    std::sort(byX.begin(), byX.end());
    for (std::uint32_t p = 0; p < facesB.faces.size(); ++p) {
        const Eigen::Vector3d target = -(k * facesB.faces[p].normal);
        auto it = std::lower_bound(byX.begin(), byX.end(), std::make_pair(target.x() - 4 * kTieAngle, 0u));
        for (; it != byX.end() && it->first <= target.x() + 4 * kTieAngle; ++it) {
            const Eigen::Vector3d& n = facesA.faces[it->second].normal;
            if (n.dot(target) > 0 && n.cross(target).norm() <= kTieAngle)
                ties.pairs.push_back({p, it->second});
        }
    }
    std::sort(ties.pairs.begin(), ties.pairs.end());
    for (const auto& [p, q] : ties.pairs) {
        ties.ofB[p].push_back(q);
        ties.ofA[q].push_back(p);
    }
    for (std::vector<std::uint32_t>& list : ties.ofA)
        std::sort(list.begin(), list.end());
    return ties;
}

// Marks the vertices of the faces tied to one face of the other geometry, remarking only when
// that face changes (a face's triangles are mostly consecutive).
class TiedVertexMarks {
public:
    explicit TiedVertexMarks(std::size_t vertexCount) : m_marks(vertexCount, 0) {}

    // Selects the faces tied to `face` (kNoPlanarFace or none tied: nothing is skipped).
    void select(std::uint32_t face, const std::vector<std::vector<std::uint32_t>>& tiedOf, const PlanarFaces& other)
    {
        if (face == m_face)
            return;
        m_face = face;
        m_active = face != kNoPlanarFace && !tiedOf[face].empty();
        if (!m_active)
            return;
        ++m_stamp;
        for (std::uint32_t t : tiedOf[face])
            for (std::uint32_t v : other.faces[t].vertices)
                m_marks[v] = m_stamp;
    }
    bool skip(std::uint32_t v) const { return m_active && m_marks[v] == m_stamp; }

private:
    std::vector<std::uint32_t> m_marks;
    std::uint32_t m_stamp = 0;
    std::uint32_t m_face = kNoPlanarFace;
    bool m_active = false;
};

// Covers P ⊕ (−Q) of a tied pair with (∂P ⊕ ∂(−Q)) ∪ (P − q₀) ∪ ⋃_C (c − Q), c one vertex of
// each boundary component C of P, or with the roles of the faces swapped, whichever is smaller.
// Why that is all of it (faces are connected): for x = p − q, if x + Q ⊆ P then x ∈ P − q₀;
// otherwise the connected x + Q leaves P, so x ∈ ∂P − Q. Likewise for x ∈ C − Q with C
// connected: either x − C ⊆ −Q, then x ∈ c − Q, or x − C crosses ∂(−Q). Each piece is a
// genuine FV, VF or EE primitive, so the cover stays inside M.
// The FV and VF primitives of the cover that keeps P whole: its triangles against one vertex of
// Q, and one vertex per boundary component of P against Q's triangles.
std::size_t tieCoverCostP(const PlanarFace& p, const PlanarFace& q)
{
    return p.triangles.size() + p.boundaryComponents.size() * q.triangles.size();
}

void emitTieCover(const PairFilter& filter, const PlanarFace& p, const PlanarFace& q, const Eigen::Vector3d& normal,
                  EntryPrimitives& out)
{
    const std::size_t before = out.primitives.size();
    for (const auto& edgeB : p.boundary)
        for (const auto& edgeA : q.boundary) {
            CSpacePrimitive prim;
            if (filter.boundaryParallelogram(edgeB, edgeA, normal, prim)) {
                out.primitives.push_back(prim);
                ++out.kept.edgeEdge;
            }
        }
    const auto faceVertex = [&](std::uint32_t f, std::uint32_t v) {
        out.primitives.push_back(filter.faceVertex(f, normal, v));
        ++out.kept.faceVertex;
    };
    const auto vertexFace = [&](std::uint32_t f, std::uint32_t w) {
        CSpacePrimitive prim = filter.vertexFace(f, w);
        prim.normal = normal;
        out.primitives.push_back(prim);
        ++out.kept.vertexFace;
    };
    if (tieCoverCostP(p, q) <= tieCoverCostP(q, p)) {
        for (std::uint32_t f : p.triangles)
            faceVertex(f, q.vertices.front());
        for (std::uint32_t c : p.boundaryComponents)
            for (std::uint32_t f : q.triangles)
                vertexFace(f, c);
    } else {
        for (std::uint32_t f : q.triangles)
            vertexFace(f, p.vertices.front());
        for (std::uint32_t c : q.boundaryComponents)
            for (std::uint32_t f : p.triangles)
                faceVertex(f, c);
    }
    out.coverPrimitives += out.primitives.size() - before;
}

// The kept feature pairs of one chunk of a loop, and the parallel pairs it met (EE only).
struct KeptChunk {
    LargeVector<FeaturePair> pairs;
    std::size_t parallelPairs = 0;
};

// A loop is cut into at most this many chunks, and none smaller than kMinimumChunk iterations.
constexpr std::size_t kMaximumChunks = 64;
constexpr std::size_t kMinimumChunk = 256;

// loop(begin, end, kept) over [0, count) in chunks fixed by `count` alone, the chunks' results in
// loop order whatever the number of threads.
template <typename Loop>
std::vector<KeptChunk> keptInChunks(std::size_t count, unsigned threads, const Loop& loop)
{
    const std::size_t grain = std::max(kMinimumChunk, (count + kMaximumChunks - 1) / kMaximumChunks);
    std::vector<KeptChunk> chunks((count + grain - 1) / grain);
    forEachChunkOnOwnThreads(count, grain, threads,
                             [&](std::size_t begin, std::size_t end) { loop(begin, end, chunks[begin / grain]); });
    return chunks;
}

// The chunks' pairs, in order, and their number.
std::size_t takePairs(std::vector<KeptChunk>& chunks, std::vector<LargeVector<FeaturePair>>& into)
{
    std::size_t total = 0;
    for (KeptChunk& chunk : chunks) {
        total += chunk.pairs.size();
        into.push_back(std::move(chunk.pairs));
    }
    return total;
}

// The filtered generation's search through the Gauss-map indexes: the kept pairs of each loop,
// the loops run in chunks whose kept pairs stay in loop order, so the primitives are those of
// one loop on one thread; then the tie covers, built here.
EntryFeaturePairs findThroughIndex(const PreparedGeometry& a, const GaussMapIndex& indexA, const PreparedGeometry& b,
                                   const GaussMapIndex& indexB, const Eigen::Matrix3d& k,
                                   const PrimitiveOptions& options)
{
    EntryFeaturePairs out;
    placeB(a, b, k, out);
    const PairFilter filter(a, b, k, options, out);
    const std::uint32_t aVertexCount = std::uint32_t(a.mesh.vertices.size());
    const std::uint32_t bVertexCount = std::uint32_t(b.mesh.vertices.size());
    const unsigned threads = generatesOnThreads(a, b, options) ? usableCores() : 1;

    const bool grouping = options.groupCoplanar;
    const PlanarTies ties = grouping ? findTies(a.planarFaces, b.planarFaces, k) : PlanarTies{};
    const bool anyTie = !ties.pairs.empty();
    const std::vector<std::uint32_t>& faceOfA = a.planarFaces.faceOfTriangle;
    const std::vector<std::uint32_t>& faceOfB = b.planarFaces.faceOfTriangle;

    std::vector<KeptChunk> keptFaceVertex =
        keptInChunks(b.mesh.triangles.size(), threads, [&](std::size_t begin, std::size_t end, KeptChunk& kept) {
            std::vector<std::uint32_t> candidates;
            TiedVertexMarks tiedInA(anyTie ? aVertexCount : 0);
            for (std::uint32_t f = std::uint32_t(begin); f < end; ++f) {
                const Eigen::Vector3d& normal = filter.faceNormalB(f);
                if (indexable(normal))
                    indexA.vertexCandidates(normal, candidates);
                else
                    everyIndex(aVertexCount, candidates);
                if (anyTie)
                    tiedInA.select(faceOfB[f], ties.ofB, a.planarFaces);
                for (std::uint32_t v : candidates)
                    if (!tiedInA.skip(v) && filter.keepsFaceVertex(normal, v))
                        kept.pairs.push_back({f, v});
            }
        });

    // The filter tests B's rotated edges against n^A_f, that is B's own edges against Kᵀ·n^A_f.
    const Eigen::Matrix3d kt = k.transpose();
    std::vector<KeptChunk> keptVertexFace =
        keptInChunks(a.mesh.triangles.size(), threads, [&](std::size_t begin, std::size_t end, KeptChunk& kept) {
            std::vector<std::uint32_t> candidates;
            TiedVertexMarks tiedInB(anyTie ? bVertexCount : 0);
            for (std::uint32_t f = std::uint32_t(begin); f < end; ++f) {
                const Eigen::Vector3d query = kt * a.faceNormals[f];
                if (indexable(query))
                    indexB.vertexCandidates(query, candidates);
                else
                    everyIndex(bVertexCount, candidates);
                if (anyTie)
                    tiedInB.select(faceOfA[f], ties.ofA, b.planarFaces);
                for (std::uint32_t w : candidates)
                    if (!tiedInB.skip(w) && filter.keepsVertexFace(f, w))
                        kept.pairs.push_back({f, w});
            }
        });

    // EE: a pair passes only where the unit normal ±m/|m| lies on A's own Gauss arc and on B's
    // rotated arc with its sign flipped (B's in-face directions on the other side of m).
    const Eigen::Matrix3d flip = -k;
    const std::vector<char>& flatA = a.planarFaces.interiorEdge;
    const std::vector<char>& flatB = b.planarFaces.interiorEdge;
    std::vector<KeptChunk> keptEdgeEdge =
        keptInChunks(b.edges.size(), threads, [&](std::size_t begin, std::size_t end, KeptChunk& kept) {
            std::vector<std::uint32_t> candidates;
            std::vector<std::uint32_t> stamps(a.edges.size(), 0);
            std::uint32_t stamp = 0;
            FeaturePair pair;
            for (std::uint32_t eb = std::uint32_t(begin); eb < end; ++eb) {
                const double slack = indexB.directionSlack(eb);
                if (slack < 0) {  // degenerate direction: compare with every edge
                    for (std::uint32_t ea = 0; ea < a.edges.size(); ++ea) {
                        const PairTest test = filter.edgeEdge(eb, ea, pair);
                        kept.parallelPairs += test == PairTest::Parallel ? 1 : 0;
                        if (test == PairTest::Kept)
                            kept.pairs.push_back(pair);
                    }
                    continue;
                }
                candidates.clear();
                indexA.parallelCandidates(k * indexB.edgeDirection(eb), slack + 2e-9, candidates, stamps, ++stamp);
                for (std::uint32_t ea : candidates)
                    kept.parallelPairs += filter.parallel(eb, ea) ? 1 : 0;
                if (grouping && flatB[eb])
                    continue;  // a flat edge inside a planar face pairs with nothing

                std::optional<GaussArc> query;
                if (indexB.edgeRole(eb) == EdgeRole::Arc)
                    query = indexB.edgeArc(eb).transformed(flip);
                else if (indexB.edgeRole(eb) == EdgeRole::Always)
                    query = GaussArc::fullCircle(k * indexB.edgeDirection(eb), GaussMapIndex::arcDilation(slack));
                if (!query)
                    continue;  // reflex: nothing passes
                candidates.clear();
                indexA.arcCandidates(*query, candidates, stamps, ++stamp);
                std::sort(candidates.begin(), candidates.end());
                const auto tiedEdges = [&](std::uint32_t ea) {
                    if (!anyTie)
                        return false;
                    for (std::uint32_t fb : b.edges[eb].faces)
                        for (std::uint32_t fa : a.edges[ea].faces)
                            if (fb != kNoFace && fa != kNoFace && ties.tied(faceOfB[fb], faceOfA[fa]))
                                return true;
                    return false;
                };
                for (std::uint32_t ea : candidates)
                    if (!(grouping && flatA[ea]) && !tiedEdges(ea) && filter.edgeEdge(eb, ea, pair) == PairTest::Kept)
                        kept.pairs.push_back(pair);
            }
        });

    std::size_t parallelPairs = 0;
    for (const KeptChunk& chunk : keptEdgeEdge)
        parallelPairs += chunk.parallelPairs;
    out.candidates.faceVertex = b.mesh.triangles.size() * a.mesh.vertices.size();
    out.candidates.vertexFace = a.mesh.triangles.size() * b.mesh.vertices.size();
    out.candidates.edgeEdge = b.edges.size() * a.edges.size() - parallelPairs;
    out.kept.faceVertex = takePairs(keptFaceVertex, out.pairs[0]);
    out.kept.vertexFace = takePairs(keptVertexFace, out.pairs[1]);
    out.kept.edgeEdge = takePairs(keptEdgeEdge, out.pairs[2]);

    // The tie covers, tied pair by tied pair on the threads, appended in pair order into storage
    // of their exact size.
    std::vector<EntryPrimitives> covers(ties.pairs.size());
    forEachChunkOnOwnThreads(ties.pairs.size(), 1, threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t t = begin; t < end; ++t) {
            const PlanarFace& faceB = b.planarFaces.faces[ties.pairs[t][0]];
            emitTieCover(filter, faceB, a.planarFaces.faces[ties.pairs[t][1]], k * faceB.normal, covers[t]);
        }
    });
    std::size_t coverCount = 0;
    for (const EntryPrimitives& cover : covers)
        coverCount += cover.primitives.size();
    out.covers.reserve(coverCount);
    for (EntryPrimitives& cover : covers) {
        out.covers.insert(out.covers.end(), cover.primitives.begin(), cover.primitives.end());
        LargeVector<CSpacePrimitive>().swap(cover.primitives);
        out.kept += cover.kept;
        out.coverPrimitives += cover.coverPrimitives;
        ++out.tiedFacePairs;
    }
    return out;
}

// Whether K is orthogonal closely enough for the index's rounding bounds.
bool nearlyOrthogonal(const Eigen::Matrix3d& k)
{
    const double deviation = (k.transpose() * k - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    return deviation <= 1e-9;
}

}  // namespace

double featurePairCount(const PreparedGeometry& a, const PreparedGeometry& b)
{
    return double(b.mesh.triangles.size()) * double(a.mesh.vertices.size()) +
           double(a.mesh.triangles.size()) * double(b.mesh.vertices.size()) +
           double(a.edges.size()) * double(b.edges.size());
}

bool generatesOnThreads(const PreparedGeometry& a, const PreparedGeometry& b, const PrimitiveOptions& options)
{
    return featurePairCount(a, b) > options.parallelCandidates;
}

std::size_t EntryFeaturePairs::pairCount(PrimitiveKind kind) const
{
    std::size_t total = 0;
    for (const LargeVector<FeaturePair>& chunk : pairs[std::size_t(kind)])
        total += chunk.size();
    return total;
}

AssemblyArrays EntryFeaturePairs::arrays(const PreparedGeometry& a, const PreparedGeometry& b) const
{
    const auto indices = [](const std::vector<Triangle>& triangles) {
        return triangles.empty() ? nullptr : triangles.front().data();
    };
    AssemblyArrays g;
    g.aVertices = doubles(a.mesh.vertices);
    g.bVertices = doubles(bVertices);
    g.aTriangles = indices(a.mesh.triangles);
    g.bTriangles = indices(b.mesh.triangles);
    g.aNormals = doubles(a.faceNormals);
    g.bNormals = doubles(bNormals);
    g.aEdges = aEdges.data();
    g.bEdges = bEdges.data();
    return g;
}

EntryPrimitives generatePrimitivesBruteForce(const PreparedGeometry& a, const PreparedGeometry& b,
                                             const Eigen::Matrix3d& k, const PrimitiveOptions& options)
{
    EntryPrimitives out;
    EntryFeaturePairs placed;
    placeB(a, b, k, placed);
    const PairFilter filter(a, b, k, options, placed);
    for (std::uint32_t f = 0; f < b.mesh.triangles.size(); ++f) {
        const Eigen::Vector3d& normal = filter.faceNormalB(f);
        for (std::uint32_t v = 0; v < a.mesh.vertices.size(); ++v) {
            ++out.candidates.faceVertex;
            if (!filter.keepsFaceVertex(normal, v))
                continue;
            out.primitives.push_back(filter.faceVertex(f, v));
            ++out.kept.faceVertex;
        }
    }
    for (std::uint32_t f = 0; f < a.mesh.triangles.size(); ++f)
        for (std::uint32_t w = 0; w < b.mesh.vertices.size(); ++w) {
            ++out.candidates.vertexFace;
            if (!filter.keepsVertexFace(f, w))
                continue;
            out.primitives.push_back(filter.vertexFace(f, w));
            ++out.kept.vertexFace;
        }
    FeaturePair pair;
    for (std::uint32_t eb = 0; eb < b.edges.size(); ++eb)
        for (std::uint32_t ea = 0; ea < a.edges.size(); ++ea) {
            const PairTest test = filter.edgeEdge(eb, ea, pair);
            if (test == PairTest::Parallel)
                continue;
            ++out.candidates.edgeEdge;
            if (test == PairTest::Rejected)
                continue;
            out.primitives.push_back(filter.edgeEdge(pair));
            ++out.kept.edgeEdge;
        }
    return out;
}

std::optional<EntryFeaturePairs> findFeaturePairs(const PreparedGeometry& a, const PreparedGeometry& b,
                                                  const Eigen::Matrix3d& k, const PrimitiveOptions& options)
{
    if (!options.filter || !(options.tolerance <= GaussMapIndex::kTolerance) || !nearlyOrthogonal(k))
        return std::nullopt;
    // Indexes are built by prepareGeometry(); a geometry assembled otherwise gets a temporary one.
    std::optional<GaussMapIndex> ownA, ownB;
    const GaussMapIndex* indexA = a.gaussMap && a.gaussMap->matches(a) ? a.gaussMap.get() : &ownA.emplace(a);
    const GaussMapIndex* indexB = b.gaussMap && b.gaussMap->matches(b) ? b.gaussMap.get() : &ownB.emplace(b);
    return findThroughIndex(a, *indexA, b, *indexB, k, options);
}

EntryPrimitives assemblePrimitives(const PreparedGeometry& a, const PreparedGeometry& b, EntryFeaturePairs pairs,
                                   const PrimitiveOptions& options)
{
    EntryPrimitives out;
    static_cast<EntryCounts&>(out) = pairs;
    // Built at their places in storage of the exact size: at millions of primitives the growth
    // of a vector costs more than the filter.
    out.primitives.resize(pairs.size());
    const AssemblyArrays arrays = pairs.arrays(a, b);
    struct BuildJob {
        PrimitiveKind kind;
        const LargeVector<FeaturePair>* chunk;
        std::size_t first;
    };
    std::vector<BuildJob> jobs;
    std::size_t first = 0;
    for (const PrimitiveKind kind : {PrimitiveKind::FaceVertex, PrimitiveKind::VertexFace, PrimitiveKind::EdgeEdge})
        for (const LargeVector<FeaturePair>& chunk : pairs.pairs[std::size_t(kind)]) {
            jobs.push_back({kind, &chunk, first});
            first += chunk.size();
        }
    const unsigned threads = generatesOnThreads(a, b, options) ? usableCores() : 1;
    forEachChunkOnOwnThreads(jobs.size(), 1, threads, [&](std::size_t begin, std::size_t end) {
        PackedPrimitive p;
        for (std::size_t j = begin; j < end; ++j) {
            CSpacePrimitive* to = out.primitives.data() + jobs[j].first;
            const PrimitiveKind kind = jobs[j].kind;
            for (const FeaturePair& pair : *jobs[j].chunk) {
                if (kind == PrimitiveKind::FaceVertex)
                    assembleFaceVertex(arrays, pair, p);
                else if (kind == PrimitiveKind::VertexFace)
                    assembleVertexFace(arrays, pair, p);
                else
                    assembleEdgeEdge(arrays, pair, p);
                *to++ = unpacked(p, kind);
            }
        }
    });
    std::copy(pairs.covers.begin(), pairs.covers.end(), out.primitives.begin() + std::ptrdiff_t(first));
    return out;
}

EntryPrimitives generatePrimitives(const PreparedGeometry& a, const PreparedGeometry& b, const Eigen::Matrix3d& k,
                                   const PrimitiveOptions& options, const PrimitiveBoundCallback& beforeBuilding)
{
    std::optional<EntryFeaturePairs> pairs = findFeaturePairs(a, b, k, options);
    if (!pairs) {
        if (beforeBuilding)  // the loops keep at most every candidate
            beforeBuilding(b.mesh.triangles.size() * a.mesh.vertices.size() +
                           a.mesh.triangles.size() * b.mesh.vertices.size() + a.edges.size() * b.edges.size());
        return generatePrimitivesBruteForce(a, b, k, options);
    }
    if (beforeBuilding)
        beforeBuilding(pairs->size());
    return assemblePrimitives(a, b, std::move(*pairs), options);
}

}  // namespace unbolt::gpu
