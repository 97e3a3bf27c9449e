/* The compiled kernels of strokefmt's renderer: plain C over flat arrays, no Python.
 *
 * Every kernel works on a range of row bands (or pixels) and is run on every
 * core by run_parallel; a band is owned by one thread, so results do not depend
 * on how many threads ran.  Stroke parameters come as rows of doubles (the
 * P_* and Q_* layouts below), packed by strokefmt/render/native.py.
 */
#ifndef STROKEFMT_KERNELS_H
#define STROKEFMT_KERNELS_H

#include <math.h>
#include <stdint.h>

#include "clamp.h"
#include "media.h"

/* A brush image's flags in the atlas's sizes (k, 3) third column: grey (no colour of its own); sampled at its nearest
 * texel as Image Painter samples, not bilinearly (a brush's `sample` "nearest"); and which of its axes the brush's
 * `turn` reversed (the texel's rule is the image's as stored, before its turn). */
enum { BRUSH_GREY = 1, BRUSH_NEAREST = 2, BRUSH_COLUMNS_REVERSED = 4, BRUSH_ROWS_REVERSED = 8 };

/* Image Painter's texel along an axis of n texels at a (0..1 across the image as laid; -1 off it): the texel
 * floor(x (n - 1)) with x along the stored image's axis (a reversed axis counts from the other end). */
static inline long nearest_texel(double a, long n, int reversed)
{
    if (!(a >= 0.0 && a <= 1.0))
        return -1;
    return reversed ? n - 1 - (long)floor((1.0 - a) * (double)(n - 1)) : (long)floor(a * (double)(n - 1));
}

/* A sample of brush image t of an atlas (k, ih, iw, 4) at (u, v) in its pixels (th x tw of it, centres at
 * whole numbers plus a half), zero outside the image: bilinear, or with BRUSH_NEAREST in `flags` the texel
 * Image Painter takes; the four channels into out.  The texture stamps and the textures along paths share it. */
static inline void brush_sample(const float *images, long ih, long iw, long t, long th, long tw, double u, double v,
                                double out[4], long flags)
{
    out[0] = out[1] = out[2] = out[3] = 0.0;
    if (flags & BRUSH_NEAREST) {
        long uu = nearest_texel((u + 0.5) / (double)tw, tw, (flags & BRUSH_COLUMNS_REVERSED) != 0);
        long vv = nearest_texel((v + 0.5) / (double)th, th, (flags & BRUSH_ROWS_REVERSED) != 0);
        if (uu < 0 || vv < 0)
            return;
        const float *px = images + ((t * ih + vv) * iw + uu) * 4;
        for (int k = 0; k < 4; k++)
            out[k] = px[k];
        return;
    }
    long u0 = clamp_long(floor(u), -2, tw + 1), v0 = clamp_long(floor(v), -2, th + 1); /* past: weight 0 */
    double fu = u - u0, fv = v - v0;
    for (int du = 0; du < 2; du++)
        for (int dv = 0; dv < 2; dv++) {
            long uu = u0 + du, vv = v0 + dv;
            if (uu < 0 || uu >= tw || vv < 0 || vv >= th)
                continue;
            double wgt = (du ? fu : 1.0 - fu) * (dv ? fv : 1.0 - fv);
            const float *px = images + ((t * ih + vv) * iw + uu) * 4;
            for (int k = 0; k < 4; k++)
                out[k] += px[k] * wgt;
        }
}

typedef void (*band_fn)(void *ctx, long band);

/* Call fn(ctx, b) for b in [0, nbands) on up to `threads` threads. */
void run_parallel(long nbands, int threads, band_fn fn, void *ctx);

/* Where a stamp can cover a pixel (its distance below 0.5), as a superset: a disc of radius r about the
 * centre (r > 0), or else a box [al0, al1] x [ac0, ac1] in the stroke's along and across coordinates. */
typedef struct {
    double r, al0, al1, ac0, ac1;
} reach;

#include "spans.h" /* row_span: narrow the columns [*x0, *x1) of a row, dy below a stroke's centre (cx, ux, uy
                      * its centre's column and direction), to those its reach meets */

/* Each band's strokes: items[start[b]] .. items[start[b + 1] - 1], in order. */
typedef struct {
    long *start;
    long *items;
} band_bins;

