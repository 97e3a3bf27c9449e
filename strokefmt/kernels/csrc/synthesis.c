/* Guo's direction synthesis (strokefmt/methods/guo/direction.py, synthesize): cells made in scan-line order,
 * each from the sample cell whose causal neighbourhood is nearest, one of those within the tolerance picked at
 * random.  The same floats as the numpy it replaces (each candidate's distance numpy's pairwise sum of its
 * terms) and the same draws from the same generator: numpy's Generator.integers(n), Lemire's bounded integers
 * on the bit generator's 32-bit outputs, so the generator is left where numpy would leave it. */
#include <math.h>
#include <stdlib.h>

#include "imaging.h"
#include "pairwise.h"

/* numpy's Generator.integers(n) for 1 <= n <= 2**32 */
static uint64_t bounded(bitgen_t *g, uint64_t n)
{
    uint64_t span = n - 1;
    if (span == 0)
        return 0;
    if (span == 0xFFFFFFFFULL)
        return g->next_uint32(g->state);
    uint32_t excl = (uint32_t)span + 1;
    uint64_t m = (uint64_t)g->next_uint32(g->state) * excl;
    uint32_t leftover = (uint32_t)m;
    if (leftover < excl) {
        uint32_t threshold = (UINT32_MAX - (uint32_t)span) % excl;
        while (leftover < threshold) {
            m = (uint64_t)g->next_uint32(g->state) * excl;
            leftover = (uint32_t)m;
        }
    }
    return m >> 32;
}

/* The distance of each candidate's neighbourhood to the known neighbours (known[k], values neigh[k]). */
static void distances(const synthesis_args *a, const int *known, const double *neigh, double *terms, double *d)
{
    for (long i = 0; i < a->n; i++) {
        long t = 0;
        for (long k = 0; k < a->k; k++) {
            if (!known[k])
                continue;
            for (int c = 0; c < 2; c++) {
                double diff = a->candidates[(i * a->k + k) * 2 + c] - neigh[2 * k + c];
                terms[t++] = isnan(diff) ? 4.0 : diff * diff;
            }
        }
        d[i] = pairwise_sum(terms, t);
    }
}

int synthesize_directions(const synthesis_args *a, bitgen_t *g, double *out)
{
    int *known = malloc(sizeof(int) * (size_t)a->k);
    double *neigh = malloc(sizeof(double) * 2 * (size_t)a->k), *terms = malloc(sizeof(double) * 2 * (size_t)a->k);
    double *d = malloc(sizeof(double) * (size_t)a->n);
    long *good = malloc(sizeof(long) * (size_t)a->n);
    int ok = known && neigh && terms && d && good;
    for (long y = 0; ok && y < a->rows; y++)
        for (long x = 0; x < a->cols; x++) {
            int any = 0;
            for (long k = 0; k < a->k; k++) {
                long yy = y + a->offsets[2 * k], xx = x + a->offsets[2 * k + 1];
                /* (the offsets are causal: a cell inside the grid before this one is made) */
                known[k] = yy >= 0 && yy < a->rows && xx >= 0 && xx < a->cols
                        && (yy < y || (yy == y && xx < x));
                if (known[k]) {
                    neigh[2 * k] = out[(yy * a->cols + xx) * 2];
                    neigh[2 * k + 1] = out[(yy * a->cols + xx) * 2 + 1];
                    any = 1;
                }
            }
            long pick;
            if (!any) {
                pick = (long)bounded(g, (uint64_t)a->n);
            } else {
                distances(a, known, neigh, terms, d);
                double least = d[0];
                for (long i = 1; i < a->n; i++)
                    least = d[i] < least ? d[i] : least;
                double limit = least * (1.0 + a->tolerance) + 1e-12;
                long count = 0;
                for (long i = 0; i < a->n; i++)
                    if (d[i] <= limit)
                        good[count++] = i;
                pick = good[bounded(g, (uint64_t)count)];
            }
            out[(y * a->cols + x) * 2] = a->sample[2 * pick];
            out[(y * a->cols + x) * 2 + 1] = a->sample[2 * pick + 1];
        }
    free(known);
    free(neigh);
    free(terms);
    free(d);
    free(good);
    return ok;
}
