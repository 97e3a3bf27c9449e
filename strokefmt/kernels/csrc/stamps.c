/* Stamp brushes: coverage clip(0.5 - d, 0, 1) from the signed distance d (pixels)
 * to the brush outline, composited "over" in painter's order.  The distances are
 * those of strokefmt/render/stamp_numpy.py, so the two agree to float rounding. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "kernels.h"

static double polyline_distance(const double *pts, long count, double along, double across)
{
    double best = 1e30;
    for (long m = 0; m + 1 < count; m++) {
        double ax = pts[2 * m], ay = pts[2 * m + 1];
        double vx = pts[2 * m + 2] - ax, vy = pts[2 * m + 3] - ay;
        double h = ((along - ax) * vx + (across - ay) * vy) / fmax(vx * vx + vy * vy, 1e-12);
        h = fmin(fmax(h, 0.0), 1.0);
        double ex = along - ax - h * vx, ey = across - ay - h * vy;
        double d = sqrt(ex * ex + ey * ey);
        if (d < best)
            best = d;
    }
    return best;
}

static double signed_distance(const stamp_job *job, long j, const double *p, double dx, double dy)
{
    double along = dx * p[P_UX] + dy * p[P_UY];
    double across = dx * p[P_UY] - dy * p[P_UX];
    double a = p[P_A], b = p[P_B];

    switch ((int)p[P_KIND]) {
    case K_CIRCLE:
        return sqrt(along * along + across * across) - a;
    case K_ELLIPSE: {
        double k = sqrt((along / a) * (along / a) + (across / b) * (across / b));
        if (k <= 0.0)
            return -fmin(a, b);
        double ga = along / (a * a), gb = across / (b * b);
        return (k - 1.0) * k / fmax(sqrt(ga * ga + gb * gb), 1e-12);
    }
    case K_RECT:
    case K_LINE: {
        double qx = fabs(along) - a, qy = fabs(across) - b;
        double ox = fmax(qx, 0.0), oy = fmax(qy, 0.0);
        return sqrt(ox * ox + oy * oy) + fmin(fmax(qx, qy), 0.0);
    }
    case K_POLYGON: {
        int n = p[P_SIDES] < 3 ? 3 : (int)p[P_SIDES];
        double sector = 2.0 * M_PI / n;
        double local = fmod(atan2(across, along) + M_PI / n, sector);
        if (local < 0)
            local += sector; /* Python's floored modulo */
        local -= M_PI / n;
        return sqrt(along * along + across * across) * cos(local) - a * cos(M_PI / n);
    }
    case K_POINTS: {
        double dot = fmax(a / 5.0, 0.6), best = 1e30;
        const double *offsets = job->dots + j * job->ndots * 2;
        for (long m = 0; m < job->ndots; m++) {
            double ex = dx - offsets[2 * m], ey = dy - offsets[2 * m + 1];
            double d = sqrt(ex * ex + ey * ey) - dot;
            if (d < best)
                best = d;
        }
        return best;
    }
    default: /* curve: distance to the polyline through the Bezier, minus half the width */
        return polyline_distance(job->curve + j * job->ncurve * 2, job->ncurve, along, across) - b;
    }
}

/* The rows [y0, y1) and columns [x0, x1) of stroke p clipped to the band and the canvas. */
static int clip_box(const double *p, long w, long by0, long by1, long *x0, long *x1, long *y0, long *y1)
{
    *y0 = (long)p[P_Y0] > by0 ? (long)p[P_Y0] : by0;
    *y1 = (long)p[P_Y1] < by1 ? (long)p[P_Y1] : by1;
    *x0 = (long)p[P_X0] > 0 ? (long)p[P_X0] : 0;
    *x1 = (long)p[P_X1] < w ? (long)p[P_X1] : w;
    return *y0 < *y1 && *x0 < *x1;
}

