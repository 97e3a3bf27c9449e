/* Box means of one plane as scipy.ndimage.uniform_filter computes them (scipy 1.17): along the columns, then
 * the rows, each line a running sum in double of the extended line (the first window summed from 0.0, then
 * each step adds the entering item less the leaving one), each output that sum over the size, stored in the
 * plane's type between the passes: float32 planes (mode "mirror"; the optical flow's window sums) and
 * float64 planes (either mode; the guided filter of Guo's fusion). */
#include <stdlib.h>

#include "imaging.h"
#include "kernels.h"

#define BOX_COLUMNS 256
#define BOX_ROWS 8

/* The column pass on BOX_COLUMNS columns at once, then the row pass on BOX_ROWS rows at once: each row's
 * running sum is its own chain of additions, and interleaving them keeps the adder busy (one row alone
 * waits on each addition's latency). */
#define BOX_PASSES(T, SUFFIX)                                                                                   \
    typedef struct {                                                                                            \
        const T *in;                                                                                            \
        T *tmp, *out;                                                                                           \
        long h, w, size;                                                                                        \
        int mirror;                                                                                             \
    } box_job_##SUFFIX;                                                                                         \
                                                                                                                \
    static void box_columns_##SUFFIX(void *arg, long chunk)                                                     \
    {                                                                                                           \
        const box_job_##SUFFIX *job = arg;                                                                      \
        long h = job->h, w = job->w, size = job->size, before = size / 2;                                       \
        long x0 = chunk * BOX_COLUMNS, x1 = x0 + BOX_COLUMNS < w ? x0 + BOX_COLUMNS : w;                         \
        double acc[BOX_COLUMNS];                                                                                \
        for (long x = x0; x < x1; x++)                                                                          \
            acc[x - x0] = 0.0;                                                                                  \
        for (long k = 0; k < size; k++) {                                                                       \
            const T *row = job->in + extended_index(k - before, h, job->mirror) * w;                            \
            for (long x = x0; x < x1; x++)                                                                      \
                acc[x - x0] += (double)row[x];                                                                  \
        }                                                                                                       \
        for (long x = x0; x < x1; x++)                                                                          \
            job->tmp[x] = (T)(acc[x - x0] / (double)size);                                                      \
        for (long y = 1; y < h; y++) {                                                                          \
            const T *enter = job->in + extended_index(y - 1 + size - before, h, job->mirror) * w;               \
            const T *leave = job->in + extended_index(y - 1 - before, h, job->mirror) * w;                      \
            for (long x = x0; x < x1; x++) {                                                                    \
                acc[x - x0] += (double)enter[x] - (double)leave[x];                                             \
                job->tmp[y * w + x] = (T)(acc[x - x0] / (double)size);                                          \
            }                                                                                                   \
        }                                                                                                       \
    }                                                                                                           \
                                                                                                                \
    static void box_rows_##SUFFIX(void *arg, long chunk)                                                        \
    {                                                                                                           \
        const box_job_##SUFFIX *job = arg;                                                                      \
        long w = job->w, size = job->size, before = size / 2;                                                   \
        long y0 = chunk * BOX_ROWS, rows = y0 + BOX_ROWS < job->h ? BOX_ROWS : job->h - y0;                      \
        const T *in = job->tmp + y0 * w;                                                                        \
        T *out = job->out + y0 * w;                                                                             \
        double acc[BOX_ROWS] = {0.0};                                                                           \
        for (long k = 0; k < size; k++) {                                                                       \
            long i = extended_index(k - before, w, job->mirror);                                                \
            for (long r = 0; r < rows; r++)                                                                     \
                acc[r] += (double)in[r * w + i];                                                                \
        }                                                                                                       \
        for (long r = 0; r < rows; r++)                                                                         \
            out[r * w] = (T)(acc[r] / (double)size);                                                            \
        for (long x = 1; x < w; x++) {                                                                          \
            long enter = extended_index(x - 1 + size - before, w, job->mirror);                                 \
            long leave = extended_index(x - 1 - before, w, job->mirror);                                        \
            for (long r = 0; r < rows; r++) {                                                                   \
                double entering = in[r * w + enter];                                                            \
                acc[r] += entering - (double)in[r * w + leave];                                                 \
                out[r * w + x] = (T)(acc[r] / (double)size);                                                    \
            }                                                                                                   \
        }                                                                                                       \
    }                                                                                                           \
                                                                                                                \
    static int box_##SUFFIX(const T *in, T *out, long h, long w, long size, int mirror, int threads)            \
    {                                                                                                           \
        T *tmp = malloc(sizeof(T) * (size_t)(h * w));                                                           \
        if (!tmp)                                                                                               \
            return 0;                                                                                           \
        box_job_##SUFFIX job = {in, tmp, out, h, w, size, mirror};                                              \
        run_parallel((w + BOX_COLUMNS - 1) / BOX_COLUMNS, threads, box_columns_##SUFFIX, &job);                 \
        run_parallel((h + BOX_ROWS - 1) / BOX_ROWS, threads, box_rows_##SUFFIX, &job);                          \
        free(tmp);                                                                                              \
        return 1;                                                                                               \
    }

BOX_PASSES(float, float)
BOX_PASSES(double, double)

int box_plane(const float *in, float *out, long h, long w, long size, int threads)
{
    return box_float(in, out, h, w, size, 1, threads);
}

int box_plane64(const double *in, double *out, long h, long w, long size, int mirror, int threads)
{
    return box_double(in, out, h, w, size, mirror, threads);
}
