/* Strokes binned by row band: each band's list holds the strokes whose rows reach it, in painter's order, so
 * a band visits only its own strokes instead of scanning them all. */
#include <stdlib.h>

#include "kernels.h"

/* The bands [*b0, *b1] that the rows [y0, y1) of row ``r`` reach; 0 when it has no rows. */
static int bands_of(const double *r, int y0_col, int y1_col, long band_rows, long nbands, long *b0, long *b1)
{
    if (r[y1_col] <= r[y0_col])
        return 0;
    *b0 = r[y0_col] <= 0 ? 0 : (long)r[y0_col] / band_rows;
    *b1 = (long)(r[y1_col] - 1) / band_rows;
    if (*b1 >= nbands)
        *b1 = nbands - 1;
    return 1;
}

int make_bins(const double *rows, long stride, long n, int y0_col, int y1_col, long band_rows, long nbands,
              band_bins *out)
{
    out->start = calloc((size_t)nbands + 1, sizeof(long));
    out->items = NULL;
    if (!out->start)
        return 0;
    long b0, b1;
    for (long j = 0; j < n; j++)
        if (bands_of(rows + j * stride, y0_col, y1_col, band_rows, nbands, &b0, &b1))
            for (long b = b0; b <= b1; b++)
                out->start[b + 1]++;
    for (long b = 0; b < nbands; b++)
        out->start[b + 1] += out->start[b];
    out->items = malloc(((size_t)out->start[nbands] + 1) * sizeof(long));
    long *fill = malloc(((size_t)nbands + 1) * sizeof(long));
    if (!out->items || !fill) {
        free(fill);
        free_bins(out);
        return 0;
    }
    for (long b = 0; b < nbands; b++)
        fill[b] = out->start[b];
    for (long j = 0; j < n; j++)
        if (bands_of(rows + j * stride, y0_col, y1_col, band_rows, nbands, &b0, &b1))
            for (long b = b0; b <= b1; b++)
                out->items[fill[b]++] = j;
    free(fill);
    return 1;
}

void free_bins(band_bins *bins)
{
    free(bins->start);
    free(bins->items);
    bins->start = NULL;
    bins->items = NULL;
}

int run_binned(const double *rows, long stride, long n, int y0_col, int y1_col, long band_rows, long h, int threads,
               band_fn fn, void *job, band_bins *bins)
{
    long nbands = (h + band_rows - 1) / band_rows;
    if (!make_bins(rows, stride, n, y0_col, y1_col, band_rows, nbands, bins))
        return 0;
    run_parallel(nbands, threads, fn, job);
    free_bins(bins);
    return 1;
}