static reach stamp_reach(const stamp_job *job, long j, const double *p)
{
    double a = p[P_A], b = p[P_B];
    switch ((int)p[P_KIND]) {
    case K_CIRCLE:
        return (reach){.r = a + 0.5};
    case K_POLYGON: /* d >= (r - a) cos(pi / n) with cos(pi / n) >= 1/2 */
        return (reach){.r = a + 1.0};
    case K_POINTS: /* dots of radius max(a / 5, 0.6) within 0.85 a of the centre */
        return (reach){.r = a + fmax(a / 5.0, 0.6) + 0.5};
    case K_CURVE: { /* the polyline's box, widened by half the width */
        const double *pts = job->curve + j * job->ncurve * 2;
        reach r = {.r = 0.0, .al0 = 1e300, .al1 = -1e300, .ac0 = 1e300, .ac1 = -1e300};
        for (long m = 0; m < job->ncurve; m++) {
            r.al0 = fmin(r.al0, pts[2 * m] - b - 0.5);
            r.al1 = fmax(r.al1, pts[2 * m] + b + 0.5);
            r.ac0 = fmin(r.ac0, pts[2 * m + 1] - b - 0.5);
            r.ac1 = fmax(r.ac1, pts[2 * m + 1] + b + 0.5);
        }
        return r;
    }
    case K_ELLIPSE: /* the distance estimate is at least the excess along either axis, less than a pixel off */
        return (reach){.r = 0.0, .al0 = -a - 1.5, .al1 = a + 1.5, .ac0 = -b - 1.5, .ac1 = b + 1.5};
    default: /* rect, line: d >= max(|along| - a, |across| - b) */
        return (reach){.r = 0.0, .al0 = -a - 0.5, .al1 = a + 0.5, .ac0 = -b - 0.5, .ac1 = b + 0.5};
    }
}

static inline void over(float *px, double r, double g, double b, double alpha)
{
    double keep = 1.0 - alpha;
    px[0] = (float)(r * alpha + px[0] * keep);
    px[1] = (float)(g * alpha + px[1] * keep);
    px[2] = (float)(b * alpha + px[2] * keep);
    px[3] = (float)(alpha + px[3] * keep);
}

typedef float float4 __attribute__((vector_size(16)));
typedef double double4 __attribute__((vector_size(32)));

/* A flat stamp's row over the pixels: coverage cov[i] in (0, 1] of opacity alpha; a pixel it does not cover
 * is left as it is, which over() with alpha 0 does to the bit, so the loop needs no branch. */
static inline __attribute__((always_inline)) void over_row(float *restrict px, double r, double g, double b,
                                                           double alpha, const double *restrict cov, long count)
{
    /* over() as one four-lane operation a pixel (its alpha lane is 1.0 * alpha, the same double): each lane
     * the same multiply, add and rounding as the scalar code */
    const double4 colour = {r, g, b, 1.0};
    for (int i = 0; i < (int)count; i++) {
        double c = cov[i] <= 0.0 ? 0.0 : (cov[i] < 1.0 ? cov[i] : 1.0), a = c * alpha, keep = 1.0 - a;
        float4 f;
        memcpy(&f, px + 4 * i, sizeof f);
        double4 mixed = colour * a + __builtin_convertvector(f, double4) * keep;
        f = __builtin_convertvector(mixed, float4);
        memcpy(px + 4 * i, &f, sizeof f);
    }
}

/* The pixel at (dx, dy) from stamp p's centre painted in the medium: u along from the stamp's start (its
 * back, against its direction) to its end, v across, and the medium's streaks, dry tail and paint. */
static void medium_pixel(const medium_brush *brush, const double *p, double dx, double dy, double rgb[3],
                         double *alpha, float *height)
{
    double along = dx * p[P_UX] + dy * p[P_UY], across = dx * p[P_UY] - dy * p[P_UX];
    medium_paint(brush, along / brush->length + 0.5, 2.0 * across / brush->width, -1e30, rgb, alpha, height);
}

/* The brush of stamp j in the medium (its mark: seed, length and width in pixels). */
static void stamp_brush(const stamp_job *job, long j, medium_brush *brush)
{
    const double *mark = job->medium.marks + 3 * j;
    medium_brush_init(brush, job->medium.m, mark[0], mark[1], mark[2]);
}

