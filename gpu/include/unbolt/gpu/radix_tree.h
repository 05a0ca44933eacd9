// The Morton tree of a primitive BVH, one node at a time (DESIGN.md §3): the primitives' single-
// precision boxes, their Morton codes, and the binary radix tree over the sorted codes that
// PrimitiveBvh's Morton build grows top down, found here for each inner node on its own
// (Karras 2012, "Maximizing parallelism in the construction of BVHs, octrees, and k-d trees"),
// so that the CUDA backend builds the same tree in parallel. A node splits its sorted keys where
// the highest bit of their codes changes, or, where all its codes are equal, where the highest
// bit of their positions changes; at most kBvhLeafSize keys make a leaf. Free of Eigen and of the
// standard library's algorithms so that nvcc compiles it for the device.
#pragma once

#include "unbolt/gpu/bvh_traversal.h"

#include <cmath>
#include <cstdint>

namespace unbolt::gpu {

inline constexpr std::uint32_t kBvhLeafSize = 4;

// Single-precision bounds, rounded outward: a box that only grows can never lose a hit, so the
// tree's shape changes how fast a ray is answered, never the answer.
UNBOLT_HOST_DEVICE inline float floatBelow(double x)
{
    const float f = float(x);
    return double(f) > x ? nextafterf(f, -INFINITY) : f;
}
UNBOLT_HOST_DEVICE inline float floatAbove(double x)
{
    const float f = float(x);
    return double(f) < x ? nextafterf(f, INFINITY) : f;
}

// min and max as std::min and std::max take them (the first argument on ties and NaN).
template <typename T>
UNBOLT_HOST_DEVICE inline T smaller(T a, T b)
{
    return b < a ? b : a;
}
template <typename T>
UNBOLT_HOST_DEVICE inline T larger(T a, T b)
{
    return a < b ? b : a;
}

struct FloatBox {
    float lo[3], hi[3];

    UNBOLT_HOST_DEVICE static FloatBox empty()
    {
        FloatBox b;
        for (int k = 0; k < 3; ++k) {
            b.lo[k] = INFINITY;
            b.hi[k] = -INFINITY;
        }
        return b;
    }
    UNBOLT_HOST_DEVICE void grow(const FloatBox& o)
    {
        for (int k = 0; k < 3; ++k) {
            lo[k] = smaller(lo[k], o.lo[k]);
            hi[k] = larger(hi[k], o.hi[k]);
        }
    }
    UNBOLT_HOST_DEVICE void grow(const float p[3])
    {
        for (int k = 0; k < 3; ++k) {
            lo[k] = smaller(lo[k], p[k]);
            hi[k] = larger(hi[k], p[k]);
        }
    }
    // Twice the centre along each axis (only ever compared or normalized).
    UNBOLT_HOST_DEVICE float centre(int k) const { return lo[k] + hi[k]; }
};

// A primitive's box, and the largest absolute coordinate of its corners (in `scale`, which only
// grows).
UNBOLT_HOST_DEVICE inline FloatBox primitiveBox(const PackedPrimitive& p, double& scale)
{
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k)
        lo[k] = hi[k] = p.corners[0][k];
    for (int c = 1; c < p.cornerCount; ++c)
        for (int k = 0; k < 3; ++k) {
            lo[k] = smaller(lo[k], p.corners[c][k]);
            hi[k] = larger(hi[k], p.corners[c][k]);
        }
    FloatBox box;
    for (int k = 0; k < 3; ++k) {
        box.lo[k] = floatBelow(lo[k]);
        box.hi[k] = floatAbove(hi[k]);
        scale = larger(scale, larger(fabs(lo[k]), fabs(hi[k])));
    }
    return box;
}

// How far node boxes grow beyond their primitives' single-precision bounds so that rounding in
// the slab test can never lose a hit: a hair of the largest coordinate.
UNBOLT_HOST_DEVICE inline double boxPad(double scale)
{
    return 1e-12 * larger(scale, 1e-300);
}

// Bits 0, 3, 6, … of the result are those of x (21 bits).
UNBOLT_HOST_DEVICE inline std::uint64_t spreadBits(std::uint64_t x)
{
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
}

