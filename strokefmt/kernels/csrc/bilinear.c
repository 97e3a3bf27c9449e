/* Bilinear samples as scipy.ndimage.map_coordinates takes them with order=1, mode="nearest": the weights
 * 1 - f and 1 - (1 - f) of each axis (f the coordinate's fraction), indices clamped to the image, and the four
 * taps summed row-major from 0.0 as value * row weight * column weight.  Each chunk of points on a thread. */
#include <math.h>

#include "imaging.h"
#include "kernels.h"

#define BILINEAR_CHUNK 4096

typedef struct {
    const void *image; /* h x w x channels */
    void *out;         /* n x channels */
    const double *xs, *ys;
    long h, w, channels, n;
    int is_double;
} bilinear_job;

/* The first tap, the weights of the two and the two (clamped) indices along an axis of length len. */
static inline void taps(double coordinate, long len, long *i0, long *i1, double *w0, double *w1)
{
    double start = floor(coordinate);
    long first = clamp_long(start, -2, len + 1);
    *w0 = 1.0 - (coordinate - start);
    *w1 = 1.0 - *w0;
    *i0 = first < 0 ? 0 : (first > len - 1 ? len - 1 : first);
    *i1 = first + 1 < 0 ? 0 : (first + 1 > len - 1 ? len - 1 : first + 1);
}

static inline double at(const bilinear_job *job, long r, long c, long ch)
{
    long i = (r * job->w + c) * job->channels + ch;
    return job->is_double ? ((const double *)job->image)[i] : (double)((const float *)job->image)[i];
}

static void bilinear_chunk(void *arg, long chunk)
{
    const bilinear_job *job = arg;
    long i0 = chunk * BILINEAR_CHUNK, i1 = i0 + BILINEAR_CHUNK < job->n ? i0 + BILINEAR_CHUNK : job->n;
    for (long i = i0; i < i1; i++) {
        long ra, rb, ca, cb;
        double wr0, wr1, wc0, wc1;
        taps(job->ys[i], job->h, &ra, &rb, &wr0, &wr1);
        taps(job->xs[i], job->w, &ca, &cb, &wc0, &wc1);
        for (long ch = 0; ch < job->channels; ch++) {
            double t = 0.0;
            t += at(job, ra, ca, ch) * wr0 * wc0;
            t += at(job, ra, cb, ch) * wr0 * wc1;
            t += at(job, rb, ca, ch) * wr1 * wc0;
            t += at(job, rb, cb, ch) * wr1 * wc1;
            if (job->is_double)
                ((double *)job->out)[i * job->channels + ch] = t;
            else
                ((float *)job->out)[i * job->channels + ch] = (float)t;
        }
    }
}

void bilinear_samples(const void *image, long h, long w, long channels, int is_double, const double *xs,
                      const double *ys, long n, void *out, int threads)
{
    bilinear_job job = {image, out, xs, ys, h, w, channels, n, is_double};
    run_parallel((n + BILINEAR_CHUNK - 1) / BILINEAR_CHUNK, threads, bilinear_chunk, &job);
}