/* A row of a plain stamp in the medium: coverage cov over the columns [x0, x1). */
static inline __attribute__((always_inline)) void paint_row(const stamp_job *job, const medium_brush *brush,
                                                            const double *p, long py, double dy, long x0, long x1,
                                                            const double *cov)
{
    float *row = job->canvas + py * job->w * 4, *height = job->medium.height + py * job->w;
    for (long c0 = x0; c0 < x1; c0 += MEDIUM_CHUNK) {
        long n = x1 - c0 < MEDIUM_CHUNK ? x1 - c0 : MEDIUM_CHUNK;
        double u[MEDIUM_CHUNK], v[MEDIUM_CHUNK], tone[MEDIUM_CHUNK], alpha[MEDIUM_CHUNK], inside[MEDIUM_CHUNK];
        for (long i = 0; i < n; i++) { /* a pixel it does not cover keeps its paint: alpha 0 lays none */
            double dx = c0 + i + 0.5 - p[P_CX], c = cov[c0 + i - x0];
            u[i] = (dx * p[P_UX] + dy * p[P_UY]) / brush->length + 0.5; /* (divisions: as bristles.py) */
            v[i] = 2.0 * (dx * p[P_UY] - dy * p[P_UX]) / brush->width;
            alpha[i] = c <= 0.0 ? 0.0 : (c < 1.0 ? c : 1.0) * p[P_ALPHA];
            inside[i] = c - 0.5;
        }
        medium_row(brush, n, u, v, inside, tone, alpha, height + c0);
        double rgb[3] = {p[P_RED], p[P_GREEN], p[P_BLUE]};
        medium_lay_row(brush, row + c0 * 4, rgb, tone, alpha, n); /* (alpha 0 where it does not cover) */
    }
}

/* Coverage of the pixels [x0, x1) of one row by a rect (or line), circle or ellipse, in closed loops the
 * compiler can vectorize; along and across step by ux and uy from pixel to pixel.  The loops run on to a
 * multiple of eight pixels (cov has room for it), so that no row ends in a loop of single pixels: rows are
 * short, and their ends cost more than their middles (measured: 6 % of a video frame's stamps). */
static inline __attribute__((always_inline)) void cover_row(int kind, const double *p, double dx0, double dy, long count, double *restrict cov)
{
    int n = ((int)count + 7) & ~7; /* an int counter: its conversion to double vectorizes, a long's does not */
    double ux = p[P_UX], uy = p[P_UY], a = p[P_A], b = p[P_B];
    double along0 = dx0 * ux + dy * uy, across0 = dx0 * uy - dy * ux;
    if (kind == K_CIRCLE) {
        for (int i = 0; i < n; i++) {
            double al = along0 + i * ux, ac = across0 + i * uy;
            cov[i] = 0.5 - (sqrt(al * al + ac * ac) - a);
        }
    } else if (kind == K_ELLIPSE) {
        double ia = 1.0 / a, ib = 1.0 / b, ia2 = ia * ia, ib2 = ib * ib, floor_d = a < b ? -a : -b;
        for (int i = 0; i < n; i++) {
            double al = along0 + i * ux, ac = across0 + i * uy;
            double k = sqrt((al * ia) * (al * ia) + (ac * ib) * (ac * ib));
            double g = sqrt((al * ia2) * (al * ia2) + (ac * ib2) * (ac * ib2));
            g = g > 1e-12 ? g : 1e-12;
            cov[i] = 0.5 - (k > 0.0 ? (k - 1.0) * k / g : floor_d);
        }
    } else { /* rect, line */
        for (int i = 0; i < n; i++) {
            double qx = fabs(along0 + i * ux) - a, qy = fabs(across0 + i * uy) - b;
            double ox = qx > 0.0 ? qx : 0.0, oy = qy > 0.0 ? qy : 0.0, inner = qx > qy ? qx : qy;
            cov[i] = 0.5 - (sqrt(ox * ox + oy * oy) + (inner < 0.0 ? inner : 0.0));
        }
    }
}

static inline __attribute__((always_inline)) void stamp_row(const stamp_job *job, long j, const double *p, const reach *r, long py, double *cov,
                                                            const medium_brush *brush)
{
    long x0 = (long)p[P_X0] > 0 ? (long)p[P_X0] : 0, x1 = (long)p[P_X1] < job->w ? (long)p[P_X1] : job->w;
    double dy = py + 0.5 - p[P_CY];
    row_span(r, p[P_CX], p[P_UX], p[P_UY], dy, &x0, &x1);
    if (x1 <= x0)
        return;
    int kind = (int)p[P_KIND];
    if (kind == K_CIRCLE || kind == K_ELLIPSE || kind == K_RECT || kind == K_LINE)
        cover_row(kind, p, x0 + 0.5 - p[P_CX], dy, x1 - x0, cov);
    else
        for (long px = x0; px < x1; px++)
            cov[px - x0] = 0.5 - signed_distance(job, j, p, px + 0.5 - p[P_CX], dy);
    float *row = job->canvas + py * job->w * 4;
    if (brush) {
        paint_row(job, brush, p, py, dy, x0, x1, cov);
        return;
    }
    over_row(row + x0 * 4, p[P_RED], p[P_GREEN], p[P_BLUE], p[P_ALPHA], cov, x1 - x0);
}

