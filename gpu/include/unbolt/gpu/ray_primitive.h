// The watertight ray test of DESIGN.md §3 (Woop, Benthin and Wald 2013): a fixed order of
// double operations, inclusive on edges, no FMA (the build sets -ffp-contract=off and nvcc
// --fmad=false), so the CPU and CUDA backends agree bit for bit and shared edges leave no
// cracks. Header-only and free of Eigen so the CUDA backend compiles the very same code.
#pragma once

#ifdef __CUDACC__
#define UNBOLT_HOST_DEVICE __host__ __device__
#else
#define UNBOLT_HOST_DEVICE
#endif

namespace unbolt::gpu {

// A ray prepared once for many triangle tests: the axis permutation and shear of Woop et al.
struct WatertightRay {
    double origin[3];
    int kx, ky, kz;
    double sx, sy, sz;
};

UNBOLT_HOST_DEVICE inline WatertightRay makeWatertightRay(const double origin[3], const double direction[3])
{
    WatertightRay ray;
    for (int i = 0; i < 3; ++i)
        ray.origin[i] = origin[i];
    const double ax = direction[0] < 0 ? -direction[0] : direction[0];
    const double ay = direction[1] < 0 ? -direction[1] : direction[1];
    const double az = direction[2] < 0 ? -direction[2] : direction[2];
    ray.kz = ax > ay ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    ray.kx = (ray.kz + 1) % 3;
    ray.ky = (ray.kx + 1) % 3;
    if (direction[ray.kz] < 0) {
        const int swap = ray.kx;
        ray.kx = ray.ky;
        ray.ky = swap;
    }
    ray.sx = direction[ray.kx] / direction[ray.kz];
    ray.sy = direction[ray.ky] / direction[ray.kz];
    ray.sz = 1.0 / direction[ray.kz];
    return ray;
}

// Distance parameter t > 0 of the hit of triangle (a, b, c), or a value ≤ 0 for none.
UNBOLT_HOST_DEVICE inline double watertightHit(const WatertightRay& ray, const double a[3], const double b[3],
                                               const double c[3])
{
    const double A[3] = {a[0] - ray.origin[0], a[1] - ray.origin[1], a[2] - ray.origin[2]};
    const double B[3] = {b[0] - ray.origin[0], b[1] - ray.origin[1], b[2] - ray.origin[2]};
    const double C[3] = {c[0] - ray.origin[0], c[1] - ray.origin[1], c[2] - ray.origin[2]};
    const double ax = A[ray.kx] - ray.sx * A[ray.kz];
    const double ay = A[ray.ky] - ray.sy * A[ray.kz];
    const double bx = B[ray.kx] - ray.sx * B[ray.kz];
    const double by = B[ray.ky] - ray.sy * B[ray.kz];
    const double cx = C[ray.kx] - ray.sx * C[ray.kz];
    const double cy = C[ray.ky] - ray.sy * C[ray.kz];
    const double u = cx * by - cy * bx;
    const double v = ax * cy - ay * cx;
    const double w = bx * ay - by * ax;
    if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0))
        return -1;
    const double det = u + v + w;
    if (det == 0)
        return -1;
    const double t = u * (ray.sz * A[ray.kz]) + v * (ray.sz * B[ray.kz]) + w * (ray.sz * C[ray.kz]);
    if (det > 0 ? !(t > 0) : !(t < 0))
        return -1;
    return t / det;
}

// A triangle or a parallelogram (two triangles sharing the diagonal a–c).
UNBOLT_HOST_DEVICE inline double primitiveHit(const WatertightRay& ray, const double corners[4][3], int cornerCount)
{
    const double t = watertightHit(ray, corners[0], corners[1], corners[2]);
    if (cornerCount == 3 || t > 0)
        return t;
    return watertightHit(ray, corners[0], corners[2], corners[3]);
}

}  // namespace unbolt::gpu
