/* A paint medium (strokefmt/render/medium.py): each stroke painted by a brush of bristles, after Strassmann's
 * "Hairy brushes" (SIGGRAPH 1986) and Baxter et al.'s DAB (SIGGRAPH 2001): every bristle leaves a track of its
 * own along the stroke, lighter or darker, raised or grooved, starting where the bristle touched down and ending
 * where its paint ran out; the outer bristles splay, so the sides are ragged, and past the stroke's middle the
 * tracks break up as the brush runs dry.  The twin of render/bristles.py's `paint`, to float rounding: both build the
 * same tables from the same hashes.
 *
 * All of it is fixed to the stroke: a brush's tables are made from a seed of the stroke's own values over
 * (across, along) in the stroke's own coordinates, so a render at twice the size shows the same marks, finer.
 * The bristles are of a number across the brush (M_BRISTLES, a real brush's few dozen to a few hundred), not of
 * a width on the canvas, so a lone stroke shows its brushwork at any print size; each octave of them fades out
 * when it comes closer than about two pixels, so a small render is the large one's average.
 *
 * A brush is made once a stroke (and band): `medium_brush_init` fills a table across the stroke (one entry a
 * pixel of its width, at most MEDIUM_ACROSS_MAX) and lattices along it, and `medium_row` reads them, so a
 * pixel costs a few lookups rather than a noise of several octaves. */
#ifndef STROKEFMT_MEDIUM_H
#define STROKEFMT_MEDIUM_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

/* The medium's parameters, a row of M_COUNT doubles (Medium.kernel_params). */
enum { M_STREAK, M_THICKNESS, M_COVER, M_DRY, M_BRISTLES, M_SPLAY, M_SIDE, M_KIND, M_P0, M_P1, M_P2, M_P3, M_P4,
       M_P5, M_P6, M_COUNT }; /* M_SIDE: the canvas's longer side, pixels; M_KIND: which medium (media.h), whose own
                           parameters are M_P0.. */
/* A brush's table across: each entry's tone and groove (the bristles' streaks, the coarse clumps to the single
 * bristles), where its track starts and ends (u), the phase of its dashes and how far out it still splays. */
enum { A_TONE, A_GROOVE, A_START, A_END, A_PHASE, A_SPLAY, A_COUNT };
#define MEDIUM_FULL 48.0         /* octaves of fewer cells streak as the square root of their part of this: a
                                    print averaged down shows the clumps, not the single bristles */
#define MEDIUM_HAIR (1.0 / 2000.0) /* a single hair's width over the canvas's longer side (1 mm on 2 m) */
#define MEDIUM_SQRT2 1.4142135623730951
#define MEDIUM_HAIRS 1.1         /* the hairs' strength in the streaks, where they come to MEDIUM_HAIR_TO pixels */
#define MEDIUM_HAIR_FROM 0.75    /* ...fading out below, gone at MEDIUM_HAIR_FROM */
#define MEDIUM_HAIR_TO 1.75
#define MEDIUM_CLUMPS 3.0        /* cells across the coarsest octave of the streaks; each next one has twice */
#define MEDIUM_ACROSS_MAX 1024   /* entries of a brush's table across */
#define MEDIUM_ALONG_MAX 4096    /* lattice points of its dashes along */
#define MEDIUM_BROAD 0.2         /* a brush this part of the canvas side wide has all M_BRISTLES; a narrower
                                    one as many times the square root of its part of that, at least: */
