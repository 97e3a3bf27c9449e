/* The buffers a Python call hands the kernels: taken with their lengths checked, released once done. */
#ifndef STROKEFMT_BINDINGS_H
#define STROKEFMT_BINDINGS_H

#include <Python.h>

#define MAX_BUFFERS 12

typedef struct {
    Py_buffer views[MAX_BUFFERS];
    int held;
} buffers;

/* obj's buffer, which must hold at least count items of itemsize bytes; NULL with a ValueError if not. */
void *take(buffers *b, PyObject *obj, Py_ssize_t itemsize, Py_ssize_t count, int writable, const char *name);
void release(buffers *b);
/* release(b), then None, or NULL when !ok (the error already set). */
PyObject *done(buffers *b, int ok);
/* done(b, ok), or NULL with a MemoryError when the kernel ran out of memory (nomemory). */
PyObject *done_nomemory(buffers *b, int ok, int nomemory);
int positive_sizes(long a, long b, long c);

PyObject *py_relax_grow(PyObject *self, PyObject *args);
PyObject *py_relax_rounds(PyObject *self, PyObject *args);
PyObject *py_relax_paint(PyObject *self, PyObject *args);
PyObject *py_texture_composite(PyObject *self, PyObject *args);
PyObject *py_texture_coverage(PyObject *self, PyObject *args);

PyObject *py_lab(PyObject *self, PyObject *args);
PyObject *py_slic(PyObject *self, PyObject *args);
PyObject *py_slic_connect(PyObject *self, PyObject *args);
PyObject *py_blur_planes(PyObject *self, PyObject *args);
PyObject *py_gaussian_plane(PyObject *self, PyObject *args);
PyObject *py_mean_shift(PyObject *self, PyObject *args);
PyObject *py_nearest_modes(PyObject *self, PyObject *args);
PyObject *py_bilinear(PyObject *self, PyObject *args);
PyObject *py_ground_over(PyObject *self, PyObject *args);
PyObject *py_box_plane(PyObject *self, PyObject *args);
PyObject *py_ilk_warp(PyObject *self, PyObject *args);
PyObject *py_synthesize(PyObject *self, PyObject *args);
PyObject *py_piece_neighbours(PyObject *self, PyObject *args);
PyObject *py_felzenszwalb_costs(PyObject *self, PyObject *args);
PyObject *py_felzenszwalb_labels(PyObject *self, PyObject *args);
PyObject *py_quilt(PyObject *self, PyObject *args);
PyObject *py_compass(PyObject *self, PyObject *args);
PyObject *py_label_sums(PyObject *self, PyObject *args);
PyObject *py_label_spread(PyObject *self, PyObject *args);
PyObject *py_label_parts(PyObject *self, PyObject *args);

#endif
