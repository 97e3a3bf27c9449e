/* The light on a medium's paint (strokefmt/render/impasto.py, `finish`, its numpy twin): the slope of the
 * height field by central differences (the edges clamped), Lambert's term to first order in the slope over
 * its value on flat paint, and a Blinn-Phong gloss less its value on flat paint, on the premultiplied canvas,
 * a row a band. */
#include <math.h>

#include "kernels.h"

/* x^n for x in [0, 1]: by squaring for a whole n up to 64 (the gloss's exponent; pow costs as much as the rest
 * of a pixel), else pow. */
static inline double power(double x, double n)
{
    if (n != floor(n) || n < 0.0 || n > 64.0)
        return pow(x, n);
    double out = 1.0;
    for (unsigned k = (unsigned)n; k; k >>= 1, x *= x)
        if (k & 1u)
            out *= x;
    return out;
}

void light_band(void *arg, long row)
{
    const light_job *job = arg;
    const double *q = job->q;
    long w = job->w, up = row > 0 ? row - 1 : 0, down = row + 1 < job->h ? row + 1 : job->h - 1;
    const float *hr = job->height + row * w, *hu = job->height + up * w, *hd = job->height + down * w;
    float *px = job->canvas + row * w * 4;
    for (long x = 0; x < w; x++, px += 4) {
        long left = x > 0 ? x - 1 : 0, right = x + 1 < w ? x + 1 : w - 1;
        double gx = ((double)hr[right] - (double)hr[left]) * 0.5 * q[L_RELIEF];
        double gy = ((double)hd[x] - (double)hu[x]) * 0.5 * q[L_RELIEF];
        double light = 1.0 + (-gx * q[L_LX] - gy * q[L_LY]) / q[L_LZ];
        light = light < 0.0 ? 0.0 : (light > 2.0 ? 2.0 : light);
        double norm = sqrt(gx * gx + gy * gy + 1.0);
        double facing = (-gx * q[L_HX] - gy * q[L_HY] + q[L_HZ]) / norm;
        facing = facing < 0.0 ? 0.0 : (facing > 1.0 ? 1.0 : facing);
        double shine = power(facing, q[L_SHININESS]) - q[L_FLAT_SHINE];
        double gloss = q[L_GLOSS] * (shine > 0.0 ? shine : 0.0) * px[3];
        for (int k = 0; k < 3; k++)
            px[k] = (float)(px[k] * light + gloss);
    }
}
