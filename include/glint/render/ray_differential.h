#pragma once
// Ray differentials (Igehy, "Tracing Ray Differentials", SIGGRAPH 1999, §3): how a ray's hit
// point and direction change from one pixel to the next, carried from the camera through
// mirror reflection and refraction, and the footprint in texture space they give
// (pbrt-v4 §10.1). Every direction here is unit length; the normal's own derivative dN is an
// argument (integrators pass zero: the surface is taken as locally flat, docs/speed-accuracy.md
// "Filtered textures").
#include "glint/accel/ray.h"

namespace glint {

// dP/dx and dP/dy at a hit, on the surface's tangent plane.
struct SurfaceDifferential {
    Vec3d dpdx, dpdy;
};

// Transfer to a hit at distance t along the unit direction d, on the plane of unit normal n
// (Igehy §3.2, eq. 10–11): dP' = (dP + t·dD) + dt·D with dt = −((dP + t·dD)·N) / (D·N).
SurfaceDifferential transfer(const RayDifferential& ray, const Vec3d& d, double t, const Vec3d& n);

// Mirror reflection of unit d about unit n (r = d − 2(d·n)n) leaving from the hit `at`
// (Igehy §3.3, eq. 14–15): dR = dD − 2[(D·N)·dN + d(D·N)·N], d(D·N) = dD·N + D·dN.
RayDifferential reflect(const SurfaceDifferential& at, const RayDifferential& ray, const Vec3d& d,
                        const Vec3d& n, const Vec3d& dndx, const Vec3d& dndy);

// Refraction of unit d into unit t through unit n facing d's side, eta = n_i/n_t
// (Igehy §3.3, eq. 16–18): T = ηD − μN, μ = η(D·N) − (T·N), dT = η·dD − (μ·dN + dμ·N),
// dμ = (η − η²(D·N)/(T·N))·d(D·N).
RayDifferential refract(const SurfaceDifferential& at, const RayDifferential& ray, const Vec3d& d,
                        const Vec3d& t, const Vec3d& n, double eta, const Vec3d& dndx,
                        const Vec3d& dndy);

// The differentials of a ray a material scattered from unit d into unit `out` at a surface of
// unit normal n (facing d's side), with dN = 0: a ray on d's side of n is a mirror reflection
// (about the normal it implies, (out − d)/|out − d|), one through it a refraction whose η is
// the ratio of the tangential components (Snell), or `crossing_eta` at normal incidence.
RayDifferential scattered(const SurfaceDifferential& at, const RayDifferential& ray, const Vec3d& d,
                          const Vec3d& out, const Vec3d& n, double crossing_eta);

// du/dx, dv/dx, du/dy, dv/dy from dP/dx, dP/dy and the surface's ∂p/∂u, ∂p/∂v: the
// least-squares solution of dP = ∂p/∂u·du + ∂p/∂v·dv (pbrt-v4 §10.1.1,
// SurfaceInteraction::ComputeDifferentials). Zero when ∂p/∂u, ∂p/∂v are degenerate or the
// result is not finite.
struct UvDifferential {
    float dudx = 0.0f, dvdx = 0.0f, dudy = 0.0f, dvdy = 0.0f;
};
UvDifferential uv_differential(const SurfaceDifferential& at, const Vec3d& dpdu, const Vec3d& dpdv);

} // namespace glint
