/* Filled polygons (the `fill` brush, spec 1.7), drawn in path bands as the path strokes are (paths.c): each
 * row inside by its crossings, its coverage clip(0.5 - d, 0, 1) from the distance to the outline near an edge. */
#include <stdlib.h>
#include <string.h>
#include <math.h>

#include "kernels.h"

/* Filled polygons (the `fill` brush, spec 1.7): the corners are a path's points, joined by straight edges;
 * coverage clip(0.5 - d, 0, 1) from the signed distance to the outline (inside by the even-odd rule). */
static double polygon_distance(const double *pts, long k, double x, double y, double sx, double sy)
{
    double best = 1e300;
    int inside = 0;
    for (long i = 0, j = k - 1; i < k; j = i++) {
        double xi = pts[i * V_COUNT + V_X] - sx, yi = pts[i * V_COUNT + V_Y] - sy;
        double xj = pts[j * V_COUNT + V_X] - sx, yj = pts[j * V_COUNT + V_Y] - sy;
        if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi)
            inside = !inside;
        double vx = xj - xi, vy = yj - yi, len2 = vx * vx + vy * vy;
        double t = len2 > 1e-12 ? ((x - xi) * vx + (y - yi) * vy) / len2 : 0.0;
        t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
        double ex = x - xi - t * vx, ey = y - yi - t * vy, d = ex * ex + ey * ey;
        if (d < best)
            best = d;
    }
    return inside ? -sqrt(best) : sqrt(best);
}

/* One edge of a polygon, shifted to the window: (xi, yi) -> (xj, yj), as polygon_distance visits them. */
typedef struct {
    double xi, yi, xj, yj;
} polygon_edge;

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Mark the pixels of a row whose centres lie within half a pixel (and a little) of the part of edge e in the
 * slab of rows [yc - 0.5, yc + 0.5]: only they can be nearer the outline than 0.5. */
static void mark_near(const polygon_edge *e, double yc, long x0, long x1, unsigned char *near)
{
    double lo = e->xi < e->xj ? e->xi : e->xj, hi = e->xi < e->xj ? e->xj : e->xi;
    if (e->yi != e->yj) {
        double ta = (yc - 0.5 - e->yi) / (e->yj - e->yi), tb = (yc + 0.5 - e->yi) / (e->yj - e->yi);
        double t0 = ta < tb ? ta : tb, t1 = ta < tb ? tb : ta;
        t0 = t0 > 0.0 ? t0 : 0.0;
        t1 = t1 < 1.0 ? t1 : 1.0;
        double xa = e->xi + t0 * (e->xj - e->xi), xb = e->xi + t1 * (e->xj - e->xi);
        lo = xa < xb ? xa : xb;
        hi = xa < xb ? xb : xa;
    }
    double from = floor(lo) - 1.0, to = floor(hi) + 2.0; /* clamped as doubles: a corner may lie at 1e30 */
    from = from > (double)x0 ? from : (double)x0;
    to = to < (double)x1 ? to : (double)x1;
    if (!(from < to))
        return;
    memset(near + ((long)from - x0), 1, (size_t)((long)to - (long)from));
}

/* Paint colour c (its first vertex's fields) "over" one premultiplied pixel at coverage cov (clipped to 1). */
static void blend_pixel(float *out, const double *c, double cov)
{
    double alpha = (cov < 1.0 ? cov : 1.0) * c[V_ALPHA], keep = 1.0 - alpha;
    for (int k = 0; k < 3; k++)
        out[k] = (float)(c[V_RED + k] * alpha + out[k] * keep);
    out[3] = (float)(alpha + out[3] * keep);
}

/* One row of a filled polygon: inside by the row's crossings (the even-odd rule of polygon_distance, the same
 * arithmetic); the distance to the outline weighed only for the pixels near an edge, against the edges in the
 * row's slab, so a pixel's coverage is polygon_distance's (beyond half a pixel of the outline it is 0 or 1). */
