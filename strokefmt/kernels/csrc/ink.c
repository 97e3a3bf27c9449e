/* Ink (render/ink.py, its numpy twin): a marker's or felt pen's transparent dye.  Two passes of one ink are
 * darker than one (its density adds, media.h), it pools a little at the mark's edge, which wanders by less than
 * a watercolour's, and the felt leaves faint lines along the stroke; it has no relief and hardly any grain. */
#include <math.h>

#include "media.h"

/* M_P0.. of ink: the pooled rim's extra density, its width (over the half width), grain, the felt's lines,
 * the edge's wobble. */
enum { I_POOL = M_P0, I_RIM, I_GRAIN, I_LINES, I_WOBBLE };

void ink_row(const medium_brush *br, long n, const double *u, const double *v, const double *inside, double *tone,
             double *alpha, const float *paper)
{
    const double *m = br->m;
    double half = 0.5 * br->width, widths = br->length / br->width, rim = m[I_RIM] > 1e-6 ? m[I_RIM] : 1e-6;
    for (long i = 0; i < n; i++) {
        double uu = media_clip01(u[i]), vv = v[i] < -1.0 ? -1.0 : (v[i] > 1.0 ? 1.0 : v[i]);
        double along = uu * widths;
        double wobble = m[I_WOBBLE] * media_noise2(br->seed ^ SALT_WOBBLE, along * 4.0, vv * 1.5);
        double depth = media_depth(br, uu, vv, inside ? inside[i] : -1e30) - wobble;
        double lines = 2.0 * media_noise2(br->seed ^ SALT_STREAK, along * 0.3, vv * 9.0) - 1.0;
        double pool = 1.0 + m[I_POOL] * exp(-(depth > 0.0 ? depth : 0.0) / rim);
        tone[i] = pool * (1.0 + m[I_LINES] * lines) * (1.0 + m[I_GRAIN] * (1.0 - 2.0 * (double)paper[i]));
        alpha[i] *= media_clip01(depth * half + 0.5);
    }
}
