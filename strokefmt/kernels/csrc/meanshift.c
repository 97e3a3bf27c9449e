/* Guo's region segmentation (strokefmt/methods/guo/meanshift.py): mean shift with a flat kernel from given
 * seeds, as scikit-learn's _mean_shift_single_seed moves a seed, each seed on a thread; and every pixel to its
 * nearest mode in float32, by |c|^2 - 2 f.c as the matrix product computed it, each band of rows on a thread. */
#include <math.h>
#include <stdlib.h>

#include "imaging.h"
#include "kernels.h"

typedef struct {
    const double *points, *seeds;
    double *modes;
    int64_t *counts;
    long n, d, max_iterations;
    double bandwidth;
} shift_job;

/* One seed moved to the mean of the points within the bandwidth until it moves less than 1e-3 of it. */
static void shift_seed(void *arg, long s)
{
    const shift_job *job = arg;
    long n = job->n, d = job->d;
    double *mean = job->modes + s * d, *total = malloc(sizeof(double) * (size_t)d);
    if (!total)
        abort(); /* d doubles: nothing worth recovering */
    for (long c = 0; c < d; c++)
        mean[c] = job->seeds[s * d + c];
    int64_t count = 0;
    for (long done = 0;; done++) {
        long k = 0;
        for (long c = 0; c < d; c++)
            total[c] = 0.0;
        for (long j = 0; j < n; j++) {
            const double *p = job->points + j * d;
            double dist = 0.0;
            for (long c = 0; c < d; c++) {
                double t = p[c] - mean[c];
                dist += t * t;
            }
            if (sqrt(dist) <= job->bandwidth) {
                k++;
                for (long c = 0; c < d; c++)
                    total[c] += p[c];
            }
        }
        if (k == 0)
            break;
        double moved = 0.0;
        for (long c = 0; c < d; c++) {
            double value = total[c] / (double)k, t = value - mean[c];
            moved += t * t;
            mean[c] = value;
        }
        count = k;
        if (sqrt(moved) <= 1e-3 * job->bandwidth || done == job->max_iterations)
            break;
    }
    job->counts[s] = count;
    free(total);
}

void mean_shift_seeds(const double *points, long n, long d, const double *seeds, long nseeds, double bandwidth,
                      long max_iterations, double *modes, int64_t *counts, int threads)
{
    shift_job job = {points, seeds, modes, counts, n, d, max_iterations, bandwidth};
    run_parallel(nseeds, threads, shift_seed, &job);
}

typedef struct {
    const float *lab, *centres, *c2;
    int32_t *out;
    long h, w, m;
    float colour;
    double scale, hs;
} modes_job;

static void nearest_row(void *arg, long y)
{
    const modes_job *job = arg;
    float fy = (float)(((double)y + 0.5) * job->scale / job->hs);
    for (long x = 0; x < job->w; x++) {
        const float *px = job->lab + (y * job->w + x) * 3;
        float f0 = px[0] / job->colour, f1 = px[1] / job->colour, f2 = px[2] / job->colour;
        float fx = (float)(((double)x + 0.5) * job->scale / job->hs);
        float best = INFINITY;
        int32_t nearest = 0;
        for (long k = 0; k < job->m; k++) {
            const float *c = job->centres + k * 5;
            float dot = f0 * c[0] + f1 * c[1] + f2 * c[2] + fx * c[3] + fy * c[4];
            float dk = job->c2[k] - 2.0f * dot;
            if (dk < best) {
                best = dk;
                nearest = (int32_t)k;
            }
        }
        job->out[y * job->w + x] = nearest;
    }
}

void nearest_modes(const float *lab, long h, long w, const float *centres, const float *c2, long m, float colour,
                   double scale, double hs, int32_t *out, int threads)
{
    modes_job job = {lab, centres, c2, out, h, w, m, colour, scale, hs};
    run_parallel(h, threads, nearest_row, &job);
}