#define MEDIUM_FEWEST 48.0
#define MEDIUM_TRACK 8.0         /* bristles to a track: a track's start, end, dashes and splay are its own */
#define MEDIUM_DASH 0.4          /* a dash's length along a track, over the stroke's width */
#define MEDIUM_SKIPS 4.0         /* a dry track skips at this many times its dashes' rate */
#define MEDIUM_PHASES 8.0        /* the dashes' phases run over this many lattice cells */
#define DASH_SHARE 0.2           /* of the streaks, the dashes' share; the rest the tracks' */
#define GROOVE 0.3               /* depth of the bristles' grooves, over the paint's thickness */
#define MEDIUM_HEAD 0.3          /* how far the blunt start rounds in, over the width */
#define MEDIUM_TAIL 0.35         /* how far the tail's tracks end short at the sides, over the width */
#define MEDIUM_WOBBLE 0.08       /* how far the sides wander in, over the half width, at splay 1 */
#define MEDIUM_LIFT 0.2          /* the most the sides close in over the tail as the brush lifts, over the
                                    half width (each stroke's own part of it) */
#define MEDIUM_SPLAY 0.3         /* the outer part of the half width whose bristles splay, at splay 1 */
/* Widths (pixels) past which paint is no thicker, and lengths over width past which a stroke's dashes grow
 * no shorter: no stroke on a printable canvas comes near them, and past them a height or a lattice overflows. */
#define MEDIUM_MAX_BODY 65536.0
#define MEDIUM_MAX_ALONG 1.0e6

typedef struct {
    float *height;        /* (h, w) paint height in pixels, or NULL: flat colour */
    const double *marks;  /* (n, 3): each stroke's seed, length and width in pixels */
    const double *m;      /* M_COUNT parameters */
} medium_job;

/* One stroke's brush: its tables and the values every pixel of it shares. */
typedef struct {
    const double *m;
    int kind; /* M_KIND: oil's tables below are made only for oil */
    uint32_t seed;
    double length, width, bristles, dash_rate, side_rate, wdash, dry_from, lift, lift_from;
    long na, nl, ns;
    float across[MEDIUM_ACROSS_MAX * A_COUNT];
    float along[MEDIUM_ALONG_MAX];  /* the dashes' lattice (the other media: their first noise's, media.h) */
    float sides[MEDIUM_ALONG_MAX];  /* the sides' wander's lattice (the other media: their second noise's) */
    /* the other media's two noises over (along in widths, v): each one's lattice cells across and along, its
     * first row, its scales and salt (media.h, media_table) */
    long tnx[2], tny[2];
    double ty0[2], tsx[2], tsy[2];
    uint32_t tsalt[2];
    double scratch[3 * MEDIUM_ACROSS_MAX];
} medium_brush;

static inline uint32_t medium_mix(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352dU;
    x ^= x >> 15;
    x *= 0x846ca68bU;
    x ^= x >> 16;
    return x;
}

/* A value in [0, 1) for lattice point i of one of a stroke's noises. */
static inline double medium_cell(uint32_t seed, int64_t i)
{
    return medium_mix(seed ^ ((uint32_t)i * 0x9E3779B1U + 0x632BE5ABU)) * (1.0 / 4294967296.0);
}

static inline double medium_smooth(double t) { return t * t * (3.0 - 2.0 * t); }

static inline double medium_step(double lo, double hi, double x)
{
    double t = (x - lo) / (hi - lo);
    return medium_smooth(t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t));
}

/* The salts of a brush's noises (render/bristles.py, SALT_*). */
#define SALT_OCTAVE 0x5bd1e995U
#define SALT_END 0x27d4eb2dU
#define SALT_PHASE 0x165667b1U
#define SALT_SPLAY 0xd3a2646cU
#define SALT_DASH 0xfd7046c5U
#define SALT_SIDE 0xb55a4f09U
#define SALT_PRESSURE 0x9e3779b9U
#define SALT_LIFT 0x2545f491U
#define SALT_HAIR 0x68e31da4U

/* Make the brush of a stroke: its seed, and its length and width in pixels (medium.c). */
void medium_brush_init(medium_brush *br, const double *m, double seed, double length, double width);

/* Paint n pixels of a stroke (medium.c): u[i] along it from its start (0) to its end (1), v[i] across it
 * (-1..1), inside[i] its distance inside the outline in pixels (NULL where the kernel does not know it).  Gives
 * tone[i], the factor the bristles' streaks lay on its straight colour, shapes alpha[i] (coverage times the
 * stroke's alpha) by the bristles' tracks, and lays the paint over height[i] (for the other media, height is
 * the paper's grain, read: media.h). */
void medium_row(const medium_brush *br, long n, const double *u, const double *v, const double *inside,
                double *tone, double *alpha, float *height);

/* The most pixels medium_row works on at once (its stages are loops over them). */
#define MEDIUM_CHUNK 64

/* One pixel: medium_row of one, its tone laid on rgb. */
static inline void medium_paint(const medium_brush *br, double u, double v, double inside, double rgb[3],
                                double *alpha, float *height)
{
    double tone;
    medium_row(br, 1, &u, &v, inside > -1e29 ? &inside : NULL, &tone, alpha, height);
    for (int k = 0; k < 3; k++)
        rgb[k] *= tone;
}

#endif
