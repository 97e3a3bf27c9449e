/* The media beside oil (strokefmt/render/media.py tells the family): watercolour, ink and pastel, each a kernel
 * file of its own (watercolor.c, ink.c, pastel.c) behind medium_row, and what they share here: the paper's grain
 * (paper.c), a value noise fixed to the stroke, how far a pixel lies inside its mark, and how a medium lays its
 * pigment on the canvas ("over" for opaque paint, added density for transparent dye).
 *
 * A transparent medium's canvas holds optical density, one value a channel (-ln of linear reflectance, Beer and
 * Lambert's law: Kubelka-Munk's layer as its scattering goes to zero, the transparent glaze of Curtis et al.,
 * "Computer-Generated Watercolor", SIGGRAPH 1997, section 4.5), so a glaze adds its pigment to what lies under
 * it and render/pigment.py turns the sum back into colour once a window. */
#ifndef STROKEFMT_MEDIA_H
#define STROKEFMT_MEDIA_H

#include "medium.h"

/* M_KIND: which medium's kernel paints (Medium.kernel_params; render/media.py, KIND). */
enum { MEDIUM_OIL, MEDIUM_WATERCOLOR, MEDIUM_INK, MEDIUM_PASTEL };

/* The paper's grain (paper.c): cells across the canvas's longer side in its coarsest octave, the octaves, and
 * each octave's spread about the grain's middle (its values lie in [0, 1]). */
#define PAPER_COARSE 64.0
#define PAPER_OCTAVES 8
#define PAPER_SPREAD 0.25
#define SALT_PAPER 0x2c1b3c6dU
#define SALT_WOBBLE 0x297a2d39U
#define SALT_FLOW 0x3c6ef372U
#define SALT_STREAK 0x1b873593U

/* A value in [0, 1) at (x, y) of a smooth noise seeded by seed: the smoothstep blend of the hashed lattice. */
static inline double media_cell2(uint32_t seed, double ix, double iy)
{
    uint32_t h = medium_mix((uint32_t)(int64_t)ix * 0x9E3779B1U ^ medium_mix((uint32_t)(int64_t)iy * 0x85EBCA77U));
    return medium_mix(seed ^ h) * (1.0 / 4294967296.0);
}

static inline double media_noise2(uint32_t seed, double x, double y)
{
    double ix = floor(x), iy = floor(y), fx = x - ix, fy = y - iy;
    fx = fx * fx * (3.0 - 2.0 * fx);
    fy = fy * fy * (3.0 - 2.0 * fy);
    double a = media_cell2(seed, ix, iy), b = media_cell2(seed, ix + 1.0, iy);
    double c = media_cell2(seed, ix, iy + 1.0), d = media_cell2(seed, ix + 1.0, iy + 1.0);
    double left = a + (c - a) * fy, right = b + (d - b) * fy; /* (down first: paper.c blends a row so) */
    return left + (right - left) * fx;
}

static inline double media_clip01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

/* How far inside its mark a pixel lies, over the mark's half width: `inside` its distance inside the outline in
 * pixels when the kernel knows it (stamps of a shape, paths), else (a brush image: inside < -1e29) the nearest
 * side of the stroke's rectangle at (u, v). */
static inline double media_depth(const medium_brush *br, double u, double v, double inside)
{
    double half = 0.5 * br->width;
    if (inside > -1e29)
        return inside / half;
    double side = 1.0 - fabs(v), ends = (u < 1.0 - u ? u : 1.0 - u) * br->length / half;
    return side < ends ? side : ends;
}

/* Lay a medium's pigment on a canvas pixel: added density (transparent media, M_KIND watercolour or ink; the
 * alpha lane keeps the paper's) or "over". */
static inline void medium_lay(const medium_brush *br, float *px, const double rgb[3], double alpha)
{
    if (br->kind == MEDIUM_WATERCOLOR || br->kind == MEDIUM_INK) {
        for (int k = 0; k < 3; k++)
            px[k] = (float)(px[k] + rgb[k] * alpha);
        return;
    }
    double keep = 1.0 - alpha;
    for (int k = 0; k < 3; k++)
        px[k] = (float)(rgb[k] * alpha + px[k] * keep);
    px[3] = (float)(alpha + px[3] * keep);
}

/* Each medium's pixels (its file): tone[i] the factor on the stroke's colour (or density), alpha[i] shaped,
 * `paper` the paper's grain under them (paper.c). */
void watercolor_row(const medium_brush *br, long n, const double *u, const double *v, const double *inside,
                    double *tone, double *alpha, const float *paper);
void ink_row(const medium_brush *br, long n, const double *u, const double *v, const double *inside, double *tone,
             double *alpha, const float *paper);
void pastel_row(const medium_brush *br, long n, const double *u, const double *v, const double *inside,
                double *tone, double *alpha, const float *paper);

/* The paper's grain over a window of rows x cols whose first pixel is (x0, y0) of an image whose canvas's longer
 * side is `side` pixels: a band of rows of it (paper.c; run_parallel's band function, its job a paper_job). */
typedef struct {
    float *out;
    long rows, cols;
    double x0, y0, side;
} paper_job;
void paper_band(void *job, long band);
#define PAPER_BAND_ROWS 16

#endif
