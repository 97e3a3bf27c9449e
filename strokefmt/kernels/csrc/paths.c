/* Path strokes (spec 1.7): a polyline sampled from the stroke's Catmull-Rom curve (strokefmt/render/path_strokes.py),
 * drawn as the union of its round-capped segments, each with a radius varying linearly from end to end, so
 * caps and joins are round.  Coverage is clip(0.5 - d, 0, 1) as for the stamps; a pixel covered by several
 * segments takes the largest coverage, so the stroke is painted once, not once a segment.  Its colour is that
 * of the first segment covering it whole (pass 1, cheap: whole runs of a row at once), else of the segment
 * covering it most (pass 2, the rim). */
#include <stdlib.h>
#include <string.h>
#include <math.h>

#include "kernels.h"

#define UV 5 /* floats a pixel of path_buffer.uv */

typedef struct {
    float *cov;   /* (rows, w), zero outside the spans being drawn */
    float *rgba;  /* (rows, w, 4) */
    float *uv;    /* (rows, w, UV): where a pixel falls on the path: along it (0..1), across it (-1..1), how
                     far above its centre line as displayed (-1..1), for brush images and shading, and along it
                     on into its end caps (below 0 before its start, above 1 past its end) and across it there
                     (square to the path, where v is the distance to its end point), for a medium */
    long *lo, *hi; /* (rows,): the columns [lo, hi) a path has touched in each row */
    long *fl, *fh; /* (rows,): a run of columns [fl, fh) covered whole (pass 1) */
    int32_t *seg;  /* (rows, w): in nearest-segment mode, the segment (its first point) each pixel takes so far;
                      its colour and place on the path are worked out once, when every segment has been weighed */
    float *least;  /* (rows, blocks): the least coverage of each block of CULL_BLOCK columns of a row, when each
                      pixel takes its nearest segment: a segment that cannot reach it there passes the block by */
    long by0, rows, w, blocks;
    int cull;      /* whether the path being drawn is wide enough for the culling to pay (CULL_RADIUS) */
} path_buffer;

#define CULL_BLOCK 64
/* A path culls its segments block by block only where some point's radius is this many pixels or more: a
 * narrower one's segments each cover few blocks, and the tests would cost more than they pass by (at 64, a
 * Hertzmann painting's widest strokes at 8x in a medium took 83 s where they take 51 s unculled). */
#define CULL_RADIUS 512.0

/* The x of the points of a row, dy below p, within `reach` of the segment p -> p + (vx, vy), as [*lo, *hi]
 * (x measured as p's): the union of the two end discs and the band between them, one interval since the
 * capsule is convex.  Returns 0 when the row misses it. */
static int capsule_interval(double px, double vx, double vy, double dy, double reach, double *lo, double *hi)
{
    double len = sqrt(vx * vx + vy * vy);
    *lo = 1e300, *hi = -1e300;
    for (int end = 0; end < 2; end++) { /* the end discs, centred at px (+ vx) and dy (- vy) */
        double ey = dy - end * vy, q = reach * reach - ey * ey;
        if (q >= 0) {
            double half = sqrt(q), cx = px + end * vx;
            *lo = fmin(*lo, cx - half);
            *hi = fmax(*hi, cx + half);
        }
    }
    if (len > 1e-9) { /* the band: 0 <= along <= len and |across| <= reach */
        double ux = vx / len, uy = vy / len, blo = -1e300, bhi = 1e300;
        double slope[2] = {ux, uy}, offset[2] = {dy * uy, -dy * ux}, a[2] = {0.0, -reach}, b[2] = {len, reach};
        for (int k = 0; k < 2; k++) {
            if (fabs(slope[k]) < 1e-12) {
                if (offset[k] < a[k] || offset[k] > b[k])
                    bhi = -1e300;
                continue;
            }
            double t0 = (a[k] - offset[k]) / slope[k], t1 = (b[k] - offset[k]) / slope[k];
            blo = fmax(blo, fmin(t0, t1));
            bhi = fmin(bhi, fmax(t0, t1));
        }
        if (bhi >= blo) {
            *lo = fmin(*lo, px + blo);
            *hi = fmax(*hi, px + bhi);
        }
    }
    return *hi >= *lo;
}

