/* SLIC's pre-blur (imaging/slic.py): scikit-image blurs its (1, h, w, 3) image with scipy.ndimage's
 * gaussian_filter over the first three axes, mode "reflect".  This computes the same doubles: scipy's
 * correlation of a symmetric kernel, centre * w[0] then (left + right) * w[j] from the outermost tap in,
 * along the size-1 axis, then the columns, then the rows; each row band on its own thread, out as three
 * planes, scaled by `scale` (1 / compactness) as scikit-image scales it after. */
#include <stdlib.h>

#include "imaging.h"
#include "kernels.h"

#define BLUR_BAND_ROWS 16

typedef struct {
    const double *lab; /* h x w x 3 */
    double *planes;    /* 3 x h x w */
    const double *weights; /* radius + 1: the centre's, then outwards */
    long h, w, radius;
    double scale;
} blur_job;

/* out[x] = the symmetric correlation of the taps at(x, -r) .. at(x, r) for x in [0, n), in scipy's order per
 * point (centre * w[0], then (left + right) * w[j] from j = r down to 1), taken a tap at a time over the
 * whole line so that it vectorizes. */
#define SYMMETRIC_LINE(out, n, at, wt, r)                                   \
    do {                                                                    \
        for (long x = 0; x < (n); x++)                                      \
            out[x] = (at(x, 0)) * wt[0];                                    \
        for (long j = (r); j >= 1; j--)                                     \
            for (long x = 0; x < (n); x++)                                  \
                out[x] += ((at(x, -j)) + (at(x, j))) * wt[j];               \
    } while (0)

/* Rows y0 - r .. y1 + r - 1 (reflected) of channel c after the depth pass, into depth (rows x w); scratch
 * holds a row of the channel. */
static void depth_rows(const blur_job *job, int c, long y0, long y1, double *depth, double *scratch)
{
    long w = job->w, r = job->radius;
    for (long y = y0 - r, row = 0; y < y1 + r; y++, row++) {
        const double *src = job->lab + extended_index(y, job->h, 0) * w * 3 + c;
        double *out = depth + row * w;
        for (long x = 0; x < w; x++)
            scratch[x] = src[3 * x];
#define AT_SAME(x, j) scratch[x]
        SYMMETRIC_LINE(out, w, AT_SAME, job->weights, r);
#undef AT_SAME
    }
}

static void blur_band(void *arg, long band)
{
    const blur_job *job = arg;
    long h = job->h, w = job->w, r = job->radius, hw = h * w;
    long y0 = band * BLUR_BAND_ROWS, y1 = y0 + BLUR_BAND_ROWS < h ? y0 + BLUR_BAND_ROWS : h;
    double *depth = malloc(sizeof(double) * (size_t)((y1 - y0 + 2 * r) * w));
    double *line = malloc(sizeof(double) * (size_t)(w + 2 * r)), *scratch = malloc(sizeof(double) * (size_t)w);
    if (!depth || !line || !scratch)
        abort(); /* a band's rows: nothing worth recovering */
    for (int c = 0; c < 3; c++) {
        depth_rows(job, c, y0, y1, depth, scratch);
        for (long y = y0; y < y1; y++) {
            const double *centre = depth + (y - y0 + r) * w;
            double *inner = line + r, *out = job->planes + c * hw + y * w;
#define AT_ROW(x, j) centre[(j) * w + (x)]
            SYMMETRIC_LINE(inner, w, AT_ROW, job->weights, r);
#undef AT_ROW
            for (long x = 1; x <= r; x++) { /* the reflected margins */
                line[r - x] = inner[extended_index(-x, w, 0)];
                inner[w - 1 + x] = inner[extended_index(w - 1 + x, w, 0)];
            }
#define AT_LINE(x, j) inner[(x) + (j)]
            SYMMETRIC_LINE(out, w, AT_LINE, job->weights, r);
#undef AT_LINE
            for (long x = 0; x < w; x++)
                out[x] *= job->scale;
        }
    }
    free(depth);
    free(line);
    free(scratch);
}

void blur_planes(const double *lab, double *planes, long h, long w, const double *weights, long radius,
                 double scale, int threads)
{
    blur_job job = {lab, planes, weights, h, w, radius, scale};
    run_parallel((h + BLUR_BAND_ROWS - 1) / BLUR_BAND_ROWS, threads, blur_band, &job);
}
