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

/* How much of a rim's pigment lies x rims inside the edge: (1 - x/3)^3, none past three rims (a smooth fall
 * like exp(-x)'s over its first rims, at a few multiplications a pixel). */
static inline __attribute__((always_inline)) double media_rim(double x)
{
    double t = 1.0 - x * (1.0 / 3.0);
    t = t > 0.0 ? t : 0.0;
    return t * t * t;
}

/* A stroke's noise k (0 or 1), media_noise2(seed ^ salt, along * sx, v * sy) over along in [0, widths] and v in
 * [-1, 1], made once a stroke as a table of its lattice's cells (in the brush's along[] or sides[]), so that a
 * pixel costs four lookups rather than twelve hashes; a stroke too long for the table hashes as it goes. */
static inline void media_table(medium_brush *br, int k, uint32_t salt, double sx, double sy)
{
    float *cells = k == 0 ? br->along : br->sides;
    double widths = br->length / br->width, y0 = floor(-sy);
    long nx = (long)floor(widths * sx) + 2, ny = (long)(floor(sy) - y0) + 2;
    br->tsx[k] = sx, br->tsy[k] = sy, br->tsalt[k] = salt, br->ty0[k] = y0;
    br->tnx[k] = nx * ny <= MEDIUM_ALONG_MAX ? nx : 0, br->tny[k] = ny;
    for (long j = 0; j < ny && br->tnx[k]; j++)
        for (long i = 0; i < nx; i++)
            cells[j * nx + i] = (float)media_cell2(br->seed ^ salt, (double)i, y0 + (double)j);
}

/* Noise k of the stroke at (along in widths, v), both in range, from its table (which it must have): the loops of
 * a row vectorize over it (its lookups as gathers). */
static inline __attribute__((always_inline)) double media_table_at(const medium_brush *br, int k, double along,
                                                                   double v)
{
    const float *cells = k == 0 ? br->along : br->sides;
    double x = along * br->tsx[k], y = v * br->tsy[k];
    double ix = floor(x), iy = floor(y), fx = x - ix, fy = y - iy;
    fx = fx * fx * (3.0 - 2.0 * fx);
    fy = fy * fy * (3.0 - 2.0 * fy);
    int o = (int)(iy - br->ty0[k]) * (int)br->tnx[k] + (int)ix, nx = (int)br->tnx[k];
    double a = cells[o], b = cells[o + 1], c = cells[o + nx], d = cells[o + nx + 1];
    double left = a + (c - a) * fy, right = b + (d - b) * fy;
    return left + (right - left) * fx;
}

/* Noise k of the stroke at (along in widths, v), both in range: media_noise2 from its table. */
static inline double media_noise(const medium_brush *br, int k, double along, double v)
{
    double x = along * br->tsx[k], y = v * br->tsy[k];
    long nx = br->tnx[k];
    if (!nx)
        return media_noise2(br->seed ^ br->tsalt[k], x, y);
    const float *cells = k == 0 ? br->along : br->sides;
    double ix = floor(x), iy = floor(y), fx = x - ix, fy = y - iy;
    fx = fx * fx * (3.0 - 2.0 * fx);
    fy = fy * fy * (3.0 - 2.0 * fy);
    const float *top = cells + (long)(iy - br->ty0[k]) * nx + (long)ix, *bottom = top + nx;
    double left = top[0] + ((double)bottom[0] - top[0]) * fy, right = top[1] + ((double)bottom[1] - top[1]) * fy;
    return left + (right - left) * fx;
}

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

/* Lay a medium's pigment on a canvas pixel: density (transparent media, M_KIND watercolour or ink; the alpha lane
 * keeps the paper's) or "over".  A wash at alpha a hides M_HIDE a of the pigment under it (0: a pure glaze, 1:
 * body colour, as opaque as "over"); of its own pigment, M_GLAZE is added in full, the rest only where what is
 * left under it holds less, up to its own density (a wash takes up the dry pigment it meets, as a wet one does). */
#define M_GLAZE M_P5
#define M_HIDE M_P6
static inline double media_wash(double under, double pigment, double alpha, double hide, double glaze)
{
    double left = under * (1.0 - hide * alpha), short_of = pigment - left;
    return left + alpha * (glaze * pigment + (1.0 - glaze) * (short_of > 0.0 ? short_of : 0.0));
}