/* Where the pixel at (dx, dy) from p, nearest the segment at t, falls on a brush image laid along the path:
 * u the arc length (0 to 1), v the signed distance across over the radius there (-1 to 1), and h = v times
 * the upward part of the across direction (the height above the centre line as displayed, for relief). */
static void brush_point(path_buffer *buf, long row, long px, const double *p, const double *q, double t,
                        double t_on, double dx, double dy, double vx, double vy, double len)
{
    if (!buf->uv)
        return;
    double radius = p[V_RADIUS] + t * (q[V_RADIUS] - p[V_RADIUS]);
    double ex = dx - t * vx, ey = dy - t * vy, across = len > 1e-12 ? (dx * vy - dy * vx) / len : 0.0;
    double v = radius > 1e-9 ? copysign(sqrt(ex * ex + ey * ey), across) / radius : 0.0;
    float *uv = buf->uv + (row * buf->w + px) * UV;
    v = v < -1.0 ? -1.0 : (v > 1.0 ? 1.0 : v);
    uv[0] = (float)(p[V_U] + t * (q[V_U] - p[V_U]));
    uv[1] = (float)v;
    uv[2] = (float)(len > 1e-12 ? v * vx / len : 0.0);
    uv[3] = (float)(p[V_U] + t_on * (q[V_U] - p[V_U]));
    double square = radius > 1e-9 ? across / radius : 0.0;
    uv[4] = t_on == t ? uv[1] : (float)(square < -1.0 ? -1.0 : (square > 1.0 ? 1.0 : square));
}


static void touch(path_buffer *buf, long row, long a, long b)
{
    if (a < buf->lo[row])
        buf->lo[row] = a;
    if (b > buf->hi[row])
        buf->hi[row] = b;
}

/* Pass 1: the pixels whose centre is within min(r_p, r_q) - 0.5 of the segment are covered whole by it
 * (coverage 1 whatever the radius between): filled with its colour where nothing filled them before.  Each
 * row keeps the run [fl, fh) filled so far, so overlapping segments only look at what they add. */
static void fill_segment(path_buffer *buf, const double *p, const double *q, long x0, long x1, long y0, long y1)
{
    double vx = q[V_X] - p[V_X], vy = q[V_Y] - p[V_Y], len2 = vx * vx + vy * vy;
    double inv = len2 > 1e-12 ? 1.0 / len2 : 0.0, reach = fmin(p[V_RADIUS], q[V_RADIUS]) - 0.5;
    if (reach <= 0)
        return;
    long sy0 = clamp_long(floor(fmin(p[V_Y], q[V_Y]) - reach), y0, y1);
    long sy1 = clamp_long(ceil(fmax(p[V_Y], q[V_Y]) + reach) + 1, y0, y1);
    for (long py = sy0; py < sy1; py++) {
        double dy = py + 0.5 - p[V_Y], lo, hi;
        if (!capsule_interval(p[V_X], vx, vy, dy, reach, &lo, &hi))
            continue;
        /* the pixels whose centre px + 0.5 lies in [lo, hi] */
        long a = clamp_long(ceil(lo - 0.5), x0, x1), b = clamp_long(floor(hi - 0.5) + 1, x0, x1);
        if (b <= a)
            continue;
        long row = py - buf->by0, fl = buf->fl[row], fh = buf->fh[row];
        float *cov = buf->cov + row * buf->w, *rgba = buf->rgba + row * buf->w * 4;
        int joins = fh > fl && a <= fh && b >= fl;
        for (long px = a; px < b; px++) {
            if (joins && px >= fl && px < fh) {
                px = fh - 1; /* the run filled before: skip it */
                continue;
            }
            if (cov[px] >= 1.0f)
                continue;
            double dx = px + 0.5 - p[V_X], t = (dx * vx + dy * vy) * inv;
            t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
            cov[px] = 1.0f;
            for (int k = 0; k < 4; k++)
                rgba[4 * px + k] = (float)(p[V_RED + k] + t * (q[V_RED + k] - p[V_RED + k]));
            brush_point(buf, row, px, p, q, t, t, dx, dy, vx, vy, sqrt(vx * vx + vy * vy));
        }
        touch(buf, row, a, b);
        if (fh <= fl || joins) {
            buf->fl[row] = fh > fl && fl < a ? fl : a;
            buf->fh[row] = fh > fl && fh > b ? fh : b;
        }
    }
}

