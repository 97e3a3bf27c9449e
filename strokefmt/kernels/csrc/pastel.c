/* Pastel, chalk and crayon (render/pastel.py, its numpy twin): a dry, opaque pigment that catches on the
 * paper's tooth.  The stroke's pressure (its alpha, falling off towards its sides and streaked along it as the
 * stick drags and smudges) meets the grain (paper.c): a pixel takes pigment where the pressure passes its
 * grain's depth, so a light stroke covers only the peaks and a heavy one fills the valleys too. */
#include <math.h>

#include "media.h"

/* M_P0.. of pastel: how much the tooth holds back (0: none), the soft part of the half width, the smudge's
 * streaks, the deposit's opacity, how sharply a grain takes pigment (the pressure's window about it). */
enum { P_TOOTH = M_P0, P_SOFT, P_SMUDGE, P_OPACITY, P_CATCH };
#define PASTEL_REACH 1.2 /* a full stroke's pressure over the deepest valley's: it fills the tooth */
#define PASTEL_SHEEN 0.16 /* the pigment on a peak is this much lighter than in a valley (it lies thicker, and
                             catches the light), so a full stroke still shows the paper */

void pastel_init(medium_brush *br)
{
    media_table(br, 0, SALT_STREAK, 0.6, 7.0);
}

static inline __attribute__((always_inline)) void pastel_chunk(const medium_brush *br, int n, const double *u,
                                                               const double *v, const double *inside,
                                                               double *restrict tone, double *restrict alpha,
                                                               const float *restrict paper)
{
    const double *m = br->m;
    double half = 0.5 * br->width, per_soft = 1.0 / (m[P_SOFT] > 1e-6 ? m[P_SOFT] : 1e-6);
    double per_window = 1.0 / (m[P_CATCH] > 1e-3 ? m[P_CATCH] : 1e-3);
    double tooth = m[P_TOOTH], smudge = m[P_SMUDGE], opacity = m[P_OPACITY];
    media_places at;
    media_place(br, n, u, v, inside, &at);
    media_noises(br, 0, n, &at);
    for (int i = 0; i < n; i++) {
        double depth = at.depth[i], streak = 2.0 * at.noise[0][i] - 1.0;
        double s = depth * per_soft; /* the pressure falls off over the soft part of the half width */
        s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
        double pressure = alpha[i] * (0.5 + 0.5 * s * s * (3.0 - 2.0 * s)) * (PASTEL_REACH + smudge * streak);
        double needs = tooth * (1.0 - (double)paper[i]); /* the pressure a grain needs: a peak least */
        double caught = (pressure - needs) * per_window + 0.5, keep = depth * half + 0.5;
        caught = caught < 0.0 ? 0.0 : (caught > 1.0 ? 1.0 : caught);
        keep = keep < 0.0 ? 0.0 : (keep > 1.0 ? 1.0 : keep);
        tone[i] = (1.0 + 0.04 * streak) * (1.0 + PASTEL_SHEEN * tooth * ((double)paper[i] - 0.5));
        alpha[i] = alpha[i] > 0.0 ? opacity * caught * keep : 0.0;
    }
}

__attribute__((target_clones("avx2", "default"))) void pastel_row(const medium_brush *br, long n, const double *u,
                                                                   const double *v, const double *inside,
                                                                   double *tone, double *alpha, const float *paper)
{
    for (long i = 0; i < n; i += MEDIUM_CHUNK)
        pastel_chunk(br, n - i < MEDIUM_CHUNK ? (int)(n - i) : MEDIUM_CHUNK, u + i, v + i, inside ? inside + i : NULL,
                     tone + i, alpha + i, paper + i);
}
