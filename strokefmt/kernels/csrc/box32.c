/* A box mean of one float32 plane as scipy.ndimage.uniform_filter computes it (scipy 1.17, mode "mirror"):
 * along the columns, then the rows, each line a running sum in double of the extended line (the first window
 * summed from 0.0, then each step adds the entering item less the leaving one), each output that sum over
 * the size, rounded to float between the passes. */
#include <stdlib.h>

#include "imaging.h"
#include "kernels.h"

#define BOX_COLUMNS 256
#define BOX_ROWS 8

typedef struct {
    const float *in;
    float *tmp, *out;
    long h, w, size;
} box_job;

static void box_columns(void *arg, long chunk)
{
    const box_job *job = arg;
    long h = job->h, w = job->w, size = job->size, before = size / 2;
    long x0 = chunk * BOX_COLUMNS, x1 = x0 + BOX_COLUMNS < w ? x0 + BOX_COLUMNS : w;
    double acc[BOX_COLUMNS];
    for (long x = x0; x < x1; x++)
        acc[x - x0] = 0.0;
    for (long k = 0; k < size; k++) {
        const float *row = job->in + extended_index(k - before, h, 1) * w;
        for (long x = x0; x < x1; x++)
            acc[x - x0] += (double)row[x];
    }
    for (long x = x0; x < x1; x++)
        job->tmp[x] = (float)(acc[x - x0] / (double)size);
    for (long y = 1; y < h; y++) {
        const float *enter = job->in + extended_index(y - 1 + size - before, h, 1) * w;
        const float *leave = job->in + extended_index(y - 1 - before, h, 1) * w;
        for (long x = x0; x < x1; x++) {
            acc[x - x0] += (double)enter[x] - (double)leave[x];
            job->tmp[y * w + x] = (float)(acc[x - x0] / (double)size);
        }
    }
}

/* The row pass on BOX_ROWS rows at once: each row's running sum is its own chain of additions, and
 * interleaving them keeps the adder busy (one row alone waits on each addition's latency). */
static void box_rows(void *arg, long chunk)
{
    const box_job *job = arg;
    long w = job->w, size = job->size, before = size / 2;
    long y0 = chunk * BOX_ROWS, rows = y0 + BOX_ROWS < job->h ? BOX_ROWS : job->h - y0;
    const float *in = job->tmp + y0 * w;
    float *out = job->out + y0 * w;
    double acc[BOX_ROWS] = {0.0};
    for (long k = 0; k < size; k++) {
        long i = extended_index(k - before, w, 1);
        for (long r = 0; r < rows; r++)
            acc[r] += (double)in[r * w + i];
    }
    for (long r = 0; r < rows; r++)
        out[r * w] = (float)(acc[r] / (double)size);
    for (long x = 1; x < w; x++) {
        long enter = extended_index(x - 1 + size - before, w, 1), leave = extended_index(x - 1 - before, w, 1);
        for (long r = 0; r < rows; r++) {
            double entering = in[r * w + enter];
            acc[r] += entering - (double)in[r * w + leave];
            out[r * w + x] = (float)(acc[r] / (double)size);
        }
    }
}

int box_plane(const float *in, float *out, long h, long w, long size, int threads)
{
    float *tmp = malloc(sizeof(float) * (size_t)(h * w));
    if (!tmp)
        return 0;
    box_job job = {in, tmp, out, h, w, size};
    run_parallel((w + BOX_COLUMNS - 1) / BOX_COLUMNS, threads, box_columns, &job);
    run_parallel((h + BOX_ROWS - 1) / BOX_ROWS, threads, box_rows, &job);
    free(tmp);
    return 1;
}