/* The colour and place on the path of the pixel px of a row (dy below p) that takes the segment p -> q. */
static void take_segment(path_buffer *buf, long row, long px, const double *p, const double *q, double vx,
                         double vy, double inv, double len, double dy, int first, int last)
{
    double dx = px + 0.5 - p[V_X];
    double raw = (dx * vx + dy * vy) * inv, t = raw < 0.0 ? 0.0 : (raw > 1.0 ? 1.0 : raw);
    double on = (first && raw < 0.0) || (last && raw > 1.0) ? raw : t; /* on into an end cap */
    float *rgba = buf->rgba + (row * buf->w + px) * 4;
    for (int k = 0; k < 4; k++)
        rgba[k] = (float)(p[V_RED + k] + t * (q[V_RED + k] - p[V_RED + k]));
    brush_point(buf, row, px, p, q, t, on, dx, dy, vx, vy, len);
}

/* cover_run in nearest-segment mode (no filled run, coverage unclamped, the segment noted, not taken): one
 * branch-free loop over the run, so that it runs four pixels at a time; the same arithmetic, pixel by pixel, as
 * the loop of cover_run (a pixel visits some five segments of a wide curved path: this was its costliest step). */
__attribute__((target_clones("avx2", "default"))) static void nearest_run(float *restrict cov,
                                                                          int32_t *restrict seg,
                                                                          const double *p, const double *q,
                                                                          double vx, double vy, double inv,
                                                                          double dy, long rx0, long rx1, long k)
{
    double px0 = p[V_X], r0 = p[V_RADIUS], dr = q[V_RADIUS] - p[V_RADIUS];
    int n = (int)(rx1 - rx0), id = (int)k, x0 = (int)rx0; /* (an int column: its conversion vectorizes) */
    cov += rx0, seg += rx0;
    for (int i = 0; i < n; i++) {
        double dx = (double)(x0 + i) + 0.5 - px0;
        double raw = (dx * vx + dy * vy) * inv, t = raw < 0.0 ? 0.0 : (raw > 1.0 ? 1.0 : raw);
        double ex = dx - t * vx, ey = dy - t * vy;
        double c = 0.5 - (sqrt(ex * ex + ey * ey) - (r0 + t * dr));
        int better = c > (double)cov[i];
        cov[i] = better ? (float)c : cov[i];
        seg[i] = better ? id : seg[i];
    }
}

/* Pass 2 on the columns [rx0, rx1) of a row (dy below p): each pixel takes the segment p -> q (segment k) where
 * it covers the pixel more than any segment before (for a brush image or a medium: the nearest, unclamped). */
