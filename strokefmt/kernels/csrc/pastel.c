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

void pastel_row(const medium_brush *br, long n, const double *u, const double *v, const double *inside,
                double *tone, double *alpha, const float *paper)
{
    const double *m = br->m;
    double half = 0.5 * br->width, widths = br->length / br->width, soft = m[P_SOFT] > 1e-6 ? m[P_SOFT] : 1e-6;
    double window = m[P_CATCH] > 1e-3 ? m[P_CATCH] : 1e-3;
    for (long i = 0; i < n; i++) {
        double uu = media_clip01(u[i]), vv = v[i] < -1.0 ? -1.0 : (v[i] > 1.0 ? 1.0 : v[i]);
        double along = uu * widths;
        double depth = media_depth(br, uu, vv, inside ? inside[i] : -1e30);
        double streak = 2.0 * media_noise2(br->seed ^ SALT_STREAK, along * 0.6, vv * 7.0) - 1.0;
        double pressure = alpha[i] * (0.5 + 0.5 * medium_step(0.0, soft, depth)) * (PASTEL_REACH + m[P_SMUDGE] * streak);
        double needs = m[P_TOOTH] * (1.0 - (double)paper[i]); /* the pressure a grain needs: a peak least */
        double caught = media_clip01((pressure - needs) / window + 0.5);
        tone[i] = 1.0 + 0.04 * streak;
        alpha[i] = m[P_OPACITY] * caught * media_clip01(depth * half + 0.5);
    }
}
