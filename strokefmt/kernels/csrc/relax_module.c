/* strokes-relax's search for Python (relax.h): the model is the target, the current image and its prefix
 * sums, owned by the caller as numpy arrays; the painting is an (n, SHAPE_ROW) float64 array. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include "bindings.h"
#include "relax.h"

/* The model from (target, current, prefix, h, w, scale); 0 with the error set when a buffer is wrong. */
static int take_model(buffers *b, PyObject *target, PyObject *current, PyObject *prefix, long h, long w,
                      double scale, model_t *m)
{
    if (h < 1 || w < 1 || h > 1L << 16 || w > 1L << 16 || !(scale > 0)) {
        PyErr_SetString(PyExc_ValueError, "relax: bad sizes");
        return 0;
    }
    *m = (model_t){.f = {(int)w, (int)h, scale}};
    return (m->target = take(b, target, 4, h * w * 3, 0, "target"))
        && (m->current = take(b, current, 4, h * w * 3, 1, "current"))
        && (m->prefix = take(b, prefix, 8, h * (w + 1) * PREFIX_TERMS, 1, "prefix"));
}

/* 1 when 1 <= count <= 4096 (climbs, proposals: each has buffers of its own), else 0 with a ValueError. */
static int in_range(long count, const char *name)
{
    if (count >= 1 && count <= 4096)
        return 1;
    PyErr_Format(PyExc_ValueError, "relax: %s must be 1 to 4096, not %ld", name, count);
    return 0;
}

static int valid_kinds(const int *kinds, long n)
{
    for (long k = 0; k < n; k++)
        if (kinds[k] < 0 || kinds[k] >= SH_KINDS) {
            PyErr_SetString(PyExc_ValueError, "relax: unknown shape kind");
            return 0;
        }
    return n > 0 || (PyErr_SetString(PyExc_ValueError, "relax: no shape kinds"), 0);
}

static int valid_rows(const double *rows, long n)
{
    for (long k = 0; k < n; k++)
        if (!(rows[k * SHAPE_ROW] >= 0 && rows[k * SHAPE_ROW] < SH_KINDS)) {
            PyErr_SetString(PyExc_ValueError, "relax: unknown shape kind");
            return 0;
        }
    return 1;
}

PyObject *py_relax_grow(PyObject *self, PyObject *args)
{
    PyObject *target, *current, *prefix, *kinds_obj, *out_obj;
    long h, w, nkinds, candidates, climbs, age;
    double scale, alpha, delta = 0.0;
    unsigned long long seed, index;
    int threads;
    buffers b = {.held = 0};
    model_t m;
    if (!PyArg_ParseTuple(args, "OOOlldOldlllKKiO", &target, &current, &prefix, &h, &w, &scale, &kinds_obj,
                          &nkinds, &alpha, &candidates, &climbs, &age, &seed, &index, &threads, &out_obj))
        return NULL;
    const int *kinds = NULL;
    double *out = NULL;
    int ok = positive_sizes(candidates, climbs, age) && in_range(climbs, "climbs")
          && take_model(&b, target, current, prefix, h, w, scale, &m)
          && (kinds = take(&b, kinds_obj, 4, nkinds, 0, "kinds")) && valid_kinds(kinds, nkinds)
          && (out = take(&b, out_obj, 8, SHAPE_ROW, 1, "out"));
    int grown = 0;
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        grown = relax_grow(&m, kinds, (int)nkinds, alpha, candidates, climbs, age, seed, index, threads, out, &delta);
        Py_END_ALLOW_THREADS
    }
    release(&b);
    if (!ok)
        return NULL;
    if (!grown)
        return PyErr_NoMemory();
    return PyFloat_FromDouble(delta);
}

PyObject *py_relax_rounds(PyObject *self, PyObject *args)
{
    PyObject *target, *current, *prefix, *background_obj, *rows_obj;
    long h, w, n, rounds, proposals, kept = 0;
    double scale, step, temperature = 0.0;
    unsigned long long seed, round0;
    int alpha_free, threads, reorder = 1;
    buffers b = {.held = 0};
    model_t m;
    if (!PyArg_ParseTuple(args, "OOOlldOOllldiKKi|dp", &target, &current, &prefix, &h, &w, &scale, &background_obj,
                          &rows_obj, &n, &rounds, &proposals, &step, &alpha_free, &seed, &round0, &threads,
                          &temperature, &reorder))
        return NULL;
    if (!(temperature >= 0.0 && temperature < 1e300)) {
        PyErr_SetString(PyExc_ValueError, "relax_rounds: the temperature must be a finite number >= 0");
        return NULL;
    }
    const double *background = NULL;
    double *rows = NULL;
    int ok = positive_sizes(n, rounds, proposals) && in_range(proposals, "proposals")
          && take_model(&b, target, current, prefix, h, w, scale, &m)
          && (background = take(&b, background_obj, 8, 3, 0, "background"))
          && (rows = take(&b, rows_obj, 8, n * SHAPE_ROW, 1, "rows")) && valid_rows(rows, n);
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        kept = relax_rounds(&m, background, rows, n, rounds, proposals, step, alpha_free, seed, round0, threads,
                            temperature, reorder);
        Py_END_ALLOW_THREADS
    }
    release(&b);
    if (!ok)
        return NULL;
    if (kept < 0)
        return PyErr_NoMemory();
    return PyLong_FromLong(kept);
}

PyObject *py_relax_paint(PyObject *self, PyObject *args)
{
    PyObject *target, *current, *prefix, *background_obj, *rows_obj;
    long h, w, n;
    double scale;
    buffers b = {.held = 0};
    model_t m;
    if (!PyArg_ParseTuple(args, "OOOlldOOl", &target, &current, &prefix, &h, &w, &scale, &background_obj,
                          &rows_obj, &n))
        return NULL;
    const double *background = NULL, *rows = NULL;
    int ok = positive_sizes(n, 0, 0) && take_model(&b, target, current, prefix, h, w, scale, &m)
          && (background = take(&b, background_obj, 8, 3, 0, "background"))
          && (rows = take(&b, rows_obj, 8, n * SHAPE_ROW, 0, "rows")) && valid_rows(rows, n);
    int painted = 1;
    if (ok) {
        Py_BEGIN_ALLOW_THREADS
        painted = relax_paint(&m, background, rows, n);
        Py_END_ALLOW_THREADS
    }
    if (ok && !painted) {
        release(&b);
        return PyErr_NoMemory();
    }
    return done(&b, ok);
}
