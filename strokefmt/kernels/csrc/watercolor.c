/* Watercolour (render/watercolor.py, its numpy twin), after Curtis et al., "Computer-Generated Watercolor"
 * (SIGGRAPH 1997) and Bousseau et al., "Interactive watercolor rendering with temporal coherence and
 * abstraction" (NPAR 2006, section 4): a transparent wash whose edge wanders a little (Bousseau's wobbling),
 * whose pigment gathers at that edge as it dries (Curtis's edge darkening, section 4.3.3), varies in a slow
 * flow across it (Bousseau's turbulence) and settles into the paper's valleys (granulation, Curtis 4.5). */
#include <math.h>

#include "media.h"

/* M_P0.. of watercolour: the rim's extra density, its width (e-folding, over the half width), granulation,
 * flow, the edge's wobble (over the half width). */
enum { W_EDGE = M_P0, W_RIM, W_GRAIN, W_FLOW, W_WOBBLE };

void watercolor_row(const medium_brush *br, long n, const double *u, const double *v, const double *inside,
                    double *tone, double *alpha, const float *paper)
{
    const double *m = br->m;
    double half = 0.5 * br->width, widths = br->length / br->width, rim = m[W_RIM] > 1e-6 ? m[W_RIM] : 1e-6;
    for (long i = 0; i < n; i++) {
        double uu = media_clip01(u[i]), vv = v[i] < -1.0 ? -1.0 : (v[i] > 1.0 ? 1.0 : v[i]);
        double along = uu * widths;
        double wobble = m[W_WOBBLE] * media_noise2(br->seed ^ SALT_WOBBLE, along * 2.5, vv * 1.5);
        double depth = media_depth(br, uu, vv, inside ? inside[i] : -1e30) - wobble;
        double flow = 2.0 * media_noise2(br->seed ^ SALT_FLOW, along * 1.2, vv * 0.8) - 1.0;
        double grain = 1.0 - 2.0 * (double)paper[i]; /* the valleys (low grain) gather more */
        double edge = 1.0 + m[W_EDGE] * exp(-(depth > 0.0 ? depth : 0.0) / rim);
        tone[i] = edge * (1.0 + m[W_FLOW] * flow) * (1.0 + m[W_GRAIN] * grain);
        alpha[i] *= media_clip01(depth * half + 0.5);
    }
}