/* Bin n rows of `stride` doubles by their rows [y0, y1) (columns y0_col, y1_col); 0 when out of memory. */
int make_bins(const double *rows, long stride, long n, int y0_col, int y1_col, long band_rows, long nbands,
              band_bins *out);
void free_bins(band_bins *bins);
/* Bin the n rows by band of band_rows rows over h rows, run fn on every band with job (whose band_bins is
 * *bins) on `threads` threads, and free the bins; 0 when out of memory (nothing was run). */
int run_binned(const double *rows, long stride, long n, int y0_col, int y1_col, long band_rows, long h, int threads,
               band_fn fn, void *job, band_bins *bins);

/* One stamp stroke: a row of P_COUNT doubles. */
enum { P_CX, P_CY, P_UX, P_UY, P_A, P_B, P_KIND, P_SIDES, P_X0, P_X1, P_Y0, P_Y1,
       P_RED, P_GREEN, P_BLUE, P_ALPHA, P_COUNT };

/* Brush kinds, as strokefmt/render/geometry.py numbers them. */
enum { K_CIRCLE, K_ELLIPSE, K_RECT, K_LINE, K_POINTS, K_POLYGON, K_CURVE, K_CONE, K_LEGACY, K_CURVED };

typedef struct {
    float *canvas;           /* (h, w, 4) premultiplied */
    long h, w;
    const double *p;         /* (n, P_COUNT) */
    long n;
    const double *dots;      /* (n, ndots, 2): the points brush's dot offsets */
    long ndots;
    const double *curve;     /* (n, ncurve, 2): the curve brush's polyline, local coordinates */
    long ncurve;
    /* texture brushes: P_KIND holds the brush image's index */
    const float *images;     /* (k, ih, iw, 4) */
    const int64_t *sizes;    /* (k, 3): height, width, BRUSH_* flags */
    long k, ih, iw;
    medium_job medium;       /* a paint medium, when medium.height is set */
    long band_rows;          /* STAMP_BAND_ROWS, or MEDIUM_BAND_ROWS in a medium */
    band_bins bins;
} stamp_job;

void stamp_band(void *job, long band);
void texture_band(void *job, long band);
#define STAMP_BAND_ROWS 16
/* In a medium a band is taller: each stroke's brush is made once a band, and costs about as much as a few rows
 * of its pixels (the bands only share out the work: the pixels are the same). */
#define MEDIUM_BAND_ROWS 64

/* One partition stroke: a row of Q_COUNT doubles. */
enum { Q_OX, Q_OY, Q_UX, Q_UY, Q_A, Q_B, Q_CURV, Q_KIND, Q_ORDER, Q_X0, Q_X1, Q_Y0, Q_Y1, Q_COUNT };

typedef struct {
    long h, w;
    const double *q;         /* (n, Q_COUNT) */
    long n;
    double *zbuf;            /* (h, w) squared distances */
    int32_t *owner;          /* (h, w) */
    const uint8_t *fixed;    /* (h, w): pixels already owned */
    double max_distance2;
    band_bins bins;
} partition_job;

void partition_band(void *job, long band);
#define PARTITION_BAND_ROWS 64

typedef struct {
    const double *px, *py;   /* pixel centres */
    int32_t *out;
    long count;
    const int64_t *order, *starts;
    long ncx, ncy;
    double cell;
    const double *q;         /* (n, Q_COUNT); only Q_OX..Q_KIND used */
} nearest_job;

void nearest_chunk(void *job, long chunk);
#define NEAREST_CHUNK 1024

typedef struct {
    float *canvas;
    const int32_t *owner;
    const float *colour;     /* (n, 4) straight */
    long h, w, n;
} composite_job;

void composite_band(void *job, long band);

typedef struct {
    const float *pixels;     /* (h, w, 4) premultiplied linear */
    uint8_t *out;            /* (h, w, channels) */
    long h, w, channels;
    const uint16_t *table;   /* levels by float bits >> shift; `ambiguous` marks the buckets to compute */
    long table_size;
    int shift;
    int ambiguous;
    int64_t *marks;          /* per band: the first sample index to compute, in band-local lists */
    int64_t *band_marks;     /* (bands, capacity) */
    int64_t *band_counts;    /* (bands,) */
    long capacity;
    int over_black;          /* video: round(srgb(v) * alpha * 255), no alpha channel */
    int linear;              /* video: the values are linear light */
} encode_job;