static void cover_run(path_buffer *buf, long row, const double *p, const double *q, double vx, double vy,
                      double inv, double dy, long rx0, long rx1, int textured, long k, int first, int last)
{
    float *cov = buf->cov + row * buf->w;
    int32_t *seg = textured && buf->seg ? buf->seg + row * buf->w : NULL;
    if (seg && buf->fh[row] <= buf->fl[row]) { /* (always, as pass 1 fills no runs in this mode) */
        nearest_run(cov, seg, p, q, vx, vy, inv, dy, rx0, rx1, k);
        return;
    }
    long fl = buf->fl[row], fh = buf->fh[row];
    for (long px = rx0; px < rx1; px++) {
        if (px >= fl && px < fh) { /* the filled run of pass 1: coverage 1 already */
            px = fh - 1;
            continue;
        }
        if (cov[px] >= 1.0f && !textured) /* covered whole by an earlier segment: it keeps that one's colour */
            continue;
        double dx = px + 0.5 - p[V_X];
        double raw = (dx * vx + dy * vy) * inv, t = raw < 0.0 ? 0.0 : (raw > 1.0 ? 1.0 : raw);
        double ex = dx - t * vx, ey = dy - t * vy;
        double radius = p[V_RADIUS] + t * (q[V_RADIUS] - p[V_RADIUS]);
        double c = 0.5 - (sqrt(ex * ex + ey * ey) - radius);
        c = c < 1.0 || textured ? c : 1.0; /* a brush image takes the nearest segment's (u, v): unclamped */
        if (c <= cov[px])
            continue;
        cov[px] = (float)c;
        if (seg)
            seg[px] = (int32_t)k;
        else
            take_segment(buf, row, px, p, q, vx, vy, inv, sqrt(vx * vx + vy * vy), dy, first, last);
    }
}

/* The distance from the segment (ax, ay) -> (bx, by) to the points (x, yc), x in [xa, xb]. */
static double segment_run_distance(double ax, double ay, double bx, double by, double xa, double xb, double yc)
{
    if ((ay - yc) * (by - yc) <= 0.0 && ay != by) {
        double x = ax + (yc - ay) / (by - ay) * (bx - ax);
        if (x >= xa && x <= xb)
            return 0.0;
    }
    double best = 1e300, vx = bx - ax, vy = by - ay, len2 = vx * vx + vy * vy;
    double ends[2][2] = {{ax, ay}, {bx, by}}, runs[2] = {xa, xb};
    for (int k = 0; k < 2; k++) { /* an end of the segment to the run, an end of the run to the segment */
        double gap = fmax(fmax(runs[0] - ends[k][0], ends[k][0] - runs[1]), 0.0), dy = ends[k][1] - yc;
        best = fmin(best, sqrt(gap * gap + dy * dy));
        double t = len2 > 1e-12 ? ((runs[k] - ax) * vx + (yc - ay) * vy) / len2 : 0.0;
        t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
        double ex = runs[k] - ax - t * vx, ey = yc - ay - t * vy;
        best = fmin(best, sqrt(ex * ex + ey * ey)); /* (not hypot: 4x its cost, and squares of 1e38 fit) */
    }
    return best;
}

/* cover_run, nearest-segment mode, a block of CULL_BLOCK columns at a time: a block is passed by where even the
 * segment's widest radius cannot bring its coverage (0.5 + radius - distance) above the block's least, so a
 * path far wider than the canvas costs what its segments near each pixel cost, not all of them everywhere
 * (issue 37), and every pixel takes the segment it took before. */
static void cover_blocks(path_buffer *buf, long row, const double *p, const double *q, double vx, double vy,
                         double inv, double dy, long rx0, long rx1, long k, int first, int last)
{
    double widest = fmax(p[V_RADIUS], q[V_RADIUS]), yc = dy + p[V_Y];
    double scale = fabs(p[V_X]) + fabs(p[V_Y]) + fabs(q[V_X]) + fabs(q[V_Y]) + widest;
    float *least = buf->least + row * buf->blocks;
    const float *cov = buf->cov + row * buf->w;
    for (long a = rx0; a < rx1;) {
        long block = a / CULL_BLOCK, b = (block + 1) * CULL_BLOCK < rx1 ? (block + 1) * CULL_BLOCK : rx1;
        double reach = 0.5 + widest - segment_run_distance(p[V_X], p[V_Y], q[V_X], q[V_Y], a + 0.5, b - 0.5, yc);
        /* (coverage is kept as floats: the slack outweighs their rounding, 2^-24 of the value) */
        if (reach + 1e-3 + 1e-6 * (fabs(reach) + scale) >= least[block]) {
            cover_run(buf, row, p, q, vx, vy, inv, dy, a, b, 1, k, first, last);
            float m = cov[a];
            for (long x = a + 1; x < b; x++)
                m = cov[x] < m ? cov[x] : m;
            if (a == block * CULL_BLOCK && b == (block + 1) * CULL_BLOCK && m > least[block])
                least[block] = m; /* (a part block keeps its seeded least: its other columns are not this path's) */
        }
        a = b;
    }
}

