/* Ink (render/ink.py, its numpy twin): a marker's or felt pen's transparent dye.  Two passes of one ink are
 * darker than one (its density adds, media.h), it pools a little at the mark's edge, which wanders by less than
 * a watercolour's, and the felt leaves faint lines along the stroke; it has no relief and hardly any grain. */
#include <math.h>

#include "media.h"

/* M_P0.. of ink: the pooled rim's extra density, its width (over the half width), grain, the felt's lines,
 * the edge's wobble. */
enum { I_POOL = M_P0, I_RIM, I_GRAIN, I_LINES, I_WOBBLE };

void ink_init(medium_brush *br)
{
    media_table(br, 0, SALT_WOBBLE, 4.0, 1.5);
    media_table(br, 1, SALT_STREAK, 0.3, 9.0);
}

static inline __attribute__((always_inline)) void ink_chunk(const medium_brush *br, int n, const double *u,
                                                            const double *v, const double *inside,
                                                            double *restrict tone, double *restrict alpha,
                                                            const float *restrict paper)
{
    const double *m = br->m;
    double half = 0.5 * br->width, per_rim = 1.0 / (m[I_RIM] > 1e-6 ? m[I_RIM] : 1e-6);
    double pool_k = m[I_POOL], lines_k = m[I_LINES], grain_k = m[I_GRAIN], wobble_k = m[I_WOBBLE];
    media_places at;
    media_place(br, n, u, v, inside, &at);
    media_noises(br, 0, n, &at);
    media_noises(br, 1, n, &at);
    for (int i = 0; i < n; i++) {
        double depth = at.depth[i] - wobble_k * at.noise[0][i], lines = 2.0 * at.noise[1][i] - 1.0;
        double pool = 1.0 + pool_k * media_rim((depth > 0.0 ? depth : 0.0) * per_rim);
        tone[i] = pool * (1.0 + lines_k * lines) * (1.0 + grain_k * (1.0 - 2.0 * (double)paper[i]));
        double keep = depth * half + 0.5;
        alpha[i] *= keep < 0.0 ? 0.0 : (keep > 1.0 ? 1.0 : keep);
    }
}

__attribute__((target_clones("avx2", "default"))) void ink_row(const medium_brush *br, long n, const double *u,
                                                                const double *v, const double *inside, double *tone,
                                                                double *alpha, const float *paper)
{
    for (long i = 0; i < n; i += MEDIUM_CHUNK)
        ink_chunk(br, n - i < MEDIUM_CHUNK ? (int)(n - i) : MEDIUM_CHUNK, u + i, v + i, inside ? inside + i : NULL,
                  tone + i, alpha + i, paper + i);
}
