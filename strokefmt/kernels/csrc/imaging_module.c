/* The photo analysis's kernels (imaging.h) for Python: buffers checked against their sizes, the GIL released
 * while they run. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include "bindings.h"
#include "imaging.h"

PyObject *py_lab(PyObject *self, PyObject *args)
{
    PyObject *rgb, *out;
    long n;
    int is_double, threads;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OOlpi", &rgb, &out, &n, &is_double, &threads) || !positive_sizes(n, 0, 0))
        return NULL;
    Py_ssize_t size = is_double ? 8 : 4;
    const void *src = take(&b, rgb, size, 3 * n, 0, "rgb");
    void *dst = src ? take(&b, out, size, 3 * n, 1, "lab") : NULL;
    if (dst) {
        Py_BEGIN_ALLOW_THREADS
        lab_image(src, dst, n, is_double, threads);
        Py_END_ALLOW_THREADS
    }
    return done(&b, dst != NULL);
}

PyObject *py_slic(PyObject *self, PyObject *args)
{
    PyObject *planes, *seg, *labels, *distance;
    slic_args a;
    int threads, ok, nomemory = 0;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OOOOllllldi", &planes, &seg, &labels, &distance, &a.h, &a.w, &a.n, &a.step_y, &a.step_x,
                          &a.spatial_weight, &threads))
        return NULL;
    if (!positive_sizes(a.h, a.w, a.n) || !positive_sizes(a.step_y, a.step_x, 0))
        return NULL;
    a.iterations = 10;
    ok = (a.planes = take(&b, planes, 8, 3 * a.h * a.w, 0, "planes")) && (a.seg = take(&b, seg, 8, 5 * a.n, 1, "seg"))
      && (a.labels = take(&b, labels, 8, a.h * a.w, 1, "labels"))
      && (a.distance = take(&b, distance, 8, a.h * a.w, 1, "distance"));
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        nomemory = !slic_kmeans(&a, threads);
        Py_END_ALLOW_THREADS
    }
    return done_nomemory(&b, ok, nomemory);
}

PyObject *py_blur_planes(PyObject *self, PyObject *args)
{
    PyObject *lab, *planes, *weights;
    long h, w, radius;
    double scale;
    int threads;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OOllOldi", &lab, &planes, &h, &w, &weights, &radius, &scale, &threads)
        || !positive_sizes(h, w, radius))
        return NULL;
    if (h < 1 || w < 1 || radius > 1024) {
        PyErr_SetString(PyExc_ValueError, "blur_planes: an empty image, or a radius over 1024");
        return NULL;
    }
    const double *src = NULL, *wt = NULL;
    double *dst = NULL;
    int ok = (src = take(&b, lab, 8, 3 * h * w, 0, "lab")) && (dst = take(&b, planes, 8, 3 * h * w, 1, "planes"))
          && (wt = take(&b, weights, 8, radius + 1, 0, "weights"));
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        blur_planes(src, dst, h, w, wt, radius, scale, threads);
        Py_END_ALLOW_THREADS
    }
    return done(&b, ok);
}

PyObject *py_gaussian_plane(PyObject *self, PyObject *args)
{
    PyObject *in, *out, *wy, *wx, *rows = Py_None;
    long h, w, ry, rx;
    int mirror, threads;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OOllOlOlpi|O", &in, &out, &h, &w, &wy, &ry, &wx, &rx, &mirror, &threads, &rows)
        || !positive_sizes(h, w, 0) || !positive_sizes(ry, rx, 0))
        return NULL;
    if (h < 1 || w < 1 || ry > 4096 || rx > 4096) {
        PyErr_SetString(PyExc_ValueError, "gaussian_plane: an empty plane, or a radius over 4096");
        return NULL;
    }
    const float *src = NULL;
    float *dst = NULL;
    const double *a = NULL, *c = NULL;
    int ok = (src = take(&b, in, 4, h * w, 0, "in")) && (dst = take(&b, out, 4, h * w, 1, "out"))
          && (a = take(&b, wy, 8, ry + 1, 0, "wy")) && (c = take(&b, wx, 8, rx + 1, 0, "wx"));
    const uint8_t *wanted = NULL;
    if (ok && rows != Py_None)
        ok = (wanted = take(&b, rows, 1, h, 0, "rows")) != NULL;
    if (ok && (const void *)src == (void *)dst) {
        PyErr_SetString(PyExc_ValueError, "gaussian_plane: in and out are the same buffer");
        ok = 0;
    }
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        gaussian_plane(src, dst, h, w, a, ry, c, rx, mirror, wanted, threads);
        Py_END_ALLOW_THREADS
    }
    return done(&b, ok);
}

PyObject *py_mean_shift(PyObject *self, PyObject *args)
{
    PyObject *points, *seeds, *modes, *counts;
    long n, d, nseeds, max_iterations;
    double bandwidth;
    int threads;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OllOldlOOi", &points, &n, &d, &seeds, &nseeds, &bandwidth, &max_iterations, &modes,
                          &counts, &threads) || !positive_sizes(n, d, nseeds) || !positive_sizes(max_iterations, 0, 0))
        return NULL;
    const double *p = NULL, *s = NULL;
    double *o = NULL;
    int64_t *c = NULL;
    int ok = (p = take(&b, points, 8, n * d, 0, "points")) && (s = take(&b, seeds, 8, nseeds * d, 0, "seeds"))
          && (o = take(&b, modes, 8, nseeds * d, 1, "modes")) && (c = take(&b, counts, 8, nseeds, 1, "counts"));
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        mean_shift_seeds(p, n, d, s, nseeds, bandwidth, max_iterations, o, c, threads);
        Py_END_ALLOW_THREADS
    }
    return done(&b, ok);
}

PyObject *py_nearest_modes(PyObject *self, PyObject *args)
{
    PyObject *lab, *centres, *c2, *out;
    long h, w, m;
    float colour;
    double scale, hs;
    int threads;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OllOOlfddOi", &lab, &h, &w, &centres, &c2, &m, &colour, &scale, &hs, &out,
                          &threads) || !positive_sizes(h, w, m))
        return NULL;
    const float *l = NULL, *c = NULL, *q = NULL;
    int32_t *o = NULL;
    int ok = (l = take(&b, lab, 4, h * w * 3, 0, "lab")) && (c = take(&b, centres, 4, m * 5, 0, "centres"))
          && (q = take(&b, c2, 4, m, 0, "c2")) && (o = take(&b, out, 4, h * w, 1, "out"));
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        nearest_modes(l, h, w, c, q, m, colour, scale, hs, o, threads);
        Py_END_ALLOW_THREADS
    }
    return done(&b, ok);
}

PyObject *py_bilinear(PyObject *self, PyObject *args)
{
    PyObject *image, *xs, *ys, *out;
    long h, w, channels, n;
    int is_double, threads;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OlllpOOlOi", &image, &h, &w, &channels, &is_double, &xs, &ys, &n, &out, &threads)
        || !positive_sizes(h, w, channels) || !positive_sizes(n, 0, 0))
        return NULL;
    if (h < 1 || w < 1 || channels < 1) {
        PyErr_SetString(PyExc_ValueError, "bilinear: an empty image");
        return NULL;
    }
    Py_ssize_t size = is_double ? 8 : 4;
    const void *img = NULL;
    const double *x = NULL, *y = NULL;
    void *o = NULL;
    int ok = (img = take(&b, image, size, h * w * channels, 0, "image")) && (x = take(&b, xs, 8, n, 0, "xs"))
          && (y = take(&b, ys, 8, n, 0, "ys")) && (o = take(&b, out, size, n * channels, 1, "out"));
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        bilinear_samples(img, h, w, channels, is_double, x, y, n, o, threads);
        Py_END_ALLOW_THREADS
    }
    return done(&b, ok);
}

PyObject *py_ground_over(PyObject *self, PyObject *args)
{
    PyObject *image, *ys, *xs, *canvas;
    long gh, gw, rows, cols;
    int threads;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OllOOOlli", &image, &gh, &gw, &ys, &xs, &canvas, &rows, &cols, &threads)
        || !positive_sizes(gh, gw, 4) || !positive_sizes(rows, cols, 4))
        return NULL;
    if (gh < 1 || gw < 1) {
        PyErr_SetString(PyExc_ValueError, "ground_over: an empty image");
        return NULL;
    }
    const float *img = NULL;
    const double *y = NULL, *x = NULL;
    float *o = NULL;
    int ok = (img = take(&b, image, 4, gh * gw * 4, 0, "image")) && (y = take(&b, ys, 8, rows, 0, "ys"))
          && (x = take(&b, xs, 8, cols, 0, "xs")) && (o = take(&b, canvas, 4, rows * cols * 4, 1, "canvas"));
    int laid = 1;
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        laid = ground_over(img, gh, gw, y, x, o, rows, cols, threads);
        Py_END_ALLOW_THREADS
    }
    return done_nomemory(&b, ok, !laid);
}

PyObject *py_box_plane(PyObject *self, PyObject *args)
{
    PyObject *in, *out;
    long h, w, size;
    int threads, is_double = 0, mirror = 1, nomemory = 0;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OOllli|pp", &in, &out, &h, &w, &size, &threads, &is_double, &mirror)
        || !positive_sizes(h, w, size))
        return NULL;
    if (h < 1 || w < 1 || size < 1 || size > 1L << 20 || w > (1L << 40) / h || (!is_double && !mirror)) {
        PyErr_SetString(PyExc_ValueError, "box_plane: an empty plane or one over 2**40 pixels, a size outside "
                                          "1 .. 2**20, or mode reflect of float32");
        return NULL;
    }
    Py_ssize_t item = is_double ? 8 : 4;
    const void *src = NULL;
    void *dst = NULL;
    int ok = (src = take(&b, in, item, h * w, 0, "in")) && (dst = take(&b, out, item, h * w, 1, "out"));
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        nomemory = is_double ? !box_plane64(src, dst, h, w, size, mirror, threads)
                             : !box_plane(src, dst, h, w, size, threads);
        Py_END_ALLOW_THREADS
    }
    return done_nomemory(&b, ok, nomemory);
}

PyObject *py_ilk_warp(PyObject *self, PyObject *args)
{
    PyObject *reference, *moving, *flow;
    long h, w, radius;
    int threads, nomemory = 0;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OOOllli", &reference, &moving, &flow, &h, &w, &radius, &threads)
        || !positive_sizes(h, w, radius))
        return NULL;
    if (h < 2 || w < 2 || w > (1L << 40) / h || radius > 1L << 19) {
        PyErr_SetString(PyExc_ValueError, "ilk_warp: a plane under 2 x 2 or over 2**40 pixels, or a radius over 2**19");
        return NULL;
    }
    const float *ref = NULL, *mov = NULL;
    float *f = NULL;
    int ok = (ref = take(&b, reference, 4, h * w, 0, "reference")) && (mov = take(&b, moving, 4, h * w, 0, "moving"))
          && (f = take(&b, flow, 4, 2 * h * w, 1, "flow"));
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        nomemory = !ilk_warp(ref, mov, f, h, w, radius, threads);
        Py_END_ALLOW_THREADS
    }
    return done_nomemory(&b, ok, nomemory);
}

PyObject *py_felzenszwalb_costs(PyObject *self, PyObject *args)
{
    PyObject *image, *costs;
    long h, w, channels;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OlllO", &image, &h, &w, &channels, &costs) || !positive_sizes(h, w, channels))
        return NULL;
    if (h < 1 || w < 1 || channels < 1 || w > (1L << 36) / h) {
        PyErr_SetString(PyExc_ValueError, "felzenszwalb_costs: an empty image, or one over 2**36 pixels");
        return NULL;
    }
    const double *img = NULL;
    double *out = NULL;
    int ok = (img = take(&b, image, 8, h * w * channels, 0, "image"))
          && (out = take(&b, costs, 8, felzenszwalb_edge_count(h, w), 1, "costs"));
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        felzenszwalb_costs(img, h, w, channels, out);
        Py_END_ALLOW_THREADS
    }
    return done(&b, ok);
}

PyObject *py_felzenszwalb_labels(PyObject *self, PyObject *args)
{
    PyObject *costs, *order, *labels;
    long h, w, min_size;
    double scale;
    int nomemory = 0;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OOlldlO", &costs, &order, &h, &w, &scale, &min_size, &labels)
        || !positive_sizes(h, w, 0))
        return NULL;
    if (h < 1 || w < 1 || w > (1L << 31) / h) {
        PyErr_SetString(PyExc_ValueError, "felzenszwalb_labels: an empty image, or one over 2**31 pixels");
        return NULL;
    }
    long n = felzenszwalb_edge_count(h, w);
    const double *c = NULL;
    const int64_t *o = NULL;
    int64_t *out = NULL;
    int ok = (c = take(&b, costs, 8, n, 0, "costs")) && (o = take(&b, order, 8, n, 0, "order"))
          && (out = take(&b, labels, 8, h * w, 1, "labels"));
    for (long k = 0; ok && k < n; k++)
        if (o[k] < 0 || o[k] >= n) {
            PyErr_SetString(PyExc_ValueError, "felzenszwalb_labels: an edge index outside the image's edges");
            ok = 0;
        }
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        nomemory = !felzenszwalb_labels(c, o, h, w, scale, min_size, out);
        Py_END_ALLOW_THREADS
    }
    return done_nomemory(&b, ok, nomemory);
}

PyObject *py_piece_neighbours(PyObject *self, PyObject *args)
{
    PyObject *labels, *small, *target;
    long h, w, n;
    int nomemory = 0;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OlllOO", &labels, &h, &w, &n, &small, &target) || !positive_sizes(h, w, n))
        return NULL;
    if (h < 1 || w < 1 || n < 1 || w > (1L << 36) / h || n > (1L << 31)) {
        PyErr_SetString(PyExc_ValueError, "piece_neighbours: an empty image or label set, or too large a one");
        return NULL;
    }
    const int64_t *lab = NULL;
    const uint8_t *s = NULL;
    int64_t *out = NULL;
    int ok = (lab = take(&b, labels, 8, h * w, 0, "labels")) && (s = take(&b, small, 1, n, 0, "small"))
          && (out = take(&b, target, 8, n, 1, "target"));
    for (long i = 0; ok && i < h * w; i++)
        if (lab[i] < 0 || lab[i] >= n) {
            PyErr_SetString(PyExc_ValueError, "piece_neighbours: a label outside 0 .. n-1");
            ok = 0;
        }
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        nomemory = !piece_neighbours(lab, h, w, n, s, out);
        Py_END_ALLOW_THREADS
    }
    return done_nomemory(&b, ok, nomemory);
}

PyObject *py_synthesize(PyObject *self, PyObject *args)
{
    PyObject *sample, *candidates, *offsets, *capsule, *out;
    synthesis_args a;
    int nomemory = 0;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OOOllllOdO", &sample, &candidates, &offsets, &a.n, &a.k, &a.rows, &a.cols,
                          &capsule, &a.tolerance, &out)
        || !positive_sizes(a.n, a.k, 0) || !positive_sizes(a.rows, a.cols, 0))
        return NULL;
    if (a.n < 1 || a.n > 0xFFFFFFFFL || a.k > 4096 || (a.cols > 0 && a.rows > (1L << 40) / a.cols)) {
        PyErr_SetString(PyExc_ValueError, "synthesize: no sample cells, over 2**32 of them, or too large a grid");
        return NULL;
    }
    bitgen_t *g = PyCapsule_GetPointer(capsule, "BitGenerator");
    if (!g)
        return NULL;
    double *o = NULL;
    int ok = (a.sample = take(&b, sample, 8, 2 * a.n, 0, "sample"))
          && (a.candidates = take(&b, candidates, 8, 2 * a.n * a.k, 0, "candidates"))
          && (a.offsets = take(&b, offsets, 8, 2 * a.k, 0, "offsets"))
          && (o = take(&b, out, 8, 2 * a.rows * a.cols, 1, "out"));
    if (ok) /* (the GIL held: the generator is Python's) */
        nomemory = !synthesize_directions(&a, g, o);
    return done_nomemory(&b, ok, nomemory);
}