/* Pass 2: the rim, or with `textured` every pixel, each taking the segment that covers it most (for a brush
 * image or a medium: the nearest, its coverage unclamped). */
static void cover_segment(path_buffer *buf, const double *p0, const double *q0, double sx, double sy, long x0,
                          long x1, long y0, long y1, int textured, long k, int first, int last)
{
    double p[V_COUNT], q[V_COUNT]; /* the points in the window's pixels */
    memcpy(p, p0, sizeof p);
    memcpy(q, q0, sizeof q);
    p[V_X] -= sx, p[V_Y] -= sy, q[V_X] -= sx, q[V_Y] -= sy;
    double vx = q[V_X] - p[V_X], vy = q[V_Y] - p[V_Y], len2 = vx * vx + vy * vy;
    double inv = len2 > 1e-12 ? 1.0 / len2 : 0.0, reach = fmax(p[V_RADIUS], q[V_RADIUS]) + 1.0;
    long sx0 = clamp_long(floor(fmin(p[V_X], q[V_X]) - reach), x0, x1);
    long sx1 = clamp_long(ceil(fmax(p[V_X], q[V_X]) + reach), x0, x1);
    long sy0 = clamp_long(floor(fmin(p[V_Y], q[V_Y]) - reach), y0, y1);
    long sy1 = clamp_long(ceil(fmax(p[V_Y], q[V_Y]) + reach), y0, y1);
    for (long py = sy0; py < sy1; py++) {
        double dy = py + 0.5 - p[V_Y];
        long row = py - buf->by0;
        double lo, hi;
        if (!capsule_interval(p[V_X], vx, vy, dy, reach, &lo, &hi))
            continue;
        long rx0 = clamp_long(floor(lo - 0.5), sx0, sx1), rx1 = clamp_long(ceil(hi - 0.5) + 1, sx0, sx1);
        if (rx1 <= rx0)
            continue;
        touch(buf, row, rx0, rx1);
        if (textured && buf->cull)
            cover_blocks(buf, row, p, q, vx, vy, inv, dy, rx0, rx1, k, first, last);
        else
            cover_run(buf, row, p, q, vx, vy, inv, dy, rx0, rx1, textured, k, first, last);
    }
}

/* Point k of the polyline in the window's pixels. */
static void local_point(const path_job *job, long k, double *out)
{
    memcpy(out, job->points + k * V_COUNT, sizeof(double) * V_COUNT);
    out[V_X] -= job->shift_x;
    out[V_Y] -= job->shift_y;
}

/* The brush image ``texture`` at (u, v) of a path (bilinear, zero outside): its alpha, and for an RGBA brush
 * the colour it tints ``ink`` by (as the texture stamps do, strokefmt/render/stamp_texture.py). */
static void brush_ink(const path_job *job, long texture, const float *uv, double *ink)
{
    long th = job->sizes[3 * texture], tw = job->sizes[3 * texture + 1];
    double sample[4];
    brush_sample(job->images, job->ih, job->iw, texture, th, tw, uv[0] * tw - 0.5, (0.5 - uv[1] / 2) * th - 0.5,
                 sample, job->sizes[3 * texture + 2]);
    ink[3] = sample[3];
    if (!(job->sizes[3 * texture + 2] & BRUSH_GREY)) /* an RGBA brush tints the stroke's colour (premultiplied in the atlas) */
        for (int k = 0; k < 3; k++)
            ink[k] *= sample[3] > 0.0 ? sample[k] / sample[3] : 0.0;
}

