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
    float *cov;   /* (rows, w) */
    float *rgba;  /* (rows, w, 4) */
    long by0, rows, w;
} path_buffer;

static void cover_segment(path_buffer *buf, const double *p, const double *q, long x0, long x1, long y0, long y1)
{
    double vx = q[V_X] - p[V_X], vy = q[V_Y] - p[V_Y], len2 = vx * vx + vy * vy;
    double inv = len2 > 1e-12 ? 1.0 / len2 : 0.0, reach = fmax(p[V_RADIUS], q[V_RADIUS]) + 1.0;
    long sx0 = (long)floor(fmin(p[V_X], q[V_X]) - reach), sx1 = (long)ceil(fmax(p[V_X], q[V_X]) + reach);
    long sy0 = (long)floor(fmin(p[V_Y], q[V_Y]) - reach), sy1 = (long)ceil(fmax(p[V_Y], q[V_Y]) + reach);
    sx0 = sx0 > x0 ? sx0 : x0, sx1 = sx1 < x1 ? sx1 : x1, sy0 = sy0 > y0 ? sy0 : y0, sy1 = sy1 < y1 ? sy1 : y1;
    for (long py = sy0; py < sy1; py++) {
        double dy = py + 0.5 - p[V_Y];
        float *cov = buf->cov + (py - buf->by0) * buf->w;
        float *rgba = buf->rgba + (py - buf->by0) * buf->w * 4;
        for (long px = sx0; px < sx1; px++) {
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
    for (long py = y0; py < y1; py++)
        memset(buf->cov + (py - buf->by0) * buf->w + x0, 0, sizeof(float) * (size_t)(x1 - x0));
    for (long k = start; k + 1 < end; k++)
        cover_segment(buf, job->points + k * V_COUNT, job->points + (k + 1) * V_COUNT, x0, x1, y0, y1);
    for (long py = y0; py < y1; py++) {
        const float *cov = buf->cov + (py - buf->by0) * buf->w, *rgba = buf->rgba + (py - buf->by0) * buf->w * 4;
        float *row = job->canvas + py * job->w * 4;
        for (long px = x0; px < x1; px++) {
            if (cov[px] <= 0.0f)
                continue;
            const float *c = rgba + 4 * px;
            double alpha = (double)cov[px] * c[3], keep = 1.0 - alpha;
            float *out = row + px * 4;
            for (int k = 0; k < 3; k++)
                out[k] = (float)(c[k] * alpha + out[k] * keep);
            out[3] = (float)(alpha + out[3] * keep);
        }
    }
}

void path_band(void *arg, long band)
{
    const path_job *job = arg;
    path_buffer buf = {.by0 = band * PATH_BAND_ROWS, .w = job->w};
    buf.rows = buf.by0 + PATH_BAND_ROWS < job->h ? PATH_BAND_ROWS : job->h - buf.by0;
    buf.cov = malloc(sizeof(float) * (size_t)(buf.rows * job->w));
    buf.rgba = malloc(sizeof(float) * 4 * (size_t)(buf.rows * job->w));
    if (buf.cov && buf.rgba)
        for (long m = job->bins.start[band]; m < job->bins.start[band + 1]; m++)
            draw_path(job, &buf, job->heads + job->bins.items[m] * H_COUNT);
    free(buf.cov);
    free(buf.rgba);
}
