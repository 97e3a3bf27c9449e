/* strokefmt.kernels._native: the renderer's kernels (kernels.h) for Python.
 *
 * Arguments are C-contiguous buffers (numpy arrays) and sizes; every buffer's
 * length is checked against the sizes before a kernel runs, so a wrong call is
 * a ValueError, never a read out of bounds.  The GIL is released while the
 * kernels run on `threads` threads. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include "kernels.h"

#include "bindings.h"

PyObject *done(buffers *b, int ok)
{
    release(b);
    if (!ok)
        return NULL;
    Py_RETURN_NONE;
}

/* done(), or a MemoryError when the kernel ran out of memory (nomemory). */
PyObject *done_nomemory(buffers *b, int ok, int nomemory)
{
    if (ok && nomemory) {
        release(b);
        return PyErr_NoMemory();
    }
    return done(b, ok);
}

int positive_sizes(long a, long b, long c)
{
    if (a < 0 || b < 0 || c < 0) {
        PyErr_SetString(PyExc_ValueError, "negative size");
        return 0;
    }
    return 1;
}

/* The optional medium of a call (height (h, w) float32, marks (n, 3), parameters M_COUNT): none when height is
 * None or missing. */
static int take_medium(buffers *b, PyObject *height, PyObject *marks, PyObject *params, long h, long w, long n,
                       medium_job *out)
{
    if (height == NULL || height == Py_None)
        return 1;
    if (marks == NULL || params == NULL) {
        PyErr_SetString(PyExc_ValueError, "a medium needs its height, marks and parameters");
        return 0;
    }
    return (out->height = take(b, height, 4, h * w, 1, "height"))
        && (out->marks = take(b, marks, 8, n * 3, 0, "marks"))
        && (out->m = take(b, params, 8, M_COUNT, 0, "medium"));
}

static PyObject *py_stamps(PyObject *self, PyObject *args)
{
    PyObject *canvas, *params, *dots, *curve, *height = NULL, *marks = NULL, *medium = NULL;
    long h, w, n, ndots, ncurve;
    int threads;
    buffers b = {.held = 0};
    int nomemory = 0;
    stamp_job job = {0};
    if (!PyArg_ParseTuple(args, "OllOlOlOli|OOO", &canvas, &h, &w, &params, &n, &dots, &ndots, &curve, &ncurve,
                          &threads, &height, &marks, &medium))
        return NULL;
    if (!positive_sizes(h, w, n) || !positive_sizes(ndots, ncurve, 0))
        return NULL;
    job = (stamp_job){.h = h, .w = w, .n = n, .ndots = ndots, .ncurve = ncurve};
    int ok = (job.canvas = take(&b, canvas, 4, h * w * 4, 1, "canvas"))
          && (job.p = take(&b, params, 8, n * P_COUNT, 0, "params"))
          && (job.dots = take(&b, dots, 8, n * ndots * 2, 0, "dots"))
          && (job.curve = take(&b, curve, 8, n * ncurve * 2, 0, "curve"))
          && take_medium(&b, height, marks, medium, h, w, n, &job.medium);
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        job.band_rows = job.medium.height ? MEDIUM_BAND_ROWS : STAMP_BAND_ROWS;
        nomemory = !run_binned(job.p, P_COUNT, n, P_Y0, P_Y1, job.band_rows, h, threads,
                               stamp_band, &job, &job.bins);
        Py_END_ALLOW_THREADS
    }
    return done_nomemory(&b, ok, nomemory);
}

static PyObject *py_textures(PyObject *self, PyObject *args)
{
    PyObject *canvas, *params, *images, *sizes, *height = NULL, *marks = NULL, *medium = NULL;
    long h, w, n, k, ih, iw;
    int threads;
    buffers b = {.held = 0};
    int nomemory = 0;
    stamp_job job = {0};
    if (!PyArg_ParseTuple(args, "OllOlOlllOi|OOO", &canvas, &h, &w, &params, &n, &images, &k, &ih, &iw, &sizes,
                          &threads, &height, &marks, &medium))
        return NULL;
    if (!positive_sizes(h, w, n) || !positive_sizes(k, ih, iw))
        return NULL;
    job = (stamp_job){.h = h, .w = w, .n = n, .k = k, .ih = ih, .iw = iw};
    int ok = (job.canvas = take(&b, canvas, 4, h * w * 4, 1, "canvas"))
          && (job.p = take(&b, params, 8, n * P_COUNT, 0, "params"))
          && (job.images = take(&b, images, 4, k * ih * iw * 4, 0, "images"))
          && (job.sizes = take(&b, sizes, 8, k * 3, 0, "sizes"))
          && take_medium(&b, height, marks, medium, h, w, n, &job.medium);
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        job.band_rows = job.medium.height ? MEDIUM_BAND_ROWS : STAMP_BAND_ROWS;
        nomemory = !run_binned(job.p, P_COUNT, n, P_Y0, P_Y1, job.band_rows, h, threads,
                               texture_band, &job, &job.bins);
        Py_END_ALLOW_THREADS
    }
    return done_nomemory(&b, ok, nomemory);
}