/* Each covered pixel of the rows [y0, y1) its colour and place from the segment it took (nearest-segment mode):
 * what cover_run would have written as it went, once a pixel rather than once each nearer segment.  Runs of
 * pixels take the same segment, so its points and the values they share are worked out when it changes. */
static void take_nearest(const path_job *job, path_buffer *buf, long start, long end, long y0, long y1)
{
    long k = -1;
    double p[V_COUNT], q[V_COUNT], vx = 0.0, vy = 0.0, inv = 0.0, len = 0.0;
    for (long py = y0; py < y1; py++) {
        long row = py - buf->by0;
        const float *cov = buf->cov + row * buf->w;
        const int32_t *seg = buf->seg + row * buf->w;
        for (long px = buf->lo[row]; px < buf->hi[row]; px++) {
            if (cov[px] <= 0.0f)
                continue;
            if (seg[px] != k) {
                k = seg[px];
                local_point(job, k, p);
                local_point(job, k + 1, q);
                vx = q[V_X] - p[V_X], vy = q[V_Y] - p[V_Y];
                double len2 = vx * vx + vy * vy;
                inv = len2 > 1e-12 ? 1.0 / len2 : 0.0;
                len = sqrt(vx * vx + vy * vy);
            }
            take_segment(buf, row, px, p, q, vx, vy, inv, len, py + 0.5 - p[V_Y], k == start, k + 2 == end);
        }
    }
}

/* Before any segment is weighed (nearest-segment mode), each block of each row of the path's box its least
 * coverage when all are: at least 0.5 + the segment's narrower radius - its farthest distance from the block's
 * pixels (its distance from the block's middle plus half the block), for the segment that gives the most.  A
 * segment whose coverage cannot reach that anywhere in the block is not the one the block's pixels take, and
 * is passed by whatever its place in the path (cover_blocks), so the culling does not wait for the nearest. */
static void seed_least(const path_job *job, path_buffer *buf, long start, long end, long x0, long x1, long y0,
                       long y1)
{
    for (long py = y0; py < y1; py++) {
        float *least = buf->least + (py - buf->by0) * buf->blocks;
        for (long block = x0 / CULL_BLOCK; block * CULL_BLOCK < x1; block++) {
            long a = block * CULL_BLOCK > x0 ? block * CULL_BLOCK : x0;
            long b = (block + 1) * CULL_BLOCK < x1 ? (block + 1) * CULL_BLOCK : x1;
            double middle = (a + b) / 2.0, half = (b - a - 1) / 2.0, best = 0.0;
            for (long k = start; k + 1 < end; k++) {
                double p[V_COUNT], q[V_COUNT];
                local_point(job, k, p);
                local_point(job, k + 1, q);
                double d = segment_run_distance(p[V_X], p[V_Y], q[V_X], q[V_Y], middle, middle, py + 0.5);
                double sure = 0.5 + fmin(p[V_RADIUS], q[V_RADIUS]) - d - half;
                best = sure > best ? sure : best;
            }
            least[block] = (float)best;
        }
    }
}

/* n <= MEDIUM_CHUNK pixels of a path's row r (canvas row py) from column x0 in the medium: their colours (shaded,
 * textured) and places on the path, the medium's row over all of them at once (a pixel the path does not cover
 * gets alpha 0, which lays nothing), then laid. */