/* (an AVX2 clone where the processor has it: the row loops, inlined, run four doubles at a time) */
__attribute__((target_clones("avx2", "default"))) void stamp_band(void *arg, long band)
{
    const stamp_job *job = arg;
    long by0 = band * job->band_rows;
    long by1 = by0 + job->band_rows < job->h ? by0 + job->band_rows : job->h;
    double *cov = malloc(sizeof(double) * (size_t)((job->w > 0 ? job->w : 1) + 8)); /* (cover_row runs on) */
    medium_brush *brush = job->medium.height ? malloc(sizeof *brush) : NULL;
    if (!cov || (job->medium.height && !brush)) { /* (no memory: the band stays unpainted, as the caller's bins would have) */
        free(cov);
        free(brush);
        return;
    }

    for (long m = job->bins.start[band]; m < job->bins.start[band + 1]; m++) {
        long j = job->bins.items[m];
        const double *p = job->p + j * P_COUNT;
        long y0 = (long)p[P_Y0] > by0 ? (long)p[P_Y0] : by0, y1 = (long)p[P_Y1] < by1 ? (long)p[P_Y1] : by1;
        reach r = stamp_reach(job, j, p);
        if (brush && y0 < y1)
            stamp_brush(job, j, brush);
        for (long py = y0; py < y1; py++)
            stamp_row(job, j, p, &r, py, cov, brush);
    }
    free(cov);
    free(brush);
}

void texture_band(void *arg, long band)
{
    const stamp_job *job = arg;
    long by0 = band * job->band_rows;
    long by1 = by0 + job->band_rows < job->h ? by0 + job->band_rows : job->h;
    medium_brush *brush = job->medium.height ? malloc(sizeof *brush) : NULL;
    if (job->medium.height && !brush)
        return;

    for (long m = job->bins.start[band]; m < job->bins.start[band + 1]; m++) {
        long j = job->bins.items[m];
        const double *p = job->p + j * P_COUNT;
        long t = (long)p[P_KIND], x0, x1, y0, y1;
        if (t < 0 || t >= job->k || !clip_box(p, job->w, by0, by1, &x0, &x1, &y0, &y1))
            continue;
        long th = job->sizes[3 * t], tw = job->sizes[3 * t + 1];
        long flags = job->sizes[3 * t + 2];
        int grey = (flags & BRUSH_GREY) != 0;
        if (th > job->ih || tw > job->iw)
            continue;
        if (brush)
            stamp_brush(job, j, brush);
        for (long py = y0; py < y1; py++) {
            double dy = py + 0.5 - p[P_CY];
            float *row = job->canvas + py * job->w * 4;
            for (long px = x0; px < x1; px++) {
                double dx = px + 0.5 - p[P_CX];
                double along = dx * p[P_UX] + dy * p[P_UY], across = dx * p[P_UY] - dy * p[P_UX];
                double u = (along / p[P_A] + 0.5) * tw - 0.5, v = (0.5 - across / p[P_B]) * th - 0.5;
                if (u <= -1.0 || u >= tw || v <= -1.0 || v >= th)
                    continue;
                double sample[4];
                brush_sample(job->images, job->ih, job->iw, t, th, tw, u, v, sample, flags);
                if (sample[3] <= 0.0)
                    continue;
                double rgb[3] = {p[P_RED], p[P_GREEN], p[P_BLUE]};
                if (!grey) /* an RGBA brush tints the stroke's colour (its colour premultiplied in the atlas) */
                    for (int c = 0; c < 3; c++)
                        rgb[c] *= sample[c] / sample[3];
                double alpha = sample[3] * p[P_ALPHA];
                if (brush) {
                    medium_pixel(brush, p, dx, dy, rgb, &alpha, job->medium.height + py * job->w + px);
                    medium_lay(brush, row + px * 4, rgb, alpha);
                } else
                    over(row + px * 4, rgb[0], rgb[1], rgb[2], alpha);
            }
        }
    }
    free(brush);
}