static void polygon_row(const polygon_edge *edges, long count, double yc, long x0, long x1, double *cross,
                        const polygon_edge **slab, unsigned char *near, float *row, const double *c)
{
    long ncross = 0, nslab = 0;
    memset(near, 0, (size_t)(x1 - x0));
    for (long i = 0; i < count; i++) {
        const polygon_edge *e = edges + i;
        if ((e->yi > yc) != (e->yj > yc))
            cross[ncross++] = (e->xj - e->xi) * (yc - e->yi) / (e->yj - e->yi) + e->xi;
        double lo = e->yi < e->yj ? e->yi : e->yj, hi = e->yi < e->yj ? e->yj : e->yi;
        if (hi >= yc - 0.5 - 1e-6 && lo <= yc + 0.5 + 1e-6) {
            slab[nslab++] = e;
            mark_near(e, yc, x0, x1, near);
        }
    }
    qsort(cross, (size_t)ncross, sizeof(double), compare_doubles);
    long passed = 0;
    for (long px = x0; px < x1; px++) {
        double x = px + 0.5;
        while (passed < ncross && cross[passed] <= x)
            passed++;
        int inside = (ncross - passed) & 1;
        double cov = inside ? 1.0 : 0.0;
        if (near[px - x0]) {
            double best = 1e300;
            for (long i = 0; i < nslab; i++) {
                const polygon_edge *e = slab[i];
                double vx = e->xj - e->xi, vy = e->yj - e->yi, len2 = vx * vx + vy * vy;
                double t = len2 > 1e-12 ? ((x - e->xi) * vx + (yc - e->yi) * vy) / len2 : 0.0;
                t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
                double ex = x - e->xi - t * vx, ey = yc - e->yi - t * vy, d = ex * ex + ey * ey;
                if (d < best)
                    best = d;
            }
            cov = 0.5 - (inside ? -sqrt(best) : sqrt(best));
        }
        if (cov > 0.0)
            blend_pixel(row + px * 4, c, cov);
    }
}

/* The edges of the polygon pts[0..k) that reach the rows [y0, y1) (and the slab half a pixel round them). */
static long band_edges(const double *pts, long k, double sx, double sy, long y0, long y1, polygon_edge *out)
{
    long count = 0;
    for (long i = 0, j = k - 1; i < k; j = i++) {
        polygon_edge e = {pts[i * V_COUNT + V_X] - sx, pts[i * V_COUNT + V_Y] - sy,
                          pts[j * V_COUNT + V_X] - sx, pts[j * V_COUNT + V_Y] - sy};
        double lo = e.yi < e.yj ? e.yi : e.yj, hi = e.yi < e.yj ? e.yj : e.yi;
        if (hi >= y0 - 1.0 && lo <= y1 + 1.0)
            out[count++] = e;
    }
    return count;
}

/* A whole polygon's rows in the band, pixel by pixel against every edge: when memory for the rows is short. */
static void polygon_pixels(const path_job *job, const double *pts, long k, long x0, long x1, long y0, long y1)
{
    for (long py = y0; py < y1; py++) {
        float *row = job->canvas + py * job->w * 4;
        for (long px = x0; px < x1; px++) {
            double cov = 0.5 - polygon_distance(pts, k, px + 0.5, py + 0.5, job->shift_x, job->shift_y);
            if (cov > 0.0)
                blend_pixel(row + px * 4, pts, cov);
        }
    }
}

void polygon_band(void *arg, long band)
{
    const path_job *job = arg;
    long by0 = band * PATH_BAND_ROWS, by1 = by0 + PATH_BAND_ROWS < job->h ? by0 + PATH_BAND_ROWS : job->h;
    for (long m = job->bins.start[band]; m < job->bins.start[band + 1]; m++) {
        const double *head = job->heads + job->bins.items[m] * H_COUNT;
        long start = (long)head[H_START], end = (long)head[H_END];
        if (start < 0 || end > job->m || end - start < 3)
            continue;
        const double *pts = job->points + start * V_COUNT;
        long k = end - start;
        long x0 = (long)head[H_X0] > 0 ? (long)head[H_X0] : 0, x1 = (long)head[H_X1] < job->w ? (long)head[H_X1] : job->w;
        long y0 = (long)head[H_Y0] > by0 ? (long)head[H_Y0] : by0, y1 = (long)head[H_Y1] < by1 ? (long)head[H_Y1] : by1;
        if (x0 >= x1 || y0 >= y1)
            continue;
        polygon_edge *edges = malloc(sizeof *edges * (size_t)k);
        const polygon_edge **slab = malloc(sizeof *slab * (size_t)k);
        double *cross = malloc(sizeof *cross * (size_t)k);
        unsigned char *near = malloc((size_t)(x1 - x0));
        if (edges && slab && cross && near) {
            long count = band_edges(pts, k, job->shift_x, job->shift_y, y0, y1, edges);
            for (long py = y0; py < y1; py++)
                polygon_row(edges, count, py + 0.5, x0, x1, cross, slab, near, job->canvas + py * job->w * 4, pts);
        } else {
            polygon_pixels(job, pts, k, x0, x1, y0, y1);
        }
        free(edges);
        free(slab);
        free(cross);
        free(near);
    }
}
