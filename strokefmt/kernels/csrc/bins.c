/* Strokes binned by row band: each band's list holds the strokes whose rows reach it, in painter's order, so
 * a band visits only its own strokes instead of scanning them all. */
#include <stdlib.h>

#include "kernels.h"

static long first_band(double y0, long band_rows) { return y0 <= 0 ? 0 : (long)y0 / band_rows; }

int make_bins(const double *rows, long stride, long n, int y0_col, int y1_col, long band_rows, long nbands,
              band_bins *out)
{
    out->start = calloc((size_t)nbands + 1, sizeof(long));
    out->items = NULL;
    if (!out->start)
        return 0;
    for (long j = 0; j < n; j++) {
        const double *r = rows + j * stride;
        if (r[y1_col] <= r[y0_col])
            continue;
        long b1 = (long)(r[y1_col] - 1) / band_rows;
        for (long b = first_band(r[y0_col], band_rows); b <= b1 && b < nbands; b++)
            out->start[b + 1]++;
    }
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
    for (long j = 0; j < n; j++) {
        const double *r = rows + j * stride;
        if (r[y1_col] <= r[y0_col])
            continue;
        long b1 = (long)(r[y1_col] - 1) / band_rows;
        for (long b = first_band(r[y0_col], band_rows); b <= b1 && b < nbands; b++)
            out->items[fill[b]++] = j;
    }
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