PyObject *py_quilt(PyObject *self, PyObject *args)
{
    PyObject *detail, *origins, *draws, *out;
    long sh, sw, nblocks, candidates, oh, ow, block, overlap;
    int nomemory = 0;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OllOlOlOllll", &detail, &sh, &sw, &origins, &nblocks, &draws, &candidates, &out, &oh,
                          &ow, &block, &overlap) || !positive_sizes(sh, sw, nblocks) || !positive_sizes(oh, ow, 0))
        return NULL;
    if (block < 1 || block > sh || block > sw || overlap < 1 || overlap > block || candidates < 1) {
        PyErr_SetString(PyExc_ValueError, "quilt: a block of 1 .. the sample's size, 1 .. block overlap, a candidate");
        return NULL;
    }
    const double *d = NULL;
    const int64_t *o = NULL, *c = NULL;
    double *t = NULL;
    int ok = (d = take(&b, detail, 8, sh * sw * 3, 0, "detail")) && (o = take(&b, origins, 8, nblocks * 2, 0, "origins"))
          && (c = take(&b, draws, 8, nblocks * 2 * candidates, 0, "draws")) && (t = take(&b, out, 8, oh * ow * 3, 1, "out"));
    for (long i = 0; ok && i < nblocks; i++) { /* every block and candidate inside its image */
        if (o[2 * i] < 0 || o[2 * i + 1] < 0 || o[2 * i] + block > oh || o[2 * i + 1] + block > ow)
            ok = 0;
        for (long q = 0; ok && q < candidates; q++) {
            int64_t y = c[i * 2 * candidates + q], x = c[i * 2 * candidates + candidates + q];
            ok = y >= 0 && x >= 0 && y + block <= sh && x + block <= sw;
        }
        if (!ok)
            PyErr_SetString(PyExc_ValueError, "quilt: a block or a candidate outside its image");
    }
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        nomemory = !quilt_blocks(d, sh, sw, o, nblocks, c, candidates, t, oh, ow, block, overlap);
        Py_END_ALLOW_THREADS
    }
    return done_nomemory(&b, ok, nomemory);
}