static PyObject *py_partition(PyObject *self, PyObject *args)
{
    PyObject *params, *zbuf, *owner, *fixed;
    long h, w, n;
    double max_distance2;
    int threads;
    buffers b = {.held = 0};
    int nomemory = 0;
    partition_job job = {0};
    if (!PyArg_ParseTuple(args, "llOlOOOdi", &h, &w, &params, &n, &zbuf, &owner, &fixed, &max_distance2, &threads))
        return NULL;
    if (!positive_sizes(h, w, n))
        return NULL;
    job = (partition_job){.h = h, .w = w, .n = n, .max_distance2 = max_distance2};
    int ok = (job.q = take(&b, params, 8, n * Q_COUNT, 0, "params"))
          && (job.zbuf = take(&b, zbuf, 8, h * w, 1, "zbuf"))
          && (job.owner = take(&b, owner, 4, h * w, 1, "owner"))
          && (job.fixed = take(&b, fixed, 1, h * w, 0, "fixed"));
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        nomemory = !run_binned(job.q, Q_COUNT, n, Q_Y0, Q_Y1, PARTITION_BAND_ROWS, h, threads,
                               partition_band, &job, &job.bins);
        Py_END_ALLOW_THREADS
    }
    return done_nomemory(&b, ok, nomemory);
}

static int valid_grid(const nearest_job *job, long n)
{
    long cells = job->ncx * job->ncy;
    for (long c = 0; c <= cells; c++)
        if (job->starts[c] < 0 || job->starts[c] > n || (c && job->starts[c] < job->starts[c - 1]))
            return 0;
    for (long m = 0; m < n; m++)
        if (job->order[m] < 0 || job->order[m] >= n)
            return 0;
    return job->cell > 0;
}

static PyObject *py_nearest(PyObject *self, PyObject *args)
{
    PyObject *px, *py, *out, *order, *starts, *params;
    long count, ncx, ncy, n;
    double cell;
    int threads;
    buffers b = {.held = 0};
    nearest_job job = {0};
    if (!PyArg_ParseTuple(args, "OOOlOOlldOli", &px, &py, &out, &count, &order, &starts, &ncx, &ncy, &cell,
                          &params, &n, &threads))
        return NULL;
    if (!positive_sizes(count, n, 0) || ncx < 1 || ncy < 1 || n < 1) {
        PyErr_SetString(PyExc_ValueError, "nearest: empty grid");
        return NULL;
    }
    job = (nearest_job){.count = count, .ncx = ncx, .ncy = ncy, .cell = cell};
    int ok = (job.px = take(&b, px, 8, count, 0, "px")) && (job.py = take(&b, py, 8, count, 0, "py"))
          && (job.out = take(&b, out, 4, count, 1, "out"))
          && (job.order = take(&b, order, 8, n, 0, "order"))
          && (job.starts = take(&b, starts, 8, ncx * ncy + 1, 0, "starts"))
          && (job.q = take(&b, params, 8, n * Q_COUNT, 0, "params"));
    if (ok && !valid_grid(&job, n)) {
        PyErr_SetString(PyExc_ValueError, "nearest: the grid's order or starts are out of range");
        ok = 0;
    }
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        run_parallel((count + NEAREST_CHUNK - 1) / NEAREST_CHUNK, threads, nearest_chunk, &job);
        Py_END_ALLOW_THREADS
    }
    return done(&b, ok);
}

