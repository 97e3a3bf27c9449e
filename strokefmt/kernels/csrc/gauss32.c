/* A Gaussian blur of one float32 plane as scipy.ndimage.gaussian_filter computes it: along the columns, then
 * the rows, each pass in double from the plane's floats and rounded back to float, the symmetric kernel taken
 * centre * w[0] then (left + right) * w[j] from the outermost tap in; modes "mirror" (d c b | a b c d | c b a)
 * and "reflect" (d c b a | a b c d | d c b a).  Each band of rows on its own thread, both passes in one.  Each
 * output row is made from the input alone, so a caller that reads only some rows can ask for just those. */
#include <stdlib.h>
#include <string.h>

#include "imaging.h"
#include "kernels.h"

#define GAUSS_BAND_ROWS 16

typedef struct {
    const float *in;
    float *out;
    long h, w;
    const double *wy, *wx; /* radius + 1 weights each, the centre's first; a radius of 0 skips the pass */
    long ry, rx;
    int mirror;
    const uint8_t *rows; /* the rows to blur (the others are 0), or NULL for all */
} gauss_job;

static void gauss_band(void *arg, long band)
{
    const gauss_job *job = arg;
    long h = job->h, w = job->w, ry = job->ry, rx = job->rx;
    long y0 = band * GAUSS_BAND_ROWS, y1 = y0 + GAUSS_BAND_ROWS < h ? y0 + GAUSS_BAND_ROWS : h;
    double *acc = malloc(sizeof(double) * (size_t)w), *line = malloc(sizeof(double) * (size_t)(w + 2 * rx));
    if (!acc || !line)
        abort(); /* a few rows: nothing worth recovering */
    for (long y = y0; y < y1; y++) {
        if (job->rows && !job->rows[y]) {
            memset(job->out + y * w, 0, sizeof(float) * (size_t)w);
            continue;
        }
        const float *centre = job->in + y * w;
        for (long x = 0; x < w; x++)
            acc[x] = (double)centre[x] * job->wy[0];
        for (long j = ry; j >= 1 && ry > 0; j--) {
            const float *up = job->in + extended_index(y - j, h, job->mirror) * w;
            const float *down = job->in + extended_index(y + j, h, job->mirror) * w;
            for (long x = 0; x < w; x++)
                acc[x] += ((double)up[x] + (double)down[x]) * job->wy[j];
        }
        /* the column pass's floats, with the row's margins for the row pass */
        double *inner = line + rx;
        for (long x = 0; x < w; x++)
            inner[x] = ry > 0 ? (double)(float)acc[x] : (double)centre[x];
        for (long x = 1; x <= rx; x++) {
            line[rx - x] = inner[extended_index(-x, w, job->mirror)];
            inner[w - 1 + x] = inner[extended_index(w - 1 + x, w, job->mirror)];
        }
        float *out = job->out + y * w;
        if (rx == 0) {
            for (long x = 0; x < w; x++)
                out[x] = (float)inner[x];
            continue;
        }
        for (long x = 0; x < w; x++)
            acc[x] = inner[x] * job->wx[0];
        for (long j = rx; j >= 1; j--)
            for (long x = 0; x < w; x++)
                acc[x] += (inner[x - j] + inner[x + j]) * job->wx[j];
        for (long x = 0; x < w; x++)
            out[x] = (float)acc[x];
    }
    free(acc);
    free(line);
}

void gaussian_plane(const float *in, float *out, long h, long w, const double *wy, long ry, const double *wx,
                    long rx, int mirror, const uint8_t *rows, int threads)
{
    gauss_job job = {in, out, h, w, wy, wx, ry, rx, mirror, rows};
    run_parallel((h + GAUSS_BAND_ROWS - 1) / GAUSS_BAND_ROWS, threads, gauss_band, &job);
}