// The 63-bit Morton code of a box's centre within the bounds of all centres.
UNBOLT_HOST_DEVICE inline std::uint64_t mortonCode(const FloatBox& box, const FloatBox& centres)
{
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k) {
        const float extent = centres.hi[k] - centres.lo[k];
        const double unit = extent > 0 ? double(box.centre(k) - centres.lo[k]) / double(extent) : 0.0;
        const double cell = (unit > 0 ? smaller(unit, 1.0) : 0.0) * double((1u << 21) - 1);  // NaN: 0
        code |= spreadBits(std::uint64_t(cell)) << k;
    }
    return code;
}

// A node's box: its single-precision bounds grown by `pad` in double precision.
UNBOLT_HOST_DEVICE inline void setNodeBox(PrimitiveBvhNode& node, const FloatBox& box, double pad)
{
    for (int k = 0; k < 3; ++k) {
        node.lo[k] = double(box.lo[k]) - pad;
        node.hi[k] = double(box.hi[k]) + pad;
    }
}

// The leaf of sorted keys [first, first + count): `order` maps a key to its primitive.
UNBOLT_HOST_DEVICE inline PrimitiveBvhNode leafNode(const FloatBox* boxes, const std::uint32_t* order,
                                                    std::uint32_t first, std::uint32_t count, double pad)
{
    FloatBox box = FloatBox::empty();
    for (std::uint32_t i = first; i < first + count; ++i)
        box.grow(boxes[order[i]]);
    PrimitiveBvhNode node;
    setNodeBox(node, box, pad);
    node.first = first;
    node.count = count;
    return node;
}

// An inner node's box from its children's.
UNBOLT_HOST_DEVICE inline void mergeNodeBoxes(PrimitiveBvhNode& node, const PrimitiveBvhNode& left,
                                              const PrimitiveBvhNode& right)
{
    for (int k = 0; k < 3; ++k) {
        node.lo[k] = smaller(left.lo[k], right.lo[k]);
        node.hi[k] = larger(left.hi[k], right.hi[k]);
    }
}

UNBOLT_HOST_DEVICE inline int leadingZeros(std::uint64_t x)
{
#ifdef __CUDA_ARCH__
    return __clzll(static_cast<long long>(x));
#else
    return x == 0 ? 64 : __builtin_clzll(x);
#endif
}

// The length of the common prefix of sorted keys i and j, codes then positions (keys of equal
// codes told apart by their positions); −1 when j lies outside [0, n).
UNBOLT_HOST_DEVICE inline int commonPrefix(const std::uint64_t* codes, std::uint32_t n, std::uint32_t i, std::int64_t j)
{
    if (j < 0 || j >= std::int64_t(n))
        return -1;
    const std::uint64_t x = codes[i] ^ codes[j];
    return x != 0 ? leadingZeros(x) : 64 + leadingZeros(std::uint64_t(i ^ std::uint32_t(j))) - 32;
}

// Sorted keys [first, last] with children [first, split] and [split + 1, last].
struct RadixNode {
    std::uint32_t first, last, split;
    UNBOLT_HOST_DEVICE std::uint32_t size() const { return last - first + 1; }
};

// Inner node i (0 ≤ i < n − 1; 0 is the root) of the radix tree over n ≥ 2 sorted codes: its
// range has i at one end, grows away from the neighbour it shares less with, as far as the keys
// share more than with that neighbour, and splits where the prefix it shares grows.
UNBOLT_HOST_DEVICE inline RadixNode radixNode(const std::uint64_t* codes, std::uint32_t n, std::uint32_t i)
{
    const std::int64_t at = i;
    const std::int64_t d = commonPrefix(codes, n, i, at + 1) - commonPrefix(codes, n, i, at - 1) > 0 ? 1 : -1;
    const int outside = commonPrefix(codes, n, i, at - d);
    std::int64_t reach = 2;
    while (commonPrefix(codes, n, i, at + reach * d) > outside)
        reach *= 2;
    std::int64_t length = 0;
    for (std::int64_t t = reach / 2; t >= 1; t /= 2)
        if (commonPrefix(codes, n, i, at + (length + t) * d) > outside)
            length += t;
    const std::int64_t j = at + length * d;
    const int shared = commonPrefix(codes, n, i, j);
    std::int64_t s = 0;
    std::int64_t t = length;
    do {
        t = (t + 1) / 2;
        if (commonPrefix(codes, n, i, at + (s + t) * d) > shared)
            s += t;
    } while (t > 1);
    const std::int64_t split = at + s * d + (d < 0 ? -1 : 0);
    return {std::uint32_t(d > 0 ? at : j), std::uint32_t(d > 0 ? j : at), std::uint32_t(split)};
}

