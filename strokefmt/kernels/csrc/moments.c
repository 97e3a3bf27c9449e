/* The sums behind Kasao and Miyata's Table 1 (strokefmt/imaging/moments.py), one pass each over a label image.
 * Each label's sums are taken in raster order, the order numpy.bincount adds its weights in, so the results are
 * the same doubles; the per-label arithmetic around them stays in numpy. */
#include <math.h>

#include "imaging.h"

void label_sums(const int64_t *labels, long h, long w, long n, double *sums)
{
    for (long k = 0; k < 3 * n; k++)
        sums[k] = 0.0;
    for (long y = 0, i = 0; y < h; y++)
        for (long x = 0; x < w; x++, i++) {
            double *s = sums + 3 * labels[i];
            s[0] += 1.0;
            s[1] += (double)x + 0.5;
            s[2] += (double)y + 0.5;
        }
}

void label_spread(const int64_t *labels, long h, long w, long n, const double *cx, const double *cy,
                  const double *colour, double *out)
{
    for (long k = 0; k < 6 * n; k++)
        out[k] = 0.0;
    for (long y = 0, i = 0; y < h; y++)
        for (long x = 0; x < w; x++, i++) {
            int64_t k = labels[i];
            double dx = ((double)x + 0.5) - cx[k], dy = ((double)y + 0.5) - cy[k], *s = out + 6 * k;
            s[0] += dx * dx;
            s[1] += dy * dy;
            s[2] += dx * dy;
            s[3] += colour[3 * i];
            s[4] += colour[3 * i + 1];
            s[5] += colour[3 * i + 2];
        }
}

void label_parts(const int64_t *labels, long h, long w, long n, const double *cx, const double *cy,
                 const double *u1, const double *u2, const double *cut, double *out)
{
    for (long k = 0; k < 3 * n; k++) {
        double *s = out + 5 * k;
        s[0] = s[1] = s[2] = 0.0;
        s[3] = -INFINITY;
        s[4] = INFINITY;
    }
    for (long y = 0, i = 0; y < h; y++)
        for (long x = 0; x < w; x++, i++) {
            int64_t k = labels[i];
            double px = (double)x + 0.5, py = (double)y + 0.5;
            double t = (px - cx[k]) * u1[k] + (py - cy[k]) * u2[k];
            int part = t > cut[k] ? 0 : (t < -cut[k] ? 2 : 1);
            double *s = out + 5 * (3 * k + part);
            s[0] += 1.0;
            s[1] += px;
            s[2] += py;
            if (t > s[3])
                s[3] = t;
            if (t < s[4])
                s[4] = t;
        }
}