static void paint_run(const path_job *job, const path_buffer *buf, long r, long py, long x0, long n, int shade,
                      long texture, double cap_scale, double cap_start, const medium_brush *brush)
{
    double u[MEDIUM_CHUNK], v[MEDIUM_CHUNK], inside[MEDIUM_CHUNK], tone[MEDIUM_CHUNK], alpha[MEDIUM_CHUNK];
    double ink[MEDIUM_CHUNK][4];
    const float *cov = buf->cov + r * buf->w, *rgba = buf->rgba + r * buf->w * 4;
    for (long i = 0; i < n; i++) {
        long px = x0 + i;
        const float *c = rgba + 4 * px, *uv = buf->uv + (r * buf->w + px) * UV;
        if (cov[px] <= 0.0f) { /* (its colour and place are a former path's, or never written) */
            u[i] = v[i] = 0.0, inside[i] = -1.0, alpha[i] = 0.0;
            ink[i][0] = ink[i][1] = ink[i][2] = 0.0;
            continue;
        }
        ink[i][0] = c[0], ink[i][1] = c[1], ink[i][2] = c[2], ink[i][3] = 1.0;
        if (shade)
            shade_colour(ink[i], shade, 2.0 * uv[0] - 1.0, uv[1], uv[2]);
        if (texture >= 0)
            brush_ink(job, texture, uv, ink[i]);
        alpha[i] = (cov[px] < 1.0f ? (double)cov[px] : 1.0) * c[3] * ink[i][3];
        u[i] = uv[3] * cap_scale + cap_start, v[i] = uv[4], inside[i] = (double)cov[px] - 0.5;
    }
    medium_row(brush, n, u, v, inside, tone, alpha, job->medium.height + py * job->w + x0);
    float *out = job->canvas + (py * job->w + x0) * 4;
    for (long i = 0; i < n; i++) {
        double rgb[3] = {ink[i][0] * tone[i], ink[i][1] * tone[i], ink[i][2] * tone[i]};
        medium_lay(brush, out + 4 * i, rgb, alpha[i]);
    }
}