void encode_band(void *job, long band);
#define ENCODE_BAND_ROWS 32

/* One path stroke: a row of H_COUNT doubles (its pixel box and its run of polyline points). */
enum { H_X0, H_X1, H_Y0, H_Y1, H_START, H_END, H_TEXTURE, H_SHADE, H_COUNT }; /* H_TEXTURE: brush image, -1 none;
                                                                                 H_SHADE: shading mode */

/* The shading modes of strokefmt/render/shading.py (the `shade` column), on a straight colour in the blending
 * space, at u along (-1..1), v across (-1..1) and h above the centre as displayed (-1..1): its twin, exactly.
 * Every move towards white is scaled by the colour's largest channel over mid-grey (dark stays dark). */
static inline void shade_colour(double rgb[3], int mode, double u, double v, double h)
{
    const double mid_grey = 0.18;
    double most = fmax(rgb[0], fmax(rgb[1], rgb[2])), light = most / mid_grey;
    light = light < 0.0 ? 0.0 : (light > 1.0 ? 1.0 : light);
    u = u < -1 ? -1 : (u > 1 ? 1 : u), v = v < -1 ? -1 : (v > 1 ? 1 : v), h = h < -1 ? -1 : (h > 1 ? 1 : h);
    double rho2 = fmin(u * u + v * v, 1.0), s = fabs(v);
    for (int k = 0; k < 3; k++) {
        double c = rgb[k], white = (1.0 - c) * light;
        switch (mode) {
        case 1: rgb[k] = c + white * 0.5 * rho2; break;                            /* rim */
        case 2: rgb[k] = h > 0 ? c + white * 0.35 * h : c * (1 + 0.35 * h); break; /* relief */
        case 3: rgb[k] = c + white * 0.6 * (u + 1) / 2; break;                    /* fade */
        case 4: rgb[k] = (c * 0.6) * (1 - s) + (c + white * 0.3) * s; break;      /* line */
        default: break;
        }
    }
}
/* One point of a path's polyline: a row of V_COUNT doubles (radius: half the width there; colour straight). */
enum { V_X, V_Y, V_RADIUS, V_RED, V_GREEN, V_BLUE, V_ALPHA, V_U, V_COUNT };

typedef struct {
    float *canvas;
    long h, w;
    const double *heads;     /* (n, H_COUNT) */
    long n;
    const double *points;    /* (m, V_COUNT) */
    long m;
    double shift_x, shift_y; /* subtracted from the points' x and y: the window's origin */
    const float *images;     /* texture brushes along paths: (k, ih, iw, 4), as stamp_job's */
    const int64_t *sizes;
    long k, ih, iw;
    medium_job medium;       /* a paint medium, when medium.height is set: marks are per path */
    band_bins bins;
} path_job;

/* Paths as the union of round-capped segments whose radius varies linearly along each: a pixel takes the
 * colour of the segment that covers it most, and the path is composited once. */
void path_band(void *job, long band);
/* Filled polygons through a path's points (the `fill` brush): the colour of the first point. */
void polygon_band(void *job, long band);
#define PATH_BAND_ROWS 16

/* The light on a medium's paint: a row of L_COUNT doubles (render/impasto.py). */
enum { L_RELIEF, L_LX, L_LY, L_LZ, L_HX, L_HY, L_HZ, L_SHININESS, L_FLAT_SHINE, L_GLOSS, L_COUNT };

typedef struct {
    float *canvas;           /* (h, w, 4) premultiplied */
    const float *height;     /* (h, w) the surface lit */
    long h, w;
    const double *q;         /* L_COUNT */
} light_job;

/* Light one row of the canvas by the height field's slopes. */
void light_band(void *job, long row);

typedef struct {
    const uint8_t *rgb;      /* (h, w, 3) sRGB, h and w even */
    uint8_t *out;            /* (h * 3 / 2, w): the Y plane, then Cb and Cr, each (h / 2, w / 2) */
    long h, w;
    float unit[256];         /* level / 255.0f of each level (yuv_levels fills it) */
} yuv_job;

/* Fill the job's table of levels. */
void yuv_levels(yuv_job *job);

/* BT.709 limited-range Y'CbCr 4:2:0, for two rows of the image (one row of chroma) a band. */
void yuv_band(void *job, long band);

#endif
