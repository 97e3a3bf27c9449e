/* strokes-relax --brush's compositing (strokefmt/methods/haeberli/relax_textured.py, Canvas.composite): the
 * pixels of a region from the strokes that reach it, one stroke left out and what its paint would do there.
 * The same float32 operations in the same order as the numpy reference (Canvas.composite_numpy), so the two
 * give the same bits: out = out * through, then + paint; G0 = cover * out and G1 = cover * tint rounded from
 * double, then each times what every later stroke lets through. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>

#include "bindings.h"

#define MAX_SIDE (1L << 16)

typedef struct {
    float *out, *g0, *g1;
    long x0, y0, w, h;
} region_t;

/* (ox0, oy0, ox1, oy1): box b (x0, y0, x1, y1) clipped to the region; 0 when they do not meet. */
static int overlap(const region_t *r, const long long *b, long *o)
{
    o[0] = b[0] > r->x0 ? (long)b[0] : r->x0;
    o[1] = b[1] > r->y0 ? (long)b[1] : r->y0;
    o[2] = b[2] < r->x0 + r->w ? (long)b[2] : r->x0 + r->w;
    o[3] = b[3] < r->y0 + r->h ? (long)b[3] : r->y0 + r->h;
    return o[0] < o[2] && o[1] < o[3];
}

/* The left-out stroke: its cover (and tint, or none) over box b start G0 and G1. */
static void begin_left_out(region_t *r, const long long *b, const double *cover, const double *tint)
{
    long o[4];
    if (!overlap(r, b, o))
        return;
    long bw = (long)(b[2] - b[0]);
    for (long y = o[1]; y < o[3]; y++)
        for (long x = o[0]; x < o[2]; x++) {
            long p = ((y - r->y0) * r->w + (x - r->x0)) * 3, q = (y - (long)b[1]) * bw + (x - (long)b[0]);
            double c = cover[q];
            for (int ch = 0; ch < 3; ch++) {
                r->g0[p + ch] = (float)(c * (double)r->out[p + ch]);
                r->g1[p + ch] = (float)(tint ? c * tint[q * 3 + ch] : c);
            }
        }
}

/* A stroke's layer (through, premultiplied paint: 4 floats a pixel over box b) laid on the region. */
static void lay(region_t *r, const long long *b, const float *layer, int started)
{
    long o[4];
    if (!overlap(r, b, o))
        return;
    long bw = (long)(b[2] - b[0]);
    for (long y = o[1]; y < o[3]; y++)
        for (long x = o[0]; x < o[2]; x++) {
            long p = ((y - r->y0) * r->w + (x - r->x0)) * 3;
            const float *l = layer + ((y - (long)b[1]) * bw + (x - (long)b[0])) * 4;
            float t = l[0];
            for (int ch = 0; ch < 3; ch++) {
                if (started) {
                    r->g0[p + ch] *= t;
                    r->g1[p + ch] *= t;
                }
                r->out[p + ch] = r->out[p + ch] * t;
                r->out[p + ch] += l[1 + ch];
            }
        }
}

static int valid_box(const long long *b, const char *what)
{
    if (b[0] <= b[2] && b[1] <= b[3] && b[2] - b[0] <= MAX_SIDE && b[3] - b[1] <= MAX_SIDE)
        return 1;
    PyErr_Format(PyExc_ValueError, "texture_composite: %s is not a box", what);
    return 0;
}

/* Each reaching stroke in order: the left-out one starts G0 and G1, the others are laid on. */
static int composite(region_t *r, PyObject *layers, const long long *boxes, long n, const long long *reach,
                     long nreach, long skip, const long long *skip_box, const double *cover, const double *tint)
{
    int started = 0;
    for (long k = 0; k < nreach; k++) {
        long long j = reach[k];
        if (j < 0 || j >= n) {
            PyErr_SetString(PyExc_ValueError, "texture_composite: a stroke index out of range");
            return 0;
        }
        if (j == skip) {
            begin_left_out(r, skip_box, cover, tint);
            started = 1;
            continue;
        }
        const long long *b = boxes + 4 * j;
        if (!valid_box(b, "a stroke's box"))
            return 0;
        Py_buffer view;
        if (PyObject_GetBuffer(PyList_GET_ITEM(layers, j), &view, PyBUF_C_CONTIGUOUS) < 0)
            return 0;
        Py_ssize_t need = (Py_ssize_t)((b[2] - b[0]) * (b[3] - b[1]) * 4);
        int fits = view.itemsize == 4 && view.len >= need * 4;
        if (fits)
            lay(r, b, view.buf, started);
        PyBuffer_Release(&view);
        if (!fits) {
            PyErr_SetString(PyExc_ValueError, "texture_composite: a layer smaller than its box");
            return 0;
        }
    }
    return 1;
}