// Where the top-down Morton build splits sorted keys [begin, end) (end − begin ≥ 2) whose codes
// are all equal: at the first position with the highest bit in which begin and end − 1 differ.
UNBOLT_HOST_DEVICE inline std::uint32_t equalCodesSplit(std::uint32_t begin, std::uint32_t end)
{
    const std::uint32_t last = end - 1;
    const int bit = 63 - leadingZeros(std::uint64_t(begin ^ last));
    return (last >> bit) << bit;
}

// The node array of a radix tree over n > kBvhLeafSize keys: the root in slot 0, the children
// of the inner node that splits at s in slots 1 + 2·pairSlot[s] and the one after, where
// pairSlot numbers the splits of inner nodes of more than a leaf's keys (the others' keys make
// one leaf, their nodes drop out). Per inner node i: its range and split (radix[i]), its slot
// and parent, and how many of its children are leaves.
struct RadixLayout {
    const RadixNode* radix;
    const std::uint32_t* pairSlot;
    std::uint32_t* slotOf;
    std::uint32_t* parentOf;
    std::uint32_t* leafChildren;
    PrimitiveBvhNode* nodes;

    UNBOLT_HOST_DEVICE std::uint32_t childrenSlot(std::uint32_t i) const { return 1 + 2 * pairSlot[radix[i].split]; }
};

// Inner node i of more than a leaf's keys writes its children that are leaves (with their boxes)
// and tells those that are not where they lie.
UNBOLT_HOST_DEVICE inline void placeChildren(const RadixLayout& layout, std::uint32_t i, const FloatBox* boxes,
                                             const std::uint32_t* order, double pad)
{
    const RadixNode node = layout.radix[i];
    if (node.size() <= kBvhLeafSize)
        return;
    const std::uint32_t slot = layout.childrenSlot(i);
    std::uint32_t leaves = 0;
    for (std::uint32_t side = 0; side < 2; ++side) {
        const std::uint32_t first = side == 0 ? node.first : node.split + 1;
        const std::uint32_t last = side == 0 ? node.split : node.last;
        const std::uint32_t count = last - first + 1;
        if (count > kBvhLeafSize) {
            const std::uint32_t child = node.split + side;  // the inner node of [first, last]
            layout.slotOf[child] = slot + side;
            layout.parentOf[child] = i;
        } else {
            layout.nodes[slot + side] = leafNode(boxes, order, first, count, pad);
            ++leaves;
        }
    }
    layout.leafChildren[i] = leaves;
}

// Inner boxes bottom up, from inner node i once its leaf children are placed: arrive(at, done)
// adds `done` children to node at's count and returns the count before; the second child to be
// done completes its parent (loadBox(node, into) reads a child's box) and goes on up.
template <typename Arrive, typename LoadBox>
UNBOLT_HOST_DEVICE inline void completeUpwards(const RadixLayout& layout, std::uint32_t i, Arrive arrive,
                                               LoadBox loadBox)
{
    if (layout.radix[i].size() <= kBvhLeafSize || layout.leafChildren[i] == 0)
        return;
    std::uint32_t at = i;
    std::uint32_t done = layout.leafChildren[i];
    while (true) {
        if (arrive(at, done) + done < 2)
            return;  // the other child's subtree is still on its way
        const std::uint32_t first = layout.childrenSlot(at);
        PrimitiveBvhNode left, right, inner;
        loadBox(layout.nodes + first, left);
        loadBox(layout.nodes + first + 1, right);
        mergeNodeBoxes(inner, left, right);
        inner.first = first;
        inner.count = 0;
        layout.nodes[layout.slotOf[at]] = inner;
        if (at == 0)
            return;
        at = layout.parentOf[at];
        done = 1;
    }
}

}  // namespace unbolt::gpu
