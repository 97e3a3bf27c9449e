/* Guo's direction field (strokefmt/methods/guo/direction.py): the compass operator of Maxwell and Brubaker on a
 * grid of cells.  In a disc of the radius about each sampled point, split by the diameter at each orientation,
 * the Gaussian-weighted histograms of the quantized colours of the two halves are compared by the chi-squared
 * distance; a cell takes the orientation of its strongest point and diameter, refined between orientations by
 * the vertex of a parabola.  Each cell on a thread. */
#include <math.h>
#include <stdlib.h>

#include "imaging.h"
#include "kernels.h"

typedef struct {
    const int32_t *labels;
    long H, W, x0, y0, cell, rows, cols, stride, orientations, bins;
    double radius;
    const double *ct, *st;
    double *angles, *responses;
} compass_job;

static double chi_squared(const double *left, const double *right, long bins)
{
    double sl = 0.0, sr = 0.0, chi = 0.0;
    for (long b = 0; b < bins; b++) {
        sl += left[b];
        sr += right[b];
    }
    if (!(sl > 0 && sr > 0))
        return 0.0;
    for (long b = 0; b < bins; b++) {
        double p = left[b] / sl, q = right[b] / sr;
        if (p + q > 0) {
            double t = p - q;
            chi += t * t / (p + q);
        }
    }
    return chi;
}

static void compass_cell(void *arg, long k)
{
    const compass_job *job = arg;
    long gy = k / job->cols, gx = k % job->cols, r = (long)ceil(job->radius), n_or = job->orientations;
    double sigma = job->radius / 2.0, best = -1.0, best_t = 0.0;
    double *left = malloc(sizeof(double) * (size_t)job->bins), *right = malloc(sizeof(double) * (size_t)job->bins);
    double *chis = malloc(sizeof(double) * (size_t)n_or);
    if (!left || !right || !chis)
        abort(); /* a few histograms: nothing worth recovering */
    for (long py = job->y0 + gy * job->cell; py < job->y0 + (gy + 1) * job->cell; py += job->stride)
        for (long px = job->x0 + gx * job->cell; px < job->x0 + (gx + 1) * job->cell; px += job->stride) {
            for (long o = 0; o < n_or; o++) {
                for (long b = 0; b < job->bins; b++)
                    left[b] = right[b] = 0.0;
                for (long dy = -r; dy <= r; dy++) {
                    long yy = py + dy;
                    if (yy < 0 || yy >= job->H)
                        continue;
                    for (long dx = -r; dx <= r; dx++) {
                        long xx = px + dx, d2 = dx * dx + dy * dy;
                        if (xx < 0 || xx >= job->W || (double)d2 > job->radius * job->radius || d2 == 0)
                            continue;
                        double wgt = exp((double)(-d2) / (2 * sigma * sigma));
                        double side = job->ct[o] * (double)(-dy) - job->st[o] * (double)dx;
                        int32_t label = job->labels[yy * job->W + xx];
                        if (side > 0)
                            left[label] += wgt;
                        else if (side < 0)
                            right[label] += wgt;
                    }
                }
                chis[o] = chi_squared(left, right, job->bins);
            }
            for (long o = 0; o < n_or; o++)
                if (chis[o] > best) {
                    double a = chis[(o + n_or - 1) % n_or], c = chis[(o + 1) % n_or];
                    double denom = a - 2 * chis[o] + c;
                    double shift = denom < 0 ? 0.5 * (a - c) / denom : 0.0;
                    best = chis[o];
                    best_t = ((double)o + shift) * M_PI / (double)n_or;
                }
        }
    job->angles[k] = best_t;
    job->responses[k] = (best > 0.0 ? best : 0.0) / 2.0;
    free(left);
    free(right);
    free(chis);
}

void compass_grid(const int32_t *labels, long H, long W, long x0, long y0, long cell, long rows, long cols,
                  long stride, double radius, const double *ct, const double *st, long orientations, long bins,
                  double *angles, double *responses, int threads)
{
    compass_job job = {labels, H, W, x0, y0, cell, rows, cols, stride, orientations, bins, radius, ct, st, angles,
                       responses};
    run_parallel(rows * cols, threads, compass_cell, &job);
}
