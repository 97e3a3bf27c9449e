/* Bilinear samples as scipy.ndimage.map_coordinates takes them with order=1, mode="nearest": the weights
 * 1 - f and 1 - (1 - f) of each axis (f the coordinate's fraction), indices clamped to the image, and the four
 * taps summed row-major from 0.0 as value * row weight * column weight.  Each chunk of points on a thread. */
#include <math.h>
#include <stdlib.h>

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

/* A ground image laid over a canvas (compose.washed_canvas): each pixel of the rows x cols window the bilinear
 * sample of the premultiplied (gh, gw, 4) float image at (ys[r], xs[c]), exactly as bilinear_chunk takes it
 * (then rounded to float), laid "over" the canvas in floats as numpy's canvas *= 1 - g[3]; canvas += g does. */
typedef struct {
    const float *image;
    float *canvas;
    const double *ys;
    const long *ca, *cb;       /* each column's two taps (offsets of their pixels in a row)... */
    const double *wc0, *wc1;   /* ...and their weights: the same for every row */
    long gh, gw, rows, cols;
} ground_job;

#define GROUND_ROWS 16

static void ground_rows(void *arg, long chunk)
{
    const ground_job *job = arg;
    long r0 = chunk * GROUND_ROWS, r1 = r0 + GROUND_ROWS < job->rows ? r0 + GROUND_ROWS : job->rows;
    for (long r = r0; r < r1; r++) {
        long ra, rb;
        double wr0, wr1;
        taps(job->ys[r], job->gh, &ra, &rb, &wr0, &wr1);
        const float *top = job->image + ra * job->gw * 4, *bottom = job->image + rb * job->gw * 4;
        float *out = job->canvas + r * job->cols * 4;
        for (long c = 0; c < job->cols; c++) {
            long ca = job->ca[c], cb = job->cb[c];
            double wc0 = job->wc0[c], wc1 = job->wc1[c];
            float g[4];
            for (int ch = 0; ch < 4; ch++) {
                double t = 0.0;
                t += (double)top[ca + ch] * wr0 * wc0;
                t += (double)top[cb + ch] * wr0 * wc1;
                t += (double)bottom[ca + ch] * wr1 * wc0;
                t += (double)bottom[cb + ch] * wr1 * wc1;
                g[ch] = (float)t;
            }
            float keep = 1.0f - g[3], *px = out + c * 4;
            for (int ch = 0; ch < 4; ch++) {
                px[ch] = px[ch] * keep;
                px[ch] = px[ch] + g[ch];
            }
        }
    }
}

int ground_over(const float *image, long gh, long gw, const double *ys, const double *xs, float *canvas, long rows,
                long cols, int threads)
{
    long *ca = malloc(sizeof(long) * 2 * (size_t)cols);
    double *wc = malloc(sizeof(double) * 2 * (size_t)cols);
    if (!ca || !wc) {
        free(ca);
        free(wc);
        return 0;
    }
    for (long c = 0; c < cols; c++) {
        taps(xs[c], gw, ca + c, ca + cols + c, wc + c, wc + cols + c);
        ca[c] *= 4, ca[cols + c] *= 4;
    }
    ground_job job = {image, canvas, ys, ca, ca + cols, wc, wc + cols, gh, gw, rows, cols};
    run_parallel((rows + GROUND_ROWS - 1) / GROUND_ROWS, threads, ground_rows, &job);
    free(ca);
    free(wc);
    return 1;
}
