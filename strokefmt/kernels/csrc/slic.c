/* SLIC superpixels (Achanta et al., "SLIC Superpixels Compared to State-of-the-art Superpixel Methods", TPAMI
 * 34(11), 2012) as scikit-image's slic() runs them, so that given the same colour planes the labels are the
 * same: each centre competes for the pixels within two grid steps of it, with the distance
 * spatial_weight (dy^2 + dx^2) + |colour difference|^2 and ties to the lower centre, for the full count of
 * iterations; then the connectivity pass.  The assignment runs by row bands on every core (each pixel still
 * meets the centres in order); the centre update sums each centre's pixels in raster order, as one pass. */
#include <float.h>
#include <stdlib.h>

#include "imaging.h"
#include "kernels.h"

#define SLIC_BAND_ROWS 16

typedef struct {
    const slic_args *a;
    const long *win; /* n x 4: rows [y0, y1), columns [x0, x1); y0 = y1 for a centre with no pixels */
    double *distance;
} slic_job;

/* A centre's window, as scikit-image computes it: the bounds in double, truncated. */
static void window(const slic_args *a, const double *centre, int alive, long *win)
{
    if (!alive) {
        win[0] = win[1] = win[2] = win[3] = 0;
        return;
    }
    double cy = centre[0], cx = centre[1];
    double y0 = cy - (double)(2 * a->step_y), x0 = cx - (double)(2 * a->step_x);
    double y1 = cy + (double)(2 * a->step_y) + 1.0, x1 = cx + (double)(2 * a->step_x) + 1.0;
    win[0] = clamp_long(y0 < 0.0 ? 0.0 : y0, 0, a->h);
    win[1] = clamp_long((double)a->h < y1 ? (double)a->h : y1, 0, a->h);
    win[2] = clamp_long(x0 < 0.0 ? 0.0 : x0, 0, a->w);
    win[3] = clamp_long((double)a->w < x1 ? (double)a->w : x1, 0, a->w);
}

/* One centre's claims on a row's columns [x0, x1): written without branches or aliasing so that it
 * vectorizes. */
static inline void claim_row(const double *c, int64_t k, double dy, double spatial_weight, long x0, long x1,
                             double *restrict dist, int64_t *restrict labels, const double *restrict p0,
                             const double *restrict p1, const double *restrict p2)
{
    const double cx = c[1], l = c[2], ca = c[3], cb = c[4];
    for (int x = (int)x0; x < (int)x1; x++) { /* int: its conversion to double vectorizes, a long's does not */
        double dx = cx - (double)x;
        dx *= dx;
        double d = (dy + dx) * spatial_weight, t, colour;
        t = p0[x] - l;
        colour = t * t;
        t = p1[x] - ca;
        colour += t * t;
        t = p2[x] - cb;
        colour += t * t;
        d += colour;
        double old = dist[x];
        int64_t better = -(int64_t)(old > d); /* all ones where this centre is nearer */
        dist[x] = old > d ? d : old;
        labels[x] = (labels[x] & ~better) | (k & better);
    }
}

__attribute__((target_clones("avx2", "default"))) static void assign_band(void *arg, long band)
{
    slic_job *job = arg;
    const slic_args *a = job->a;
    long r0 = band * SLIC_BAND_ROWS, r1 = r0 + SLIC_BAND_ROWS < a->h ? r0 + SLIC_BAND_ROWS : a->h;
    long hw = a->h * a->w;
    const double *p0 = a->planes, *p1 = p0 + hw, *p2 = p1 + hw;
    for (long i = r0 * a->w; i < r1 * a->w; i++)
        job->distance[i] = DBL_MAX;
    for (long k = 0; k < a->n; k++) {
        const long *win = job->win + 4 * k;
        long y0 = win[0] > r0 ? win[0] : r0, y1 = win[1] < r1 ? win[1] : r1;
        const double *c = a->seg + 5 * k;
        for (long y = y0; y < y1; y++) {
            double dy = c[0] - (double)y;
            long row = y * a->w;
            claim_row(c, k, dy * dy, a->spatial_weight, win[2], win[3], job->distance + row, a->labels + row,
                      p0 + row, p1 + row, p2 + row);
        }
    }
}

