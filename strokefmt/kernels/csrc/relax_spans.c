/* strokes-relax's shapes as spans of rows: a pixel (x, y) is in a shape when its centre (x + 0.5, y + 0.5) is.
 * Each kind is reduced once to corners, an ellipse or capsules, then cut row by row. */
#include <math.h>

#include "relax.h"

typedef struct {
    int kind, corners, capsules;
    double x[BEZIER_SEGMENTS + 1], y[BEZIER_SEGMENTS + 1]; /* corners, or the capsules' ends */
    double cx, cy, ax, ay, bx, by, rx, ry;                 /* an ellipse: centre, unit axes, radii */
    double radius;                                         /* the capsules' half width */
    double ymin, ymax;
} outline;

static void axes(double degrees, double *ax, double *ay, double *bx, double *by)
{
    double t = degrees * M_PI / 180.0;
    *ax = cos(t), *ay = -sin(t), *bx = sin(t), *by = cos(t);
}

static void corners(outline *o, const double *xs, const double *ys, int m)
{
    o->corners = m;
    o->ymin = INFINITY, o->ymax = -INFINITY;
    for (int k = 0; k < m; k++) {
        o->x[k] = xs[k], o->y[k] = ys[k];
        o->ymin = fmin(o->ymin, ys[k]), o->ymax = fmax(o->ymax, ys[k]);
    }
}

static void make_outline(const shape_t *s, outline *o)
{
    const double *p = s->p;
    double xs[4], ys[4];
    o->kind = s->kind, o->corners = o->capsules = 0;
    switch (s->kind) {
    case SH_TRIANGLE: case SH_POLYGON:
        for (int k = 0; k < (s->kind == SH_TRIANGLE ? 3 : 4); k++)
            xs[k] = p[2 * k], ys[k] = p[2 * k + 1];
        corners(o, xs, ys, s->kind == SH_TRIANGLE ? 3 : 4);
        break;
    case SH_RECTANGLE:
        xs[0] = xs[3] = p[0], xs[1] = xs[2] = p[2], ys[0] = ys[1] = p[1], ys[2] = ys[3] = p[3];
        corners(o, xs, ys, 4);
        break;
    case SH_ROTATED_RECTANGLE: {
        double ax, ay, bx, by;
        axes(p[4], &ax, &ay, &bx, &by);
        for (int k = 0; k < 4; k++) {
            double u = (k == 0 || k == 3) ? -p[2] : p[2], v = k < 2 ? -p[3] : p[3];
            xs[k] = p[0] + u * ax + v * bx, ys[k] = p[1] + u * ay + v * by;
        }
        corners(o, xs, ys, 4);
        break;
    }
    case SH_LINE: case SH_BEZIER: {
        int n = s->kind == SH_LINE ? 1 : BEZIER_SEGMENTS;
        o->capsules = n, o->radius = 0.5 * (s->kind == SH_LINE ? p[4] : p[6]);
        o->ymin = INFINITY, o->ymax = -INFINITY;
        for (int k = 0; k <= n; k++) {
            double t = (double)k / n;
            o->x[k] = n == 1 ? p[2 * k] : (1 - t) * (1 - t) * p[0] + 2 * t * (1 - t) * p[2] + t * t * p[4];
            o->y[k] = n == 1 ? p[2 * k + 1] : (1 - t) * (1 - t) * p[1] + 2 * t * (1 - t) * p[3] + t * t * p[5];
            o->ymin = fmin(o->ymin, o->y[k] - o->radius), o->ymax = fmax(o->ymax, o->y[k] + o->radius);
        }
        break;
    }
    default: /* ellipses and circles */
        o->cx = p[0], o->cy = p[1], o->rx = p[2], o->ry = s->kind == SH_CIRCLE ? p[2] : p[3];
        axes(s->kind == SH_ROTATED_ELLIPSE ? p[4] : 0.0, &o->ax, &o->ay, &o->bx, &o->by);
        double ey = sqrt(o->rx * o->rx * o->ay * o->ay + o->ry * o->ry * o->by * o->by);
        o->ymin = o->cy - ey, o->ymax = o->cy + ey;
    }
}

/* Where the line y = yc crosses the closed polygon xs, ys: the crossings, unsorted. */
static int crossings(const double *xs, const double *ys, int m, double yc, double *out)
{
    int n = 0;
    for (int k = 0; k < m; k++) {
        int j = (k + 1) % m;
        if ((ys[k] <= yc && yc < ys[j]) || (ys[j] <= yc && yc < ys[k]))
            out[n++] = xs[k] + (yc - ys[k]) * (xs[j] - xs[k]) / (ys[j] - ys[k]);
    }
    return n;
}

