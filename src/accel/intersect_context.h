#pragma once
// The Embree intersect context extended with the primitive a ray leaves from, which the user
// geometry callbacks use to reject self-hits exactly (Embree's documented way to pass per-ray
// data to callbacks: embed RTCIntersectContext as the first member).
#include <embree3/rtcore.h>

namespace glint::accel {

struct IntersectContext {
    RTCIntersectContext base; // must stay first
    unsigned skip_geom;
    unsigned skip_prim;
    unsigned skip_inst;
};

inline bool is_origin_primitive(const RTCIntersectContext* context, unsigned geom, unsigned prim) {
    const auto* ctx = reinterpret_cast<const IntersectContext*>(context);
    return ctx->skip_geom == geom && ctx->skip_prim == prim && ctx->skip_inst == context->instID[0];
}

} // namespace glint::accel
