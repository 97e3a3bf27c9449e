/* Watercolour (render/watercolor.py, its numpy twin), after Curtis et al., "Computer-Generated Watercolor"
 * (SIGGRAPH 1997) and Bousseau et al., "Interactive watercolor rendering with temporal coherence and
 * abstraction" (NPAR 2006, section 4): a transparent wash whose edge wanders a little (Bousseau's wobbling),
 * whose pigment gathers at that edge as it dries (Curtis's edge darkening, section 4.3.3), varies in a slow
 * flow across it (Bousseau's turbulence) and settles into the paper's valleys (granulation, Curtis 4.5). */
#include <math.h>

#include "media.h"

/* M_P0.. of a wash (watercolour's, and ink's, whose noises are a felt's: ink.c): the rim's extra density, its
 * width (over the half width), granulation, the second noise's strength (watercolour's flow, ink's lines), the
 * edge's wobble (over the half width, by the first noise). */
enum { W_EDGE = M_P0, W_RIM, W_GRAIN, W_FLOW, W_WOBBLE };

void watercolor_init(medium_brush *br)
{
    media_table(br, 0, SALT_WOBBLE, 2.5, 1.5);
    media_table(br, 1, SALT_FLOW, 1.2, 0.8);
}

static inline __attribute__((always_inline)) void wash_chunk(const medium_brush *br, int n, const double *u,
                                                                   const double *v, const double *inside,
                                                                   double *restrict tone, double *restrict alpha,
                                                                   const float *restrict paper)
{
    const double *m = br->m;
    double half = 0.5 * br->width, per_rim = 1.0 / (m[W_RIM] > 1e-6 ? m[W_RIM] : 1e-6);
    double edge_k = m[W_EDGE], flow_k = m[W_FLOW], grain_k = m[W_GRAIN], wobble_k = m[W_WOBBLE];
    media_places at;
    media_place(br, n, u, v, inside, &at);
    media_noises(br, 0, n, &at);
    media_noises(br, 1, n, &at);
    for (int i = 0; i < n; i++) {
        double depth = at.depth[i] - wobble_k * at.noise[0][i];
        double flow = 2.0 * at.noise[1][i] - 1.0, grain = 1.0 - 2.0 * (double)paper[i]; /* valleys gather more */
        double edge = 1.0 + edge_k * media_rim((depth > 0.0 ? depth : 0.0) * per_rim);
        tone[i] = edge * (1.0 + flow_k * flow) * (1.0 + grain_k * grain);
        double keep = depth * half + 0.5;
        alpha[i] *= keep < 0.0 ? 0.0 : (keep > 1.0 ? 1.0 : keep);
    }
}

__attribute__((target_clones("avx2", "default"))) void wash_row(const medium_brush *br, long n, const double *u,
                                                                 const double *v, const double *inside,
                                                                 double *tone, double *alpha, const float *paper)
{
    for (long i = 0; i < n; i += MEDIUM_CHUNK)
        wash_chunk(br, n - i < MEDIUM_CHUNK ? (int)(n - i) : MEDIUM_CHUNK, u + i, v + i, inside ? inside + i : NULL,
                         tone + i, alpha + i, paper + i);
}