static void sort(double *v, int n)
{
    for (int i = 1; i < n; i++)
        for (int j = i; j > 0 && v[j - 1] > v[j]; j--) {
            double t = v[j];
            v[j] = v[j - 1], v[j - 1] = t;
        }
}

/* The capsule of half width r from (x1, y1) to (x2, y2) on the line y = yc: 1 and [lo, hi], or 0. */
static int capsule_row(double x1, double y1, double x2, double y2, double r, double yc, double *lo, double *hi)
{
    double l = INFINITY, h = -INFINITY, ends[2][2] = {{x1, y1}, {x2, y2}};
    for (int e = 0; e < 2; e++) {
        double dy = yc - ends[e][1];
        if (dy * dy <= r * r) {
            double dx = sqrt(r * r - dy * dy);
            l = fmin(l, ends[e][0] - dx), h = fmax(h, ends[e][0] + dx);
        }
    }
    double len = hypot(x2 - x1, y2 - y1);
    if (len > 0) {
        double nx = -(y2 - y1) / len * r, ny = (x2 - x1) / len * r, cut[4];
        double xs[4] = {x1 + nx, x2 + nx, x2 - nx, x1 - nx}, ys[4] = {y1 + ny, y2 + ny, y2 - ny, y1 - ny};
        int n = crossings(xs, ys, 4, yc, cut);
        for (int k = 0; k < n; k++)
            l = fmin(l, cut[k]), h = fmax(h, cut[k]);
    }
    *lo = l, *hi = h;
    return l <= h;
}

/* The intervals of outline o on the line y = yc, sorted and not overlapping; returns their count. */
static int row_intervals(const outline *o, double yc, double *lo, double *hi)
{
    double cut[BEZIER_SEGMENTS + 1];
    if (o->corners) {
        int n = crossings(o->x, o->y, o->corners, yc, cut);
        sort(cut, n);
        for (int k = 0; k + 1 < n; k += 2)
            lo[k / 2] = cut[k], hi[k / 2] = cut[k + 1];
        return n / 2;
    }
    if (o->capsules) {
        int n = 0;
        for (int k = 0; k < o->capsules; k++)
            if (capsule_row(o->x[k], o->y[k], o->x[k + 1], o->y[k + 1], o->radius, yc, &lo[n], &hi[n])) {
                int j = n++; /* insertion by start, then merged below */
                for (; j > 0 && lo[j - 1] > lo[j]; j--) {
                    double a = lo[j], b = hi[j];
                    lo[j] = lo[j - 1], hi[j] = hi[j - 1], lo[j - 1] = a, hi[j - 1] = b;
                }
            }
        int m = 0;
        for (int k = 0; k < n; k++)
            if (m && lo[k] <= hi[m - 1])
                hi[m - 1] = fmax(hi[m - 1], hi[k]);
            else
                lo[m] = lo[k], hi[m] = hi[k], m++;
        return m;
    }
    /* ellipse: (u / rx)^2 + (v / ry)^2 <= 1 with u, v the offset along the axes, quadratic in dx */
    double dy = yc - o->cy, irx = 1.0 / (o->rx * o->rx), iry = 1.0 / (o->ry * o->ry);
    double qa = o->ax * o->ax * irx + o->bx * o->bx * iry;
    double qb = 2.0 * dy * (o->ax * o->ay * irx + o->bx * o->by * iry);
    double qc = dy * dy * (o->ay * o->ay * irx + o->by * o->by * iry) - 1.0, disc = qb * qb - 4 * qa * qc;
    if (disc < 0)
        return 0;
    lo[0] = o->cx + (-qb - sqrt(disc)) / (2 * qa), hi[0] = o->cx + (-qb + sqrt(disc)) / (2 * qa);
    return 1;
}

long shape_spans(const shape_t *s, const frame_t *f, span_t *out)
{
    outline o;
    make_outline(s, &o);
    double lo[BEZIER_SEGMENTS], hi[BEZIER_SEGMENTS];
    long n = 0, ya = clamp_long(ceil(o.ymin - 0.5), 0, f->h), yb = clamp_long(floor(o.ymax - 0.5), -1, f->h - 1);
    for (long y = ya; y <= yb; y++) {
        int m = row_intervals(&o, y + 0.5, lo, hi);
        for (int k = 0; k < m && k < SPANS_PER_ROW; k++) {
            double x0 = fmax(0.0, ceil(lo[k] - 0.5)), x1 = fmin((double)f->w, floor(hi[k] - 0.5) + 1.0);
            if (x0 < x1 && (n == 0 || out[n - 1].y != y || out[n - 1].x1 <= (int)x0))
                out[n++] = (span_t){(int)y, (int)x0, (int)x1};
            else if (x0 < x1 && out[n - 1].x1 < (int)x1)
                out[n - 1].x1 = (int)x1; /* overlapping the span before once rounded */
        }
    }
    return n;
}
