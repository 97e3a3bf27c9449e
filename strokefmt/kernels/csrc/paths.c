/* Path strokes (spec 1.7): a polyline sampled from the stroke's Catmull-Rom curve (strokefmt/render/paths.py),
 * drawn as the union of its round-capped segments, each with a radius varying linearly from end to end, so
 * caps and joins are round.  Coverage is clip(0.5 - d, 0, 1) as for the stamps; a pixel covered by several
 * segments takes the largest coverage (and that segment's colour), so the stroke is painted once, not once
 * a segment. */
#include <stdlib.h>
#include <string.h>
#include <math.h>

#include "kernels.h"

typedef struct {
    float *cov;   /* (rows, w), zero outside the spans being drawn */
    float *rgba;  /* (rows, w, 4) */
    long *lo, *hi; /* (rows,): the columns [lo, hi) a path has touched in each row */
    long by0, rows, w;
} path_buffer;

/* The columns [*x0, *x1) of a row, dy below p, within `reach` of the segment p -> p + (vx, vy): the union of
 * the two end discs and the band between them, an interval since the capsule is convex. */
static void capsule_span(double px, double vx, double vy, double dy, double reach, long *x0, long *x1)
{
    double lo = 1e300, hi = -1e300, len = sqrt(vx * vx + vy * vy);
    for (int end = 0; end < 2; end++) { /* the end discs, centred at px (+ vx) and dy (- vy) */
        double ey = dy - end * vy, q = reach * reach - ey * ey;
        if (q >= 0) {
            double half = sqrt(q), cx = px + end * vx;
            lo = fmin(lo, cx - half);
            hi = fmax(hi, cx + half);
        }
    }
    if (len > 1e-9) { /* the band: 0 <= along <= len and |across| <= reach, with x measured from px */
        double ux = vx / len, uy = vy / len, blo = -1e300, bhi = 1e300;
        double bounds[2][3] = {{ux, dy * uy, len}, {uy, -dy * ux, reach}}; /* slope, offset, limit */
        for (int k = 0; k < 2; k++) {
            double slope = bounds[k][0], offset = bounds[k][1];
            double a = k == 0 ? 0.0 : -reach, b = bounds[k][2];
            if (fabs(slope) < 1e-12) {
                if (offset < a || offset > b)
                    bhi = -1e300;
                continue;
            }
            double t0 = (a - offset) / slope, t1 = (b - offset) / slope;
            blo = fmax(blo, fmin(t0, t1));
            bhi = fmin(bhi, fmax(t0, t1));
        }
        if (bhi >= blo) {
            lo = fmin(lo, px + blo);
            hi = fmax(hi, px + bhi);
        }
    }
    if (hi < lo) {
        *x1 = *x0;
        return;
    }
    long first = (long)floor(lo - 0.5), last = (long)ceil(hi - 0.5) + 1;
    if (first > *x0)
        *x0 = first < *x1 ? first : *x1;
    if (last < *x1)
        *x1 = last > *x0 ? last : *x0;
}

static void cover_segment(path_buffer *buf, const double *p0, const double *q0, double sx, double sy, long x0,
                          long x1, long y0, long y1)
{
    double p[V_COUNT], q[V_COUNT]; /* the points in the window's pixels */
    memcpy(p, p0, sizeof p);
    memcpy(q, q0, sizeof q);
    p[V_X] -= sx, p[V_Y] -= sy, q[V_X] -= sx, q[V_Y] -= sy;
    double vx = q[V_X] - p[V_X], vy = q[V_Y] - p[V_Y], len2 = vx * vx + vy * vy;
    double inv = len2 > 1e-12 ? 1.0 / len2 : 0.0, reach = fmax(p[V_RADIUS], q[V_RADIUS]) + 1.0;
    long sx0 = (long)floor(fmin(p[V_X], q[V_X]) - reach), sx1 = (long)ceil(fmax(p[V_X], q[V_X]) + reach);
    long sy0 = (long)floor(fmin(p[V_Y], q[V_Y]) - reach), sy1 = (long)ceil(fmax(p[V_Y], q[V_Y]) + reach);
    sx0 = sx0 > x0 ? sx0 : x0, sx1 = sx1 < x1 ? sx1 : x1, sy0 = sy0 > y0 ? sy0 : y0, sy1 = sy1 < y1 ? sy1 : y1;
    for (long py = sy0; py < sy1; py++) {
        double dy = py + 0.5 - p[V_Y];
        long row = py - buf->by0, rx0 = sx0, rx1 = sx1;
        capsule_span(p[V_X], vx, vy, dy, reach, &rx0, &rx1);
        if (rx1 <= rx0)
            continue;
        float *cov = buf->cov + row * buf->w;
        if (rx0 < buf->lo[row])
            buf->lo[row] = rx0;
        if (rx1 > buf->hi[row])
            buf->hi[row] = rx1;
        float *rgba = buf->rgba + (py - buf->by0) * buf->w * 4;
        for (long px = rx0; px < rx1; px++) {
            if (cov[px] >= 1.0f) /* covered whole by an earlier segment: it keeps that one's colour */
                continue;
            double dx = px + 0.5 - p[V_X];
            double t = (dx * vx + dy * vy) * inv;
            t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
            double ex = dx - t * vx, ey = dy - t * vy;
            double radius = p[V_RADIUS] + t * (q[V_RADIUS] - p[V_RADIUS]);
            double c = 0.5 - (sqrt(ex * ex + ey * ey) - radius);
            c = c < 1.0 ? c : 1.0;
            if (c <= cov[px])
                continue;
            cov[px] = (float)c;
            for (int k = 0; k < 4; k++)
                rgba[4 * px + k] = (float)(p[V_RED + k] + t * (q[V_RED + k] - p[V_RED + k]));
        }
    }
}

