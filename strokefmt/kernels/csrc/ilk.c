/* One warp of iterative Lucas-Kanade (strokefmt/imaging/flow.py, _ilk_numpy), the same float32 operations
 * in the same order as its numpy: the moving image warped by the flow (the bilinear samples, clipped to its
 * range), numpy.gradient of that, the error image, the five products summed over the window (the box mean),
 * and each pixel's 2 x 2 system solved in closed form.  One pass over the plane for each step, in place of
 * a dozen numpy temporaries. */
#include <math.h>
#include <stdlib.h>

#include "imaging.h"
#include "kernels.h"

/* numpy.gradient of a plane along its rows (gr) and columns (gc), spacing 1, first-order edges */
static void gradient(const float *f, long h, long w, float *gr, float *gc)
{
    for (long y = 0; y < h; y++) {
        const float *above = f + (y == 0 ? 0 : y - 1) * w, *below = f + (y == h - 1 ? h - 1 : y + 1) * w;
        int edge = y == 0 || y == h - 1;
        float *out = gr + y * w;
        for (long x = 0; x < w; x++)
            out[x] = edge ? below[x] - above[x] : (below[x] - above[x]) / 2.0f;
    }
    for (long y = 0; y < h; y++) {
        const float *row = f + y * w;
        float *out = gc + y * w;
        out[0] = row[1] - row[0];
        for (long x = 1; x + 1 < w; x++)
            out[x] = (row[x + 1] - row[x - 1]) / 2.0f;
        out[w - 1] = row[w - 1] - row[w - 2];
    }
}

/* The moving image at each pixel plus its flow, clipped to the image's range, into warped (xs, ys scratch). */
static void warp(const float *moving, const float *flow, long h, long w, double *xs, double *ys, float *warped,
                 int threads)
{
    long n = h * w;
    float lo = moving[0], hi = moving[0];
    for (long i = 1; i < n; i++) {
        lo = moving[i] < lo ? moving[i] : lo;
        hi = moving[i] > hi ? moving[i] : hi;
    }
    for (long y = 0; y < h; y++)
        for (long x = 0; x < w; x++) {
            ys[y * w + x] = (double)(flow[y * w + x] + (float)y);
            xs[y * w + x] = (double)(flow[n + y * w + x] + (float)x);
        }
    bilinear_samples(moving, h, w, 1, 0, xs, ys, n, warped, threads);
    for (long i = 0; i < n; i++)
        warped[i] = warped[i] < lo ? lo : (warped[i] > hi ? hi : warped[i]);
}

int ilk_warp(const float *reference, const float *moving, float *flow, long h, long w, long radius, int threads)
{
    long n = h * w, size = 2 * radius + 1;
    double *coords = malloc(sizeof(double) * 2 * (size_t)n);
    float *work = malloc(sizeof(float) * 13 * (size_t)n);
    int ok = coords && work;
    if (ok) {
        float *warped = work, *gr = work + n, *gc = work + 2 * n, *products = work + 3 * n, *sums = work + 8 * n;
        warp(moving, flow, h, w, coords, coords + n, warped, threads);
        gradient(warped, h, w, gr, gc);
        for (long i = 0; i < n; i++) {
            float error = gr[i] * flow[i] + gc[i] * flow[n + i] + reference[i] - warped[i];
            products[i] = gr[i] * gr[i];
            products[n + i] = gr[i] * gc[i];
            products[2 * n + i] = gc[i] * gc[i];
            products[3 * n + i] = gr[i] * error;
            products[4 * n + i] = gc[i] * error;
        }
        for (int k = 0; k < 5 && ok; k++)
            ok = box_plane(products + k * n, sums + k * n, h, w, size, threads);
        for (long i = 0; ok && i < n; i++) {
            float a00 = sums[i], a01 = sums[n + i], a11 = sums[2 * n + i], b0 = sums[3 * n + i], b1 = sums[4 * n + i];
            float det = a00 * a11 - a01 * a01;
            int solvable = fabsf(det) >= 1e-14f; /* badly conditioned windows get no flow, as scikit-image's */
            float safe = solvable ? det : 1.0f;
            flow[i] = solvable ? (a11 * b0 - a01 * b1) / safe : 0.0f;
            flow[n + i] = solvable ? (a00 * b1 - a01 * b0) / safe : 0.0f;
        }
    }
    free(coords);
    free(work);
    return ok;
}
