/* Row spans: the columns of one row that a stroke's reach meets, so kernels skip the corners of its box.
 * Inline, so that in a stroke's loop over its rows the divisions by its direction are made once. */
#ifndef STROKEFMT_SPANS_H
#define STROKEFMT_SPANS_H

#include <math.h>

/* Narrow [lo, hi] to the dx where lo_v <= dx * slope + offset <= hi_v. */
static inline void narrow(double slope, double offset, double lo_v, double hi_v, double *lo, double *hi)
{
    if (fabs(slope) < 1e-12) {
        if (offset < lo_v || offset > hi_v)
            *hi = -1e300;
        return;
    }
    double inv = 1.0 / slope, t0 = (lo_v - offset) * inv, t1 = (hi_v - offset) * inv;
    if (t0 > t1) {
        double t = t0;
        t0 = t1;
        t1 = t;
    }
    *lo = *lo > t0 ? *lo : t0;
    *hi = *hi < t1 ? *hi : t1;
}

static inline void row_span(const reach *r, double cx, double ux, double uy, double dy, long *x0, long *x1)
{
    double lo = -1e300, hi = 1e300;
    if (r->r > 0) {
        double q = r->r * r->r - dy * dy;
        if (q < 0) {
            *x1 = *x0;
            return;
        }
        hi = sqrt(q);
        lo = -hi;
    } else {
        narrow(ux, dy * uy, r->al0, r->al1, &lo, &hi);    /* along = dx ux + dy uy */
        narrow(uy, -dy * ux, r->ac0, r->ac1, &lo, &hi);   /* across = dx uy - dy ux */
    }
    if (hi < lo) {
        *x1 = *x0;
        return;
    }
    /* pixel px has dx = px + 0.5 - cx: the pixels with dx in [lo, hi], and a hair more for rounding */
    double from = ceil(cx + lo - 0.5 - 1e-9), to = floor(cx + hi - 0.5 + 1e-9) + 1;
    from = from > *x0 ? from : (double)*x0;
    from = from < *x1 ? from : (double)*x1;
    to = to < *x1 ? to : (double)*x1;
    to = to > from ? to : from;
    long first = (long)from, end = (long)to;
    *x0 = first;
    *x1 = end;
}

#endif
