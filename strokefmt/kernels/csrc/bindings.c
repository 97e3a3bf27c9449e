/* Taking and releasing the buffers the kernels are given (bindings.h). */
#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include "bindings.h"

/* Take obj's buffer, which must hold at least count items of itemsize bytes. */
void *take(buffers *b, PyObject *obj, Py_ssize_t itemsize, Py_ssize_t count, int writable, const char *name)
{
    Py_buffer *view = &b->views[b->held];
    int flags = PyBUF_C_CONTIGUOUS | (writable ? PyBUF_WRITABLE : 0);
    if (PyObject_GetBuffer(obj, view, flags) < 0)
        return NULL;
    b->held++;
    if (view->itemsize != itemsize || count < 0 || view->len < count * itemsize) {
        PyErr_Format(PyExc_ValueError, "%s: expected %zd items of %zd bytes, got %zd bytes of %zd-byte items",
                     name, count, itemsize, view->len, view->itemsize);
        return NULL;
    }
    return view->buf;
}

void release(buffers *b)
{
    for (int i = 0; i < b->held; i++)
        PyBuffer_Release(&b->views[i]);
    b->held = 0;
}