static void draw_path(const path_job *job, path_buffer *buf, const double *head)
{
    long x0 = (long)head[H_X0] > 0 ? (long)head[H_X0] : 0, x1 = (long)head[H_X1] < job->w ? (long)head[H_X1] : job->w;
    long y0 = (long)head[H_Y0] > buf->by0 ? (long)head[H_Y0] : buf->by0;
    long y1 = (long)head[H_Y1] < buf->by0 + buf->rows ? (long)head[H_Y1] : buf->by0 + buf->rows;
    long start = (long)head[H_START], end = (long)head[H_END];
    if (x1 <= x0 || y1 <= y0 || start < 0 || end > job->m || end - start < 2)
        return;
    for (long py = y0; py < y1; py++) {
        buf->lo[py - buf->by0] = x1;
        buf->hi[py - buf->by0] = x0;
    }
    for (long k = start; k + 1 < end; k++)
        cover_segment(buf, job->points + k * V_COUNT, job->points + (k + 1) * V_COUNT, job->shift_x, job->shift_y,
                      x0, x1, y0, y1);
    for (long py = y0; py < y1; py++) {
        long r = py - buf->by0;
        float *cov = buf->cov + r * buf->w;
        const float *rgba = buf->rgba + r * buf->w * 4;
        float *row = job->canvas + py * job->w * 4;
        for (long px = buf->lo[r]; px < buf->hi[r]; px++) {
            if (cov[px] <= 0.0f)
                continue;
            const float *c = rgba + 4 * px;
            double alpha = (double)cov[px] * c[3], keep = 1.0 - alpha;
            float *out = row + px * 4;
            for (int k = 0; k < 3; k++)
                out[k] = (float)(c[k] * alpha + out[k] * keep);
            out[3] = (float)(alpha + out[3] * keep);
        }
        if (buf->hi[r] > buf->lo[r]) /* clean for the next path */
            memset(cov + buf->lo[r], 0, sizeof(float) * (size_t)(buf->hi[r] - buf->lo[r]));
    }
}

void path_band(void *arg, long band)
{
    const path_job *job = arg;
    path_buffer buf = {.by0 = band * PATH_BAND_ROWS, .w = job->w};
    buf.rows = buf.by0 + PATH_BAND_ROWS < job->h ? PATH_BAND_ROWS : job->h - buf.by0;
    buf.cov = calloc((size_t)(buf.rows * job->w), sizeof(float));
    buf.rgba = malloc(sizeof(float) * 4 * (size_t)(buf.rows * job->w));
    buf.lo = malloc(sizeof(long) * (size_t)buf.rows);
    buf.hi = malloc(sizeof(long) * (size_t)buf.rows);
    if (buf.cov && buf.rgba && buf.lo && buf.hi)
        for (long m = job->bins.start[band]; m < job->bins.start[band + 1]; m++)
            draw_path(job, &buf, job->heads + job->bins.items[m] * H_COUNT);
    free(buf.cov);
    free(buf.rgba);
    free(buf.lo);
    free(buf.hi);
}