PyObject *py_compass(PyObject *self, PyObject *args)
{
    PyObject *labels, *ct, *st, *angles, *responses;
    long H, W, x0, y0, cell, rows, cols, stride, orientations, bins;
    double radius;
    int threads;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OlllllllldOOllOOi", &labels, &H, &W, &x0, &y0, &cell, &rows, &cols, &stride, &radius,
                          &ct, &st, &orientations, &bins, &angles, &responses, &threads)
        || !positive_sizes(H, W, rows) || !positive_sizes(cols, orientations, bins))
        return NULL;
    if (cell < 1 || stride < 1 || x0 < 0 || y0 < 0 || x0 + cols * cell > W || y0 + rows * cell > H || orientations < 1
        || bins < 1 || !(radius > 0 && radius < 4096)) {
        PyErr_SetString(PyExc_ValueError, "compass: cells outside the image, or a bad radius, stride or count");
        return NULL;
    }
    const int32_t *l = NULL;
    const double *c = NULL, *s = NULL;
    double *a = NULL, *r = NULL;
    int ok = (l = take(&b, labels, 4, H * W, 0, "labels")) && (c = take(&b, ct, 8, orientations, 0, "ct"))
          && (s = take(&b, st, 8, orientations, 0, "st")) && (a = take(&b, angles, 8, rows * cols, 1, "angles"))
          && (r = take(&b, responses, 8, rows * cols, 1, "responses"));
    for (long i = 0; ok && i < H * W; i++)
        if (l[i] < 0 || l[i] >= bins) {
            PyErr_SetString(PyExc_ValueError, "compass: a label outside 0 .. bins-1");
            ok = 0;
        }
    int nomemory = 0;
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        nomemory = !compass_grid(l, H, W, x0, y0, cell, rows, cols, stride, radius, c, s, orientations, bins, a, r,
                                 threads);
        Py_END_ALLOW_THREADS
    }
    return done_nomemory(&b, ok, nomemory);
}

