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
    const double *ct, *st;
    double *angles, *responses;
    /* the disc's taps, row by row: offsets, Gaussian weights, and the side of each orientation's diameter each
     * falls on (+1 left, -1 right, 0 on it), made once for every point */
    long taps;
    const long *dy, *dx;
    const double *weight;
    const signed char *side; /* orientations x taps */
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

/* The chi-squared distance of each orientation's two half-discs about (px, py), into chis. */
static void point_distances(const compass_job *job, long px, long py, int32_t *labels, double *left, double *right,
                            double *chis)
{
    for (long t = 0; t < job->taps; t++) {
        long yy = py + job->dy[t], xx = px + job->dx[t];
        labels[t] = yy < 0 || yy >= job->H || xx < 0 || xx >= job->W ? -1 : job->labels[yy * job->W + xx];
    }
    for (long o = 0; o < job->orientations; o++) {
        const signed char *side = job->side + o * job->taps;
        for (long b = 0; b < job->bins; b++)
            left[b] = right[b] = 0.0;
        for (long t = 0; t < job->taps; t++) {
            if (labels[t] < 0)
                continue;
            if (side[t] > 0)
                left[labels[t]] += job->weight[t];
            else if (side[t] < 0)
                right[labels[t]] += job->weight[t];
        }
        chis[o] = chi_squared(left, right, job->bins);
    }
}

static void compass_cell(void *arg, long k)
{
    const compass_job *job = arg;
    long gy = k / job->cols, gx = k % job->cols, n_or = job->orientations;
    double best = -1.0, best_t = 0.0;
    double *left = malloc(sizeof(double) * (size_t)job->bins), *right = malloc(sizeof(double) * (size_t)job->bins);
    double *chis = malloc(sizeof(double) * (size_t)n_or);
    int32_t *labels = malloc(sizeof(int32_t) * (size_t)(job->taps > 0 ? job->taps : 1));
    if (!left || !right || !chis || !labels)
        abort(); /* a few histograms: nothing worth recovering */
    for (long py = job->y0 + gy * job->cell; py < job->y0 + (gy + 1) * job->cell; py += job->stride)
        for (long px = job->x0 + gx * job->cell; px < job->x0 + (gx + 1) * job->cell; px += job->stride) {
            point_distances(job, px, py, labels, left, right, chis);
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
    free(labels);
}

int compass_grid(const int32_t *labels, long H, long W, long x0, long y0, long cell, long rows, long cols,
                 long stride, double radius, const double *ct, const double *st, long orientations, long bins,
                 double *angles, double *responses, int threads)
{
    long r = (long)ceil(radius), span = 2 * r + 1, taps = 0;
    double sigma = radius / 2.0;
    long *dy = malloc(sizeof(long) * (size_t)(span * span)), *dx = malloc(sizeof(long) * (size_t)(span * span));
    double *weight = malloc(sizeof(double) * (size_t)(span * span));
    signed char *side = malloc((size_t)(span * span * (orientations > 0 ? orientations : 1)));
    int ok = dy && dx && weight && side;
    for (long y = -r; ok && y <= r; y++)
        for (long x = -r; x <= r; x++) {
            long d2 = x * x + y * y;
            if ((double)d2 > radius * radius || d2 == 0)
                continue;
            dy[taps] = y;
            dx[taps] = x;
            weight[taps++] = exp((double)(-d2) / (2 * sigma * sigma));
        }
    for (long o = 0; ok && o < orientations; o++)
        for (long t = 0; t < taps; t++) {
            double s = ct[o] * (double)(-dy[t]) - st[o] * (double)dx[t];
            side[o * taps + t] = s > 0 ? 1 : (s < 0 ? -1 : 0);
        }
    if (ok) {
        compass_job job = {labels, H, W, x0, y0, cell, rows, cols, stride, orientations, bins, ct, st, angles,
                           responses, taps, dy, dx, weight, side};
        run_parallel(rows * cols, threads, compass_cell, &job);
    }
    free(dy);
    free(dx);
    free(weight);
    free(side);
    return ok;
}