static void draw_path(const path_job *job, path_buffer *buf, const double *head, long j, medium_brush *brush)
{
    long x0 = (long)head[H_X0] > 0 ? (long)head[H_X0] : 0, x1 = (long)head[H_X1] < job->w ? (long)head[H_X1] : job->w;
    long y0 = (long)head[H_Y0] > buf->by0 ? (long)head[H_Y0] : buf->by0;
    long y1 = (long)head[H_Y1] < buf->by0 + buf->rows ? (long)head[H_Y1] : buf->by0 + buf->rows;
    long start = (long)head[H_START], end = (long)head[H_END], texture = (long)head[H_TEXTURE];
    int shade = buf->uv ? (int)head[H_SHADE] : 0;
    if (x1 <= x0 || y1 <= y0 || start < 0 || end > job->m || end - start < 2)
        return;
    if (texture >= job->k || (texture >= 0 && (job->sizes[3 * texture] > job->ih || job->sizes[3 * texture + 1] > job->iw)))
        texture = -1;
    /* in a medium, as along a brush image, each pixel takes its place from the segment nearest it, so the
     * bristles run on along the whole path instead of restarting at each segment's cap */
    int nearest = texture >= 0 || brush != NULL;
    double cap_scale = 1.0, cap_start = 0.0;
    if (brush) { /* the mark runs from the start cap's back to the end cap's front, as a stamp's its rectangle */
        const double *mark = job->medium.marks + 3 * j;
        double r0 = job->points[start * V_COUNT + V_RADIUS], r1 = job->points[(end - 1) * V_COUNT + V_RADIUS];
        double whole = mark[1] + r0 + r1 > 1e-9 ? mark[1] + r0 + r1 : 1e-9;
        cap_scale = mark[1] / whole, cap_start = r0 / whole;
        medium_brush_init(brush, job->medium.m, mark[0], whole, mark[2]);
    }
    for (long py = y0; py < y1; py++) {
        buf->lo[py - buf->by0] = x1;
        buf->hi[py - buf->by0] = x0;
        buf->fl[py - buf->by0] = buf->fh[py - buf->by0] = 0;
    }
    buf->cull = 0;
    for (long k = start; k < end && nearest && buf->least && !buf->cull; k++)
        buf->cull = job->points[k * V_COUNT + V_RADIUS] >= CULL_RADIUS;
    if (buf->cull)
        seed_least(job, buf, start, end, x0, x1, y0, y1);
    for (long k = start; k + 1 < end && !nearest; k++) {
        double p[V_COUNT], q[V_COUNT];
        local_point(job, k, p);
        local_point(job, k + 1, q);
        fill_segment(buf, p, q, x0, x1, y0, y1);
    }
    for (long k = start; k + 1 < end; k++)
        cover_segment(buf, job->points + k * V_COUNT, job->points + (k + 1) * V_COUNT, job->shift_x, job->shift_y,
                      x0, x1, y0, y1, nearest, k, k == start, k + 2 == end);
    if (nearest && buf->seg)
        take_nearest(job, buf, start, end, y0, y1);
    for (long py = y0; py < y1; py++) {
        long r = py - buf->by0;
        float *cov = buf->cov + r * buf->w;
        const float *rgba = buf->rgba + r * buf->w * 4;
        float *row = job->canvas + py * job->w * 4;
        for (long px = buf->lo[r]; px < buf->hi[r] && brush; px += MEDIUM_CHUNK)
            paint_run(job, buf, r, py, px, buf->hi[r] - px < MEDIUM_CHUNK ? buf->hi[r] - px : MEDIUM_CHUNK, shade,
                      texture, cap_scale, cap_start, brush);
        for (long px = buf->lo[r]; px < buf->hi[r] && !brush; px++) {
            if (cov[px] <= 0.0f)
                continue;
            const float *c = rgba + 4 * px;
            double ink[4] = {c[0], c[1], c[2], 1.0};
            const float *uv = buf->uv ? buf->uv + (r * buf->w + px) * UV : NULL;
            if (shade)
                shade_colour(ink, shade, 2.0 * uv[0] - 1.0, uv[1], uv[2]);
            if (texture >= 0)
                brush_ink(job, texture, uv, ink);
            double alpha = (cov[px] < 1.0f ? (double)cov[px] : 1.0) * c[3] * ink[3], keep;
            float *out = row + px * 4;
            keep = 1.0 - alpha;
            for (int k = 0; k < 3; k++)
                out[k] = (float)(ink[k] * alpha + out[k] * keep);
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
    buf.fl = malloc(sizeof(long) * (size_t)buf.rows);
    int shaded = job->medium.height != NULL; /* where a path is shaded, textured or painted in a medium, each
                                                  pixel keeps its place on the path */
    for (long m = job->bins.start[band]; m < job->bins.start[band + 1] && !shaded; m++)
        shaded = job->heads[job->bins.items[m] * H_COUNT + H_SHADE] != 0;
    buf.uv = job->k > 0 || shaded ? malloc(sizeof(float) * UV * (size_t)(buf.rows * job->w)) : NULL;
    buf.fh = malloc(sizeof(long) * (size_t)buf.rows);
    buf.blocks = (job->w + CULL_BLOCK - 1) / CULL_BLOCK;
    buf.least = buf.uv ? malloc(sizeof(float) * (size_t)(buf.rows * buf.blocks)) : NULL; /* (none: no culling) */
    buf.seg = buf.uv ? malloc(sizeof(int32_t) * (size_t)(buf.rows * job->w)) : NULL; /* (none: written as it goes) */
    medium_brush *brush = job->medium.height ? malloc(sizeof *brush) : NULL;
    if (buf.cov && buf.rgba && buf.lo && buf.hi && buf.fl && buf.fh && (buf.uv || (job->k == 0 && !shaded))
        && (brush || !job->medium.height))
        for (long m = job->bins.start[band]; m < job->bins.start[band + 1]; m++)
            draw_path(job, &buf, job->heads + job->bins.items[m] * H_COUNT, job->bins.items[m], brush);
    free(brush);
    free(buf.cov);
    free(buf.rgba);
    free(buf.lo);
    free(buf.hi);
    free(buf.uv);
    free(buf.fl);
    free(buf.fh);
    free(buf.least);
    free(buf.seg);
}