PyObject *py_slic_connect(PyObject *self, PyObject *args)
{
    PyObject *labels, *out;
    long h, w, min_size, max_size, result = 0;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OOllll", &labels, &out, &h, &w, &min_size, &max_size)
        || !positive_sizes(h, w, min_size) || !positive_sizes(max_size, 0, 0))
        return NULL;
    const int64_t *src = take(&b, labels, 8, h * w, 0, "labels");
    int64_t *dst = src ? take(&b, out, 8, h * w, 1, "out") : NULL;
    if (dst) {
        Py_BEGIN_ALLOW_THREADS
        result = slic_connect(src, dst, h, w, min_size, max_size);
        Py_END_ALLOW_THREADS
    }
    return done_nomemory(&b, dst != NULL, result < 0);
}

/* The labels of an h x w image, each checked to lie in 0 .. n-1. */
static const int64_t *take_labels(buffers *b, PyObject *obj, long h, long w, long n)
{
    const int64_t *labels = take(b, obj, 8, h * w, 0, "labels");
    for (long i = 0; labels && i < h * w; i++)
        if (labels[i] < 0 || labels[i] >= n) {
            PyErr_SetString(PyExc_ValueError, "labels: a value outside 0 .. n-1");
            return NULL;
        }
    return labels;
}

