/* A paint medium (strokefmt/render/medium.py): each stroke's colour streaked by its bristles, thinned at its
 * tail where the brush runs dry, and its paint laid down as a height field.  The twin of medium.py's
 * `paint`, to float rounding: both take the same hashes, noise and constants.
 *
 * The bristles are fixed to the stroke: a value noise over (across, along) in the stroke's own coordinates,
 * seeded by the stroke, so a render at twice the size shows the same brushwork, finer.  Each octave fades
 * out when its bristles come closer than about two pixels, so a small render is the large one's average
 * and does not alias. */
#ifndef STROKEFMT_MEDIUM_H
#define STROKEFMT_MEDIUM_H

#include <math.h>
#include <stdint.h>

/* The medium's parameters, a row of M_COUNT doubles. */
enum { M_STREAK, M_THICKNESS, M_COVER, M_DRY, M_PITCH, M_COUNT }; /* M_PITCH: a bristle's width in pixels */
/* Bristle clumps across a stroke (the coarse octave of the streaks); the bristles (the fine octave) are of one
 * width on the canvas, M_PITCH, so a broad brush has more of them, between MEDIUM_BRISTLES_MIN and _MAX. */
#define MEDIUM_CLUMPS 5.0
#define GROOVE 0.3
#define RAGGED 0.03 /* how far a footprint's rim wanders in, over its half size */
#define CLUMP_SHARE 0.3 /* of the streaks, the clumps' (the rest the bristles') */
#define MEDIUM_BRISTLES_MIN 6.0
#define MEDIUM_BRISTLES_MAX 400.0
/* Widths (pixels) past which paint is no thicker, and lengths past which a stroke streaks no longer: no
 * stroke on a printable canvas comes near them, and past them a height or a noise lattice index overflows. */
#define MEDIUM_MAX_BODY 65536.0
#define MEDIUM_MAX_ALONG 1.0e6

typedef struct {
    float *height;        /* (h, w) paint height in pixels, or NULL: flat colour */
    const double *marks;  /* (n, 3): each stroke's seed, length and width in pixels */
    const double *m;      /* M_COUNT parameters */
} medium_job;

static inline uint32_t medium_mix(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

/* A value in [0, 1) for lattice point (i, j) of a stroke's noise. */
static inline double medium_cell(uint32_t seed, int64_t i, int64_t j)
{
    return medium_mix(seed ^ ((uint32_t)i * 0x9E3779B1U + (uint32_t)j * 0x85EBCA77U + 0x632BE5ABU))
           * (1.0 / 4294967296.0);
}

static inline double medium_smooth(double t) { return t * t * (3.0 - 2.0 * t); }

static inline double medium_step(double lo, double hi, double x)
{
    double t = (x - lo) / (hi - lo);
    return medium_smooth(t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t));
}

/* Value noise in [0, 1): the lattice values blended by smoothstep in both directions. */
static inline double medium_noise(uint32_t seed, double x, double y)
{
    double fx = floor(x), fy = floor(y), sx = medium_smooth(x - fx), sy = medium_smooth(y - fy);
    int64_t i = (int64_t)fx, j = (int64_t)fy;
    double a = medium_cell(seed, i, j), b = medium_cell(seed, i + 1, j);
    double c = medium_cell(seed, i, j + 1), d = medium_cell(seed, i + 1, j + 1);
    double top = a + (b - a) * sx, bottom = c + (d - c) * sx;
    return top + (bottom - top) * sy;
}

/* Paint one pixel of a stroke: u along it from its start (0) to its end (1), v across it (-1..1); length and
 * width its size in pixels.  Streaks rgb (straight, the blending space), frays *alpha (coverage times the
 * stroke's alpha) at the stroke's edges and dry tail, and lays the paint over *height. */
static inline void medium_paint(const double *m, double seed, double length, double width, double u, double v,
                                double rgb[3], double *alpha, float *height)
{
    u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
    v = v < -1.0 ? -1.0 : (v > 1.0 ? 1.0 : v);
    uint32_t s = (uint32_t)seed;
    double aspect = length / (width > 1e-9 ? width : 1e-9);
    double across = (v + 1.0) * 0.5, along = u * (aspect < MEDIUM_MAX_ALONG ? aspect : MEDIUM_MAX_ALONG);
    double bristles = width / m[M_PITCH];
    bristles = bristles < MEDIUM_BRISTLES_MIN ? MEDIUM_BRISTLES_MIN : (bristles > MEDIUM_BRISTLES_MAX ? MEDIUM_BRISTLES_MAX : bristles);
    double wc = medium_step(0.8, 2.5, width / MEDIUM_CLUMPS), wf = medium_step(0.8, 2.5, width / bristles);
    /* an octave faded out is not computed (its weight is 0: the same as any value) */
    double nc = wc > 0.0 ? medium_noise(s, across * MEDIUM_CLUMPS, along * 0.15) : 0.5;
    double nf = wf > 0.0 ? medium_noise(s ^ 0x5bd1e995U, across * bristles, along * 0.35 * bristles / 17.0) : 0.5;
    double streak = wc * (2.0 * nc - 1.0) * CLUMP_SHARE + wf * (2.0 * nf - 1.0) * (1.0 - CLUMP_SHARE);
    double tone = 1.0 + m[M_STREAK] * streak;
    for (int k = 0; k < 3; k++)
        rgb[k] *= tone;
    /* the bristles run dry past 70 % of the length, and the outer ones leave a frayed edge */
    double dry = u > 0.7 ? (u - 0.7) / 0.3 * m[M_DRY] : 0.0, edge = fabs(v) > 0.8 ? (fabs(v) - 0.8) * 2.5 : 0.0;
    dry = dry > 0.6 * edge * m[M_DRY] ? dry : 0.6 * edge * m[M_DRY];
    *alpha *= medium_step(dry - 0.12, dry + 0.12, 0.5 + 0.5 * streak);
    /* a brush's footprint has no corners: a superellipse |2u - 1|^8 + v^8 <= 1 with a ragged rim, its edge
     * anti-aliased over a pixel like the brushes' own */
    double t2 = (2.0 * u - 1.0) * (2.0 * u - 1.0), t4 = t2 * t2, v4 = v * v * v * v;
    double r = sqrt(sqrt(sqrt(t4 * t4 + v4 * v4)));
    double rim = 1.0 - RAGGED * medium_noise(s ^ 0x27d4eb2dU, u * 6.0, (v + 1.0) * 3.0);
    double inside = 0.5 - (r - rim) * 0.5 * (length < width ? length : width);
    *alpha *= inside < 0.0 ? 0.0 : (inside > 1.0 ? 1.0 : inside);
    /* a rounded bead of paint, thickest where the brush first touched, thinning to the tail */
    double taper = medium_step(0.0, 0.12, u) * (1.0 - 0.85 * medium_step(0.8, 1.0, u)), v2 = v * v;
    double profile = 1.0 - v2;
    double load = (1.0 - 0.5 * u * u) * (1.0 + 0.3 * exp(-u / 0.1)) * taper;
    /* the grooves the bristles leave: fine, so a print shows them and its average does not */
    double groove = wf * (2.0 * nf - 1.0);
    double paint = m[M_THICKNESS] * (width < MEDIUM_MAX_BODY ? width : MEDIUM_MAX_BODY) * load * profile * (1.0 + GROOVE * groove);
    double covered = *alpha * m[M_COVER] * profile * taper; /* the relief under it goes as smoothly */
    *height = (float)(*height * (1.0 - covered) + *alpha * paint);
}

#endif
