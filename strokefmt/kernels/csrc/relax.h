/* strokes-relax's compiled search (Haeberli 1990, Figure 10; primitive's and Geometrize's growth).
 *
 * Shapes are hard-edged (a pixel is in when its centre is) and rasterized to spans of rows.  The working
 * image is sRGB in [0, 1], blended as paint programs blend (strokes-render --blend srgb).  A shape is a row
 * of SHAPE_ROW doubles: kind, eight geometry parameters, alpha, r, g, b (see relax_shapes.c for each kind's
 * parameters, and strokefmt/methods/haeberli/shapes.py for their strokes).
 */
#ifndef STROKEFMT_RELAX_H
#define STROKEFMT_RELAX_H

#include <stdint.h>

#include "kernels.h"

enum {
    SH_TRIANGLE, SH_RECTANGLE, SH_ROTATED_RECTANGLE, SH_ELLIPSE, SH_ROTATED_ELLIPSE, SH_CIRCLE, SH_LINE,
    SH_BEZIER, SH_POLYGON, SH_KINDS
};

#define SHAPE_GEOMETRY 8
#define SHAPE_ROW 13          /* kind, p[8], alpha, r, g, b */
#define SPANS_PER_ROW 8       /* at most this many spans of one shape on a row (a Bezier's capsules merged) */
#define BEZIER_SEGMENTS 8

typedef struct {
    int kind;
    double p[SHAPE_GEOMETRY];
    double alpha;
} shape_t;

typedef struct {
    int y, x0, x1; /* row y, columns [x0, x1) */
} span_t;

typedef struct {
    uint64_t s[4];
} rng_t;

void rng_seed(rng_t *r, uint64_t seed, uint64_t stream, uint64_t step);
double rng_uniform(rng_t *r);
double rng_normal(rng_t *r);

/* The working canvas: w x h pixels; `scale` is the canvas's long side over 256 (steps are primitive's at 256). */
typedef struct {
    int w, h;
    double scale;
} frame_t;

void shape_random(shape_t *s, int kind, rng_t *r, const frame_t *f, double alpha);
void shape_mutate(shape_t *s, rng_t *r, const frame_t *f, double step, int alpha_free);
/* The spans of s, by row, into out (room for h * SPANS_PER_ROW); returns their count. */
long shape_spans(const shape_t *s, const frame_t *f, span_t *out);

/* The model the search works on: target and current images (h x w x 3 floats), and per row the prefix sums
 * of T, C, C*T and C*C for each channel (PREFIX_TERMS doubles per pixel, w + 1 of them per row). */
#define PREFIX_TERMS 12
typedef struct {
    frame_t f;
    const float *target;
    float *current;
    double *prefix;
} model_t;

void prefix_rows(model_t *m, long y0, long y1);
/* The fall in squared error (negative is better) of s with its best colour over the current image. */
double shape_gain(const model_t *m, const shape_t *s, const span_t *spans, long n, double colour[3]);
/* Draw s in colour over the current image and bring the prefix sums of its rows up to date. */
void shape_draw(model_t *m, const shape_t *s, const span_t *spans, long n, const double colour[3]);

/* Grow one shape (relax_search.c), relax the whole painting (relax_relax.c), paint it anew. */
int relax_grow(model_t *m, const int *kinds, int nkinds, double alpha, long candidates, long climbs, long age,
               uint64_t seed, uint64_t index, int threads, double *out, double *delta);
long relax_rounds(model_t *m, const double *background, double *rows, long n, long rounds, long proposals,
                  double step, int alpha_free, uint64_t seed, uint64_t round0, int threads, double temperature,
                  int reorder);
int relax_paint(model_t *m, const double *background, const double *rows, long n);

#endif