static PyObject *py_composite(PyObject *self, PyObject *args)
{
    PyObject *canvas, *owner, *colour;
    long h, w, n;
    int threads;
    buffers b = {.held = 0};
    composite_job job = {0};
    if (!PyArg_ParseTuple(args, "OllOOli", &canvas, &h, &w, &owner, &colour, &n, &threads))
        return NULL;
    if (!positive_sizes(h, w, n))
        return NULL;
    job = (composite_job){.h = h, .w = w, .n = n};
    int ok = (job.canvas = take(&b, canvas, 4, h * w * 4, 1, "canvas"))
          && (job.owner = take(&b, owner, 4, h * w, 0, "owner"))
          && (job.colour = take(&b, colour, 4, n * 4, 0, "colour"));
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        run_parallel((h + PARTITION_BAND_ROWS - 1) / PARTITION_BAND_ROWS, threads, composite_band, &job);
        Py_END_ALLOW_THREADS
    }
    return done(&b, ok);
}

static PyObject *py_encode(PyObject *self, PyObject *args)
{
    PyObject *pixels, *out, *table;
    long h, w, channels, table_size;
    int shift, ambiguous, over_black, linear, threads;
    buffers b = {.held = 0};
    encode_job job = {0};
    if (!PyArg_ParseTuple(args, "OOlllOliiiii", &pixels, &out, &h, &w, &channels, &table, &table_size, &shift,
                          &ambiguous, &over_black, &linear, &threads))
        return NULL;
    if (!positive_sizes(h, w, table_size) || channels < 3 || channels > 4 || shift < 0 || shift > 31) {
        PyErr_SetString(PyExc_ValueError, "encode: bad sizes");
        return NULL;
    }
    job = (encode_job){.h = h, .w = w, .channels = channels, .table_size = table_size, .shift = shift,
                       .ambiguous = ambiguous, .over_black = over_black, .linear = linear};
    int ok = (job.pixels = take(&b, pixels, 4, h * w * 4, 0, "pixels"))
          && (job.out = take(&b, out, 1, h * w * channels, 1, "out"))
          && (job.table = take(&b, table, 2, table_size, 0, "table"));
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        run_parallel((h + ENCODE_BAND_ROWS - 1) / ENCODE_BAND_ROWS, threads, encode_band, &job);
        Py_END_ALLOW_THREADS
    }
    return done(&b, ok);
}

static PyObject *paths_or_polygons(PyObject *args, band_fn fn)
{
    PyObject *canvas, *heads, *points, *images, *sizes, *height = NULL, *marks = NULL, *medium = NULL;
    long h, w, n, m, k, ih, iw;
    double shift_x, shift_y;
    int threads, nomemory = 0;
    buffers b = {.held = 0};
    path_job job = {0};
    if (!PyArg_ParseTuple(args, "OllOlOlddOlllOi|OOO", &canvas, &h, &w, &heads, &n, &points, &m, &shift_x,
                          &shift_y, &images, &k, &ih, &iw, &sizes, &threads, &height, &marks, &medium))
        return NULL;
    if (!positive_sizes(h, w, n) || !positive_sizes(m, k, 0) || !positive_sizes(ih, iw, 0))
        return NULL;
    job = (path_job){.h = h, .w = w, .n = n, .m = m, .shift_x = shift_x, .shift_y = shift_y, .k = k, .ih = ih,
                     .iw = iw};
    int ok = (job.canvas = take(&b, canvas, 4, h * w * 4, 1, "canvas"))
          && (job.heads = take(&b, heads, 8, n * H_COUNT, 0, "heads"))
          && (job.points = take(&b, points, 8, m * V_COUNT, 0, "points"))
          && (job.images = take(&b, images, 4, k * ih * iw * 4, 0, "images"))
          && (job.sizes = take(&b, sizes, 8, k * 3, 0, "sizes"))
          && take_medium(&b, height, marks, medium, h, w, n, &job.medium);
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        nomemory = !run_binned(job.heads, H_COUNT, n, H_Y0, H_Y1, PATH_BAND_ROWS, h, threads, fn, &job, &job.bins);
        Py_END_ALLOW_THREADS
    }
    return done_nomemory(&b, ok, nomemory);
}

static PyObject *py_paths(PyObject *self, PyObject *args) { return paths_or_polygons(args, path_band); }

static PyObject *py_polygons(PyObject *self, PyObject *args) { return paths_or_polygons(args, polygon_band); }