PyObject *py_texture_composite(PyObject *self, PyObject *args)
{
    PyObject *out_o, *g0_o, *g1_o, *bg_o, *layers, *boxes_o, *reach_o, *skip_box_o, *cover_o, *tint_o;
    long x0, y0, x1, y1, n, nreach, skip;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OOOllllOO!OlOllOOO", &out_o, &g0_o, &g1_o, &x0, &y0, &x1, &y1, &bg_o, &PyList_Type,
                          &layers, &boxes_o, &n, &reach_o, &nreach, &skip, &skip_box_o, &cover_o, &tint_o))
        return NULL;
    region_t r = {.x0 = x0, .y0 = y0, .w = x1 - x0, .h = y1 - y0};
    if (r.w < 0 || r.h < 0 || r.w > MAX_SIDE || r.h > MAX_SIDE || n < 0 || nreach < 0 || PyList_GET_SIZE(layers) != n) {
        PyErr_SetString(PyExc_ValueError, "texture_composite: bad sizes");
        return NULL;
    }
    long pixels = r.w * r.h;
    const double *bg = NULL, *cover = NULL, *tint = NULL;
    const long long *boxes = NULL, *reach = NULL, *skip_box = NULL;
    int ok = (r.out = take(&b, out_o, 4, pixels * 3, 1, "out")) && (bg = take(&b, bg_o, 8, 3, 0, "background"))
          && (boxes = take(&b, boxes_o, 8, n * 4, 0, "boxes")) && (reach = take(&b, reach_o, 8, nreach, 0, "reach"));
    if (ok && skip >= 0) {
        ok = (r.g0 = take(&b, g0_o, 4, pixels * 3, 1, "g0")) && (r.g1 = take(&b, g1_o, 4, pixels * 3, 1, "g1"))
          && (skip_box = take(&b, skip_box_o, 8, 4, 0, "box")) && valid_box(skip_box, "the box");
        long long cells = ok ? (skip_box[2] - skip_box[0]) * (skip_box[3] - skip_box[1]) : 0;
        ok = ok && (cover = take(&b, cover_o, 8, cells, 0, "cover"))
          && (tint_o == Py_None || (tint = take(&b, tint_o, 8, cells * 3, 0, "tint")));
    }
    if (ok) {
        for (long p = 0; p < pixels; p++)
            for (int ch = 0; ch < 3; ch++)
                r.out[p * 3 + ch] = (float)bg[ch];
        ok = composite(&r, layers, boxes, n, reach, nreach, skip, skip_box, cover, tint);
    }
    return done(&b, ok);
}

/* The first tap's index along an axis of a padded image of len cells (clamped: far outside is the border). */
static inline long first_tap(double fl, long len)
{
    return fl < -2.0 ? -2 : (fl > (double)len ? len : (long)fl);
}

/* A stroke's planes over box x0..x1, y0..y1 (strokefmt/methods/haeberli/relax_brush.py, Marks.coverage): its
 * brush image laid along (ux, uy) over length by width about (cx, cy), each plane bilinear as
 * strokefmt.render.textures.bilinear_planes samples it, in its order of operations. */
static void coverage(const float *planes, long hp, long wp, long np_, double cx, double cy, double ux, double uy,
                     double length, double width, long x0, long y0, long x1, long y1, double *out)
{
    double th = (double)(hp - 2), tw = (double)(wp - 2);
    double along_scale = length > 1e-9 ? length : 1e-9, across_scale = width > 1e-9 ? width : 1e-9;
    for (long y = y0; y < y1; y++)
        for (long x = x0; x < x1; x++) {
            double dx = ((double)x + 0.5) - cx, dy = ((double)y + 0.5) - cy;
            double along = dx * ux + dy * uy, across = dx * uy - dy * ux;
            double u = (along / along_scale + 0.5) * tw - 0.5, v = (0.5 - across / across_scale) * th - 0.5;
            double fu0 = floor(u), fv0 = floor(v);
            long iu = first_tap(fu0, wp), iv = first_tap(fv0, hp);
            double fu = u - fu0, fv = v - fv0;
            double w[4] = {(1 - fu) * (1 - fv), fu * (1 - fv), (1 - fu) * fv, fu * fv};
            long du[4] = {0, 1, 0, 1}, dv[4] = {0, 0, 1, 1};
            double *o = out + ((y - y0) * (x1 - x0) + (x - x0)) * np_;
            for (long c = 0; c < np_; c++)
                o[c] = 0.0;
            for (int t = 0; t < 4; t++) {
                long uu = iu + du[t] + 1, vv = iv + dv[t] + 1;
                uu = uu < 0 ? 0 : (uu > wp - 1 ? wp - 1 : uu);
                vv = vv < 0 ? 0 : (vv > hp - 1 ? hp - 1 : vv);
                const float *p = planes + (vv * wp + uu) * np_;
                for (long c = 0; c < np_; c++)
                    o[c] += (double)p[c] * w[t];
            }
        }
}

PyObject *py_texture_coverage(PyObject *self, PyObject *args)
{
    PyObject *planes_o, *out_o;
    long hp, wp, np_, x0, y0, x1, y1;
    double cx, cy, ux, uy, length, width;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OlllddddddllllO", &planes_o, &hp, &wp, &np_, &cx, &cy, &ux, &uy, &length, &width,
                          &x0, &y0, &x1, &y1, &out_o))
        return NULL;
    if (hp < 3 || wp < 3 || np_ < 1 || np_ > 8 || hp > MAX_SIDE || wp > MAX_SIDE || x1 < x0 || y1 < y0
        || x1 - x0 > MAX_SIDE || y1 - y0 > MAX_SIDE) {
        PyErr_SetString(PyExc_ValueError, "texture_coverage: bad sizes");
        return NULL;
    }
    const float *planes = NULL;
    double *out = NULL;
    int ok = (planes = take(&b, planes_o, 4, hp * wp * np_, 0, "planes"))
          && (out = take(&b, out_o, 8, (x1 - x0) * (y1 - y0) * np_, 1, "out"));
    if (ok)
        coverage(planes, hp, wp, np_, cx, cy, ux, uy, length, width, x0, y0, x1, y1, out);
    return done(&b, ok);
}
