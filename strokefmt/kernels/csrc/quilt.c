/* Guo's grounding layer (strokefmt/methods/guo/quilt.py): image quilting (Efros and Freeman 2001), every block
 * laid in order with the arithmetic numpy and scipy did it in before, so the ground keeps its bytes: the
 * overlap error summed by numpy's pairwise summation, the minimum-error boundary cut by dynamic programming
 * (first minimum on ties, as numpy's argmin), the seam softened by scipy 1.17's running mean of 3. */
#include <stdlib.h>
#include <string.h>

#include "imaging.h"
#include "pairwise.h"

/* The first index of the least of a[0 .. n). */
static long argmin(const double *a, long n, long stride)
{
    long best = 0;
    for (long i = 1; i < n; i++)
        if (a[i * stride] < a[best * stride])
            best = i;
    return best;
}

/* The least-error path down an error (rows x cols, row stride `stride`), one column a row, into path; cost
 * is rows x cols scratch. */
static void min_cut(const double *error, long rows, long cols, long rstride, long cstride, double *cost, long *path)
{
    for (long r = 0; r < rows; r++)
        for (long c = 0; c < cols; c++)
            cost[r * cols + c] = error[r * rstride + c * cstride];
    for (long r = 1; r < rows; r++)
        for (long c = 0; c < cols; c++) {
            const double *up = cost + (r - 1) * cols;
            double best = up[c];
            if (c > 0 && up[c - 1] < best)
                best = up[c - 1];
            if (c + 1 < cols && up[c + 1] < best)
                best = up[c + 1];
            cost[r * cols + c] += best;
        }
    path[rows - 1] = argmin(cost + (rows - 1) * cols, cols, 1);
    for (long r = rows - 2; r >= 0; r--) {
        long c = path[r + 1], lo = c - 1 > 0 ? c - 1 : 0, hi = c + 2 < cols ? c + 2 : cols;
        path[r] = lo + argmin(cost + r * cols + lo, hi - lo, 1);
    }
}

/* scipy's uniform_filter1d(line, 3, mode="nearest") of n items at stride `stride`, into out (stride 1). */
static void running_mean_3(const double *line, long n, long stride, double *out)
{
    double first = line[0], last = line[(n - 1) * stride];
#define EXT(i) ((i) == 0 ? first : ((i) == n + 1 ? last : line[((i) - 1) * stride]))
    double total = EXT(0) + EXT(1) + EXT(2);
    out[0] = total / 3.0;
    for (long i = 1; i < n; i++) {
        total += EXT(i + 2) - EXT(i - 1);
        out[i] = total / 3.0;
    }
#undef EXT
}

typedef struct {
    double *region, *terms, *error, *cost, *plain, *down, *weight, *column;
    long *path;
    char *known, *keep;
} scratch_t;

static void cut_and_soften(scratch_t *s, long block, long overlap, int left, int top)
{
    long n = block * block;
    memset(s->keep, 0, (size_t)n);
    if (left) {
        min_cut(s->error, block, overlap, block, 1, s->cost, s->path);
        for (long i = 0; i < block; i++)
            for (long j = 0; j < s->path[i] && j < block; j++)
                s->keep[i * block + j] = 1;
    }
    if (top) { /* the cut through the top overlap, along the columns */
        min_cut(s->error, block, overlap, 1, block, s->cost, s->path);
        for (long j = 0; j < block; j++)
            for (long i = 0; i < s->path[j] && i < block; i++)
                s->keep[i * block + j] = 1;
    }
    for (long i = 0; i < n; i++)
        s->plain[i] = (s->keep[i] && s->known[i]) ? 0.0 : 1.0;
    for (long c = 0; c < block; c++) {
        running_mean_3(s->plain + c, block, block, s->column);
        for (long r = 0; r < block; r++)
            s->down[r * block + c] = s->column[r];
    }
    for (long r = 0; r < block; r++)
        running_mean_3(s->down + r * block, block, 1, s->weight + r * block);
}

int quilt_blocks(const double *detail, long sh, long sw, const int64_t *origins, long nblocks,
                 const int64_t *draws, long candidates, double *out, long oh, long ow, long block, long overlap)
{
    long n = block * block;
    scratch_t s;
    s.region = malloc(sizeof(double) * (size_t)n * 3);
    s.terms = malloc(sizeof(double) * (size_t)n);
    s.error = malloc(sizeof(double) * (size_t)n);
    s.cost = malloc(sizeof(double) * (size_t)n);
    s.plain = malloc(sizeof(double) * (size_t)n);
    s.down = malloc(sizeof(double) * (size_t)n);
    s.weight = malloc(sizeof(double) * (size_t)n);
    s.column = malloc(sizeof(double) * (size_t)block);
    s.path = malloc(sizeof(long) * (size_t)block);
    s.known = malloc((size_t)n);
    s.keep = malloc((size_t)n);
    double *costs = malloc(sizeof(double) * (size_t)(candidates > 0 ? candidates : 1));
    char *laid = calloc((size_t)(oh * ow), 1);
    int ok = s.region && s.terms && s.error && s.cost && s.plain && s.down && s.weight && s.column && s.path
          && s.known && s.keep && costs && laid;
    for (long b = 0; ok && b < nblocks; b++) {
        long y = origins[2 * b], x = origins[2 * b + 1], any = 0;
        const int64_t *ys = draws + b * 2 * candidates, *xs = ys + candidates;
        for (long i = 0; i < block; i++)
            for (long j = 0; j < block; j++) {
                long o = (y + i) * ow + (x + j);
                s.known[i * block + j] = laid[o];
                any |= laid[o];
                for (int c = 0; c < 3; c++)
                    s.region[(i * block + j) * 3 + c] = out[o * 3 + c];
            }
        long k = 0;
        if (any) {
            for (long q = 0; q < candidates; q++) {
                for (long i = 0; i < block; i++)
                    for (long j = 0; j < block; j++) {
                        const double *d = detail + ((ys[q] + i) * sw + xs[q] + j) * 3, *r = s.region + (i * block + j) * 3;
                        double e = 0.0;
                        for (int c = 0; c < 3; c++) {
                            double t = d[c] - r[c];
                            e += t * t;
                        }
                        s.terms[i * block + j] = e * (s.known[i * block + j] ? 1.0 : 0.0);
                    }
                costs[q] = pairwise_sum(s.terms, n);
            }
            k = argmin(costs, candidates, 1);
        }
        const double *piece = detail + (ys[k] * sw + xs[k]) * 3;
        for (long i = 0; i < block; i++)
            for (long j = 0; j < block; j++) {
                const double *p = piece + (i * sw + j) * 3, *r = s.region + (i * block + j) * 3;
                double e = 0.0;
                for (int c = 0; c < 3; c++) {
                    double t = p[c] - r[c];
                    e += t * t;
                }
                s.error[i * block + j] = e;
            }
        cut_and_soften(&s, block, overlap, x > 0, y > 0);
        for (long i = 0; i < block; i++)
            for (long j = 0; j < block; j++) {
                long o = (y + i) * ow + (x + j);
                double wt = s.known[i * block + j] ? s.weight[i * block + j] : 1.0;
                const double *p = piece + (i * sw + j) * 3, *r = s.region + (i * block + j) * 3;
                for (int c = 0; c < 3; c++)
                    out[o * 3 + c] = wt * p[c] + (1.0 - wt) * r[c];
                laid[o] = 1;
            }
    }
    free(s.region), free(s.terms), free(s.error), free(s.cost), free(s.plain), free(s.down), free(s.weight);
    free(s.column), free(s.path), free(s.known), free(s.keep), free(costs), free(laid);
    return ok;
}