static PyObject *py_light(PyObject *self, PyObject *args)
{
    PyObject *canvas, *height, *params;
    long h, w;
    int threads;
    buffers b = {.held = 0};
    light_job job = {0};
    if (!PyArg_ParseTuple(args, "OOllOi", &canvas, &height, &h, &w, &params, &threads))
        return NULL;
    if (!positive_sizes(h, w, 0))
        return NULL;
    job = (light_job){.h = h, .w = w};
    int ok = (job.canvas = take(&b, canvas, 4, h * w * 4, 1, "canvas"))
          && (job.height = take(&b, height, 4, h * w, 0, "height"))
          && (job.q = take(&b, params, 8, L_COUNT, 0, "params"));
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        run_parallel(h, threads, light_band, &job);
        Py_END_ALLOW_THREADS
    }
    return done(&b, ok);
}

static PyObject *py_paper(PyObject *self, PyObject *args)
{
    PyObject *out;
    long rows, cols;
    double x0, y0, side;
    int threads;
    buffers b = {.held = 0};
    if (!PyArg_ParseTuple(args, "Olldddi", &out, &rows, &cols, &x0, &y0, &side, &threads))
        return NULL;
    if (!positive_sizes(rows, cols, 0))
        return NULL;
    paper_job job = {.rows = rows, .cols = cols, .x0 = x0, .y0 = y0, .side = side};
    int ok = (job.out = take(&b, out, 4, rows * cols, 1, "paper")) != NULL;
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        run_parallel((rows + PAPER_BAND_ROWS - 1) / PAPER_BAND_ROWS, threads, paper_band, &job);
        Py_END_ALLOW_THREADS
    }
    return done(&b, ok);
}

static PyObject *py_yuv420p(PyObject *self, PyObject *args)
{
    PyObject *rgb, *out;
    long h, w;
    int threads;
    buffers b = {.held = 0};
    yuv_job job = {0};
    if (!PyArg_ParseTuple(args, "OOlli", &rgb, &out, &h, &w, &threads))
        return NULL;
    if (h < 2 || w < 2 || h % 2 || w % 2) {
        PyErr_SetString(PyExc_ValueError, "yuv420p: the frame's sides must be even");
        return NULL;
    }
    job = (yuv_job){.h = h, .w = w};
    yuv_levels(&job);
    int ok = (job.rgb = take(&b, rgb, 1, h * w * 3, 0, "rgb")) && (job.out = take(&b, out, 1, h * w * 3 / 2, 1, "out"));
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        run_parallel(h / 2, threads, yuv_band, &job);
        Py_END_ALLOW_THREADS
    }
    return done(&b, ok);
}