static inline void medium_lay(const medium_brush *br, float *px, const double rgb[3], double alpha)
{
    if (br->kind == MEDIUM_WATERCOLOR || br->kind == MEDIUM_INK) {
        for (int k = 0; k < 3; k++)
            px[k] = (float)media_wash(px[k], rgb[k], alpha, br->m[M_HIDE], br->m[M_GLAZE]);
        return;
    }
    double keep = 1.0 - alpha;
    for (int k = 0; k < 3; k++)
        px[k] = (float)(rgb[k] * alpha + px[k] * keep);
    px[3] = (float)(alpha + px[3] * keep);
}

/* Where n <= MEDIUM_CHUNK pixels lie on a stroke: u clipped and in widths along (`along`), v clipped, and how far
 * inside the mark over the half width (`depth`, media_depth) -- in loops that vectorize where the distance
 * inside is known. */
typedef struct {
    double along[MEDIUM_CHUNK], v[MEDIUM_CHUNK], depth[MEDIUM_CHUNK], noise[2][MEDIUM_CHUNK];
} media_places;

static inline void media_place(const medium_brush *br, int n, const double *restrict u, const double *restrict v,
                               const double *restrict inside, media_places *restrict at)
{
    double widths = br->length / br->width, per_half = 2.0 / br->width;
    for (int i = 0; i < n; i++) {
        double uu = u[i] < 0.0 ? 0.0 : (u[i] > 1.0 ? 1.0 : u[i]);
        at->along[i] = uu * widths;
        at->v[i] = v[i] < -1.0 ? -1.0 : (v[i] > 1.0 ? 1.0 : v[i]);
    }
    if (inside)
        for (int i = 0; i < n; i++)
            at->depth[i] = inside[i] * per_half;
    else
        for (int i = 0; i < n; i++)
            at->depth[i] = media_depth(br, media_clip01(u[i]), at->v[i], -1e30);
}

/* The stroke's noise k at the n places (media_table_at, or media_noise for a stroke too long for its table). */
static inline void media_noises(const medium_brush *br, int k, int n, media_places *restrict at)
{
    if (br->tnx[k])
        for (int i = 0; i < n; i++)
            at->noise[k][i] = media_table_at(br, k, at->along[i], at->v[i]);
    else
        for (int i = 0; i < n; i++)
            at->noise[k][i] = media_noise(br, k, at->along[i], at->v[i]);
}

/* Lay a row of n pixels of a stroke of colour rgb in the medium: each its tone[i] and alpha[i] (0 where it does
 * not cover, which leaves the pixel as it is, to the bit), as medium_lay does, in a loop that vectorizes. */
static inline void medium_lay_row(const medium_brush *br, float *restrict px, const double rgb[3],
                                  const double *restrict tone, const double *restrict alpha, long n)
{
    double r = rgb[0], g = rgb[1], b = rgb[2];
    if (br->kind == MEDIUM_WATERCOLOR || br->kind == MEDIUM_INK) {
        double glaze = br->m[M_GLAZE], hide = br->m[M_HIDE];
        for (int i = 0; i < (int)n; i++) {
            double a = alpha[i], t = tone[i], c[3] = {r * t, g * t, b * t};
            for (int k = 0; k < 3; k++)
                px[4 * i + k] = (float)media_wash(px[4 * i + k], c[k], a, hide, glaze);
        }
        return;
    }
    for (int i = 0; i < (int)n; i++) {
        double a = alpha[i], t = tone[i], keep = 1.0 - a;
        px[4 * i] = (float)(r * t * a + px[4 * i] * keep);
        px[4 * i + 1] = (float)(g * t * a + px[4 * i + 1] * keep);
        px[4 * i + 2] = (float)(b * t * a + px[4 * i + 2] * keep);
        px[4 * i + 3] = (float)(a + px[4 * i + 3] * keep);
    }
}

/* Each medium's pixels (its file): tone[i] the factor on the stroke's colour (or density), alpha[i] shaped,
 * `paper` the paper's grain under them (paper.c). */
void wash_row(const medium_brush *br, long n, const double *u, const double *v, const double *inside,
              double *tone, double *alpha, const float *paper); /* watercolour's and ink's (watercolor.c) */
void pastel_row(const medium_brush *br, long n, const double *u, const double *v, const double *inside,
                double *tone, double *alpha, const float *paper);
/* Each medium's noises (its file): media_table for each. */
void watercolor_init(medium_brush *br);
void ink_init(medium_brush *br);
void pastel_init(medium_brush *br);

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