PyObject *py_label_sums(PyObject *self, PyObject *args)
{
    PyObject *labels, *out;
    long h, w, n;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OllOl", &labels, &h, &w, &out, &n) || !positive_sizes(h, w, n))
        return NULL;
    const int64_t *lab = take_labels(&b, labels, h, w, n);
    double *sums = lab ? take(&b, out, 8, 3 * n, 1, "sums") : NULL;
    if (sums)
        label_sums(lab, h, w, n, sums);
    return done(&b, sums != NULL);
}

PyObject *py_label_spread(PyObject *self, PyObject *args)
{
    PyObject *labels, *cx, *cy, *colour, *out;
    long h, w, n;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OllOOOOl", &labels, &h, &w, &cx, &cy, &colour, &out, &n) || !positive_sizes(h, w, n))
        return NULL;
    const int64_t *lab = take_labels(&b, labels, h, w, n);
    const double *x = NULL, *y = NULL, *c = NULL;
    double *o = NULL;
    int ok = lab && (x = take(&b, cx, 8, n, 0, "cx")) && (y = take(&b, cy, 8, n, 0, "cy"))
          && (c = take(&b, colour, 8, 3 * h * w, 0, "colour")) && (o = take(&b, out, 8, 6 * n, 1, "out"));
    if (ok)
        label_spread(lab, h, w, n, x, y, c, o);
    return done(&b, ok);
}

PyObject *py_label_parts(PyObject *self, PyObject *args)
{
    PyObject *labels, *cx, *cy, *u1, *u2, *cut, *out;
    long h, w, n;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "OllOOOOOOl", &labels, &h, &w, &cx, &cy, &u1, &u2, &cut, &out, &n)
        || !positive_sizes(h, w, n))
        return NULL;
    const int64_t *lab = take_labels(&b, labels, h, w, n);
    const double *x = NULL, *y = NULL, *a1 = NULL, *a2 = NULL, *c = NULL;
    double *o = NULL;
    int ok = lab && (x = take(&b, cx, 8, n, 0, "cx")) && (y = take(&b, cy, 8, n, 0, "cy"))
          && (a1 = take(&b, u1, 8, n, 0, "u1")) && (a2 = take(&b, u2, 8, n, 0, "u2"))
          && (c = take(&b, cut, 8, n, 0, "cut")) && (o = take(&b, out, 8, 15 * n, 1, "out"));
    if (ok)
        label_parts(lab, h, w, n, x, y, a1, a2, c, o);
    return done(&b, ok);
}