static PyMethodDef methods[] = {
    {"stamps", py_stamps, METH_VARARGS, "stamps(canvas, h, w, params, n, dots, ndots, curve, ncurve, threads[, height, marks, medium])"},
    {"textures", py_textures, METH_VARARGS, "textures(canvas, h, w, params, n, images, k, ih, iw, sizes, threads[, height, marks, medium])"},
    {"partition", py_partition, METH_VARARGS, "partition(h, w, params, n, zbuf, owner, fixed, max_distance2, threads)"},
    {"nearest", py_nearest, METH_VARARGS,
     "nearest(px, py, out, count, order, starts, ncx, ncy, cell, params, n, threads)"},
    {"composite", py_composite, METH_VARARGS, "composite(canvas, h, w, owner, colour, n, threads)"},
    {"encode", py_encode, METH_VARARGS,
     "encode(pixels, out, h, w, channels, table, table_size, shift, ambiguous, over_black, linear, threads)"},
    {"paths", py_paths, METH_VARARGS, "paths(canvas, h, w, heads, n, points, m, shift_x, shift_y, images, k, ih, iw, sizes, threads[, height, marks, medium])"},
    {"polygons", py_polygons, METH_VARARGS, "polygons(canvas, h, w, heads, n, points, m, shift_x, shift_y, images, k, ih, iw, sizes, threads)"},
    {"yuv420p", py_yuv420p, METH_VARARGS, "yuv420p(rgb, out, h, w, threads)"},
    {"light", py_light, METH_VARARGS, "light(canvas, height, h, w, params, threads)"},
    {"paper", py_paper, METH_VARARGS, "paper(out, rows, cols, x0, y0, side, threads): the paper's grain"},
    {"relax_grow", py_relax_grow, METH_VARARGS,
     "relax_grow(target, current, prefix, h, w, scale, kinds, nkinds, alpha, candidates, climbs, age, seed, index, "
     "threads, out) -> change of squared error"},
    {"relax_rounds", py_relax_rounds, METH_VARARGS,
     "relax_rounds(target, current, prefix, h, w, scale, background, rows, n, rounds, proposals, step, alpha_free, "
     "seed, round0, threads) -> rounds kept"},
    {"lab", py_lab, METH_VARARGS, "lab(rgb, out, n, is_double, threads): sRGB to L*a*b* (D65)"},
    {"slic", py_slic, METH_VARARGS, "slic(planes, seg, labels, distance, h, w, n, step_y, step_x, spatial_weight, threads)"},
    {"blur_planes", py_blur_planes, METH_VARARGS, "blur_planes(lab, planes, h, w, weights, radius, scale, threads)"},
    {"gaussian_plane", py_gaussian_plane, METH_VARARGS, "gaussian_plane(in, out, h, w, wy, ry, wx, rx, mirror, threads[, rows])"},
    {"mean_shift", py_mean_shift, METH_VARARGS,
     "mean_shift(points, n, d, seeds, nseeds, bandwidth, max_iterations, modes, counts, threads)"},
    {"nearest_modes", py_nearest_modes, METH_VARARGS,
     "nearest_modes(lab, h, w, centres, c2, m, colour, scale, hs, out, threads)"},
    {"ground_over", py_ground_over, METH_VARARGS, "ground_over(image, gh, gw, ys, xs, canvas, rows, cols, threads)"},
    {"bilinear", py_bilinear, METH_VARARGS, "bilinear(image, h, w, channels, is_double, xs, ys, n, out, threads)"},
    {"box_plane", py_box_plane, METH_VARARGS, "box_plane(in, out, h, w, size, threads[, is_double, mirror])"},
    {"felzenszwalb_costs", py_felzenszwalb_costs, METH_VARARGS, "felzenszwalb_costs(image, h, w, channels, costs)"},
    {"felzenszwalb_labels", py_felzenszwalb_labels, METH_VARARGS,
     "felzenszwalb_labels(costs, order, h, w, scale, min_size, labels)"},
    {"piece_neighbours", py_piece_neighbours, METH_VARARGS, "piece_neighbours(labels, h, w, n, small, target)"},
    {"synthesize", py_synthesize, METH_VARARGS,
     "synthesize(sample, candidates, offsets, n, k, rows, cols, bit_generator_capsule, tolerance, out)"},
    {"ilk_warp", py_ilk_warp, METH_VARARGS, "ilk_warp(reference, moving, flow, h, w, radius, threads)"},
    {"quilt", py_quilt, METH_VARARGS,
     "quilt(detail, sh, sw, origins, nblocks, draws, candidates, out, oh, ow, block, overlap)"},
    {"compass", py_compass, METH_VARARGS,
     "compass(labels, H, W, x0, y0, cell, rows, cols, stride, radius, ct, st, orientations, bins, angles, responses, threads)"},
    {"slic_connect", py_slic_connect, METH_VARARGS, "slic_connect(labels, out, h, w, min_size, max_size)"},
    {"label_sums", py_label_sums, METH_VARARGS, "label_sums(labels, h, w, out, n)"},
    {"label_spread", py_label_spread, METH_VARARGS, "label_spread(labels, h, w, cx, cy, colour, out, n)"},
    {"label_parts", py_label_parts, METH_VARARGS, "label_parts(labels, h, w, cx, cy, u1, u2, cut, out, n)"},
    {"relax_paint", py_relax_paint, METH_VARARGS, "relax_paint(target, current, prefix, h, w, scale, background, rows, n)"},
    {"texture_composite", py_texture_composite, METH_VARARGS,
     "texture_composite(out, g0, g1, x0, y0, x1, y1, background, layers, boxes, n, reach, nreach, skip, box, cover, "
     "tint): strokes-relax --brush's region composited, stroke skip left out"},
    {"texture_coverage", py_texture_coverage, METH_VARARGS,
     "texture_coverage(planes, hp, wp, planes_n, cx, cy, ux, uy, length, width, x0, y0, x1, y1, out): a brush "
     "image's padded planes sampled over a box"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {PyModuleDef_HEAD_INIT, "_native",
                                    "The compiled kernels of the renderer, strokes-relax and the photo analysis.", -1, methods};

PyMODINIT_FUNC PyInit__native(void) { return PyModule_Create(&module); }