/* The centres as the means of their pixels; a centre left with none takes no more. */
static void update_centres(const slic_args *a, double *sums, long *counts, char *alive)
{
    long hw = a->h * a->w;
    for (long k = 0; k < 5 * a->n; k++)
        sums[k] = 0.0;
    for (long k = 0; k < a->n; k++)
        counts[k] = 0;
    for (long y = 0, i = 0; y < a->h; y++)
        for (long x = 0; x < a->w; x++, i++) {
            int64_t k = a->labels[i];
            if (k < 0)
                continue;
            double *s = sums + 5 * k;
            counts[k]++;
            s[0] += (double)y;
            s[1] += (double)x;
            s[2] += a->planes[i];
            s[3] += a->planes[hw + i];
            s[4] += a->planes[2 * hw + i];
        }
    for (long k = 0; k < a->n; k++) {
        alive[k] = alive[k] && counts[k] > 0;
        for (int c = 0; c < 5; c++)
            a->seg[5 * k + c] = alive[k] ? sums[5 * k + c] / (double)counts[k] : 0.0;
    }
}

int slic_kmeans(const slic_args *a, int threads)
{
    long hw = a->h * a->w;
    double *sums = malloc(sizeof(double) * 5 * (size_t)(a->n + 1));
    long *counts = malloc(sizeof(long) * (size_t)(a->n + 1)), *win = malloc(sizeof(long) * 4 * (size_t)(a->n + 1));
    char *alive = malloc((size_t)a->n + 1);
    int ok = sums && counts && win && alive;
    if (ok) {
        for (long i = 0; i < hw; i++)
            a->labels[i] = -1;
        for (long k = 0; k < a->n; k++)
            alive[k] = 1;
        for (long it = 0; it < a->iterations; it++) {
            for (long k = 0; k < a->n; k++)
                window(a, a->seg + 5 * k, alive[k], win + 4 * k);
            slic_job job = {a, win, a->distance};
            run_parallel((a->h + SLIC_BAND_ROWS - 1) / SLIC_BAND_ROWS, threads, assign_band, &job);
            if (it + 1 < a->iterations) /* the centres after the last assignment are never read */
                update_centres(a, sums, counts, alive);
        }
    }
    free(sums);
    free(counts);
    free(win);
    free(alive);
    return ok;
}

long slic_connect(const int64_t *labels, int64_t *out, long h, long w, long min_size, long max_size)
{
    long hw = h * w, next = 0;
    if (max_size < 1)
        max_size = 1;
    long *queue = malloc(sizeof(long) * (size_t)max_size);
    if (!queue)
        return -1;
    for (long i = 0; i < hw; i++)
        out[i] = -1;
    for (long i = 0; i < hw; i++) {
        if (labels[i] < 0 || out[i] >= 0)
            continue;
        int64_t label = labels[i], adjacent = next;
        long size = 1, visited = 0;
        out[i] = next;
        queue[0] = i;
        while (visited < size && size < max_size) {
            long p = queue[visited], y = p / w, x = p - y * w;
            /* the 4-neighbours in the order scikit-image visits them: right, left, down, up */
            long next_to[4] = {x + 1 < w ? p + 1 : -1, x > 0 ? p - 1 : -1, y + 1 < h ? p + w : -1, y > 0 ? p - w : -1};
            for (int dir = 0; dir < 4; dir++) {
                long q = next_to[dir];
                if (q < 0)
                    continue;
                if (labels[q] == label && out[q] == -1) {
                    out[q] = next;
                    queue[size++] = q;
                    if (size >= max_size)
                        break;
                } else if (out[q] > -1 && out[q] != next) {
                    adjacent = out[q];
                }
            }
            visited++;
        }
        if (size < min_size)
            for (long j = 0; j < size; j++)
                out[queue[j]] = adjacent;
        else
            next++;
    }
    free(queue);
    return next;
}
