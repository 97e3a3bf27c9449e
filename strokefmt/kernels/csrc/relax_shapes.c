/* strokes-relax's shapes: made at random, mutated, and rasterized to spans (a pixel is in when its centre is).
 *
 * Parameters (working pixels; angles in degrees counter-clockwise as displayed, y down):
 *   triangle          x1 y1 x2 y2 x3 y3        rectangle        x1 y1 x2 y2 (opposite corners)
 *   rotated rectangle cx cy hl hw angle         ellipse          cx cy rx ry
 *   rotated ellipse   cx cy rx ry angle         circle           cx cy r
 *   line              x1 y1 x2 y2 width         (a round-capped capsule, as a path stroke draws it)
 *   bezier            x1 y1 cx cy x2 y2 width   (quadratic, drawn as BEZIER_SEGMENTS capsules)
 *   polygon           x1 y1 .. x4 y4            (even-odd, as the `fill` brush)
 * Random shapes and steps follow primitive and Geometrize: sizes up to 32 pixels and moves of 16 at 256 pixels
 * (times the frame's scale), angles moved by 32 degrees. */
#include <math.h>
#include <string.h>

#include "relax.h"

static uint64_t splitmix(uint64_t *x)
{
    uint64_t z = (*x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/* xoshiro256**, one independent stream per (seed, stream, step): results do not depend on the thread a
 * stream runs on. */
void rng_seed(rng_t *r, uint64_t seed, uint64_t stream, uint64_t step)
{
    uint64_t x = seed * 0xD1B54A32D192ED03ULL ^ stream * 0xABC98388FB8FAC03ULL ^ step * 0x8CB92BA72F3D8DD7ULL;
    for (int k = 0; k < 4; k++)
        r->s[k] = splitmix(&x);
}

static uint64_t rng_next(rng_t *r)
{
    uint64_t *s = r->s, result = ((s[1] * 5) << 7 | (s[1] * 5) >> 57) * 9, t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = s[3] << 45 | s[3] >> 19;
    return result;
}

double rng_uniform(rng_t *r) { return (rng_next(r) >> 11) * 0x1.0p-53; }

double rng_normal(rng_t *r)
{
    double u = 1.0 - rng_uniform(r), v = rng_uniform(r);
    return sqrt(-2.0 * log(u)) * cos(2.0 * M_PI * v);
}

static double between(rng_t *r, double lo, double hi) { return lo + (hi - lo) * rng_uniform(r); }
static double clampd(double v, double lo, double hi) { return v < lo ? lo : v > hi ? hi : v; }

/* The widest a line or a Bezier may grow, in pixels at 256 px (Geometrize's are 1 px; these are strokes). */
#define LINE_WIDTH 8.0

/* Number of geometry parameters of each kind, and which of them are points (x at even index) or lengths. */
static const int PARAMS[SH_KINDS] = {6, 4, 5, 4, 5, 3, 5, 7, 8};

/* The elongated brushes are at most 1 / MIN_ASPECT times as long as wide (thinness F <= 0.999, spec 1.3:
 * sqrt((1 - F) / (1 + F))); a shape the search keeps must be drawable as found. */
#define MIN_ASPECT 0.022366272028293

static void keep_aspect(shape_t *s)
{
    double *p = s->p;
    if (s->kind == SH_RECTANGLE) {
        double w = fabs(p[2] - p[0]), h = fabs(p[3] - p[1]), least = MIN_ASPECT * fmax(w, h);
        int axis = w < h ? 0 : 1; /* the short side's coordinates p[axis], p[axis + 2] */
        double side = fmin(w, h), mid = 0.5 * (p[axis] + p[axis + 2]), sign = p[axis + 2] >= p[axis] ? 1 : -1;
        if (side < least)
            p[axis] = mid - sign * least / 2, p[axis + 2] = mid + sign * least / 2;
    } else if (s->kind == SH_ROTATED_RECTANGLE || s->kind == SH_ELLIPSE || s->kind == SH_ROTATED_ELLIPSE) {
        int short_one = p[2] < p[3] ? 2 : 3;
        p[short_one] = fmax(p[short_one], MIN_ASPECT * p[5 - short_one]);
    }
}

void shape_random(shape_t *s, int kind, rng_t *r, const frame_t *f, double alpha)
{
    double w = f->w, h = f->h, size = 32.0 * f->scale, x = between(r, 0, w), y = between(r, 0, h);
    double *p = s->p;
    memset(s, 0, sizeof *s);
    s->kind = kind;
    s->alpha = alpha > 0 ? alpha : 0.5;
    switch (kind) {
    case SH_RECTANGLE:
        p[0] = x, p[1] = y, p[2] = x + between(r, 1, size), p[3] = y + between(r, 1, size);
        break;
    case SH_ROTATED_RECTANGLE: case SH_ELLIPSE: case SH_ROTATED_ELLIPSE:
        /* Geometrize's 1..32 px: a rectangle's sides, an ellipse's radii */
        p[0] = x, p[1] = y, p[2] = between(r, 0.5, size / 2), p[3] = between(r, 0.5, size / 2);
        p[4] = kind == SH_ELLIPSE ? 0.0 : between(r, 0, 180);
        if (kind != SH_ROTATED_RECTANGLE)
            p[2] *= 2, p[3] *= 2;
        break;
    case SH_CIRCLE:
        p[0] = x, p[1] = y, p[2] = between(r, 1, size);
        break;
    case SH_LINE:
        p[0] = x + between(r, -size, size), p[1] = y + between(r, -size, size);
        p[2] = x + between(r, -size, size), p[3] = y + between(r, -size, size), p[4] = between(r, 1, size / 8);
        break;
    case SH_BEZIER:
        for (int k = 0; k < 6; k += 2)
            p[k] = between(r, 0, w), p[k + 1] = between(r, 0, h);
        p[6] = between(r, 1, size / 8);
        break;
    default: /* triangle, polygon: corners about a random point */
        for (int k = 0; k < PARAMS[kind]; k += 2)
            p[k] = x + between(r, -size, size), p[k + 1] = y + between(r, -size, size);
    }
    keep_aspect(s);
}

/* One random change: a point moved, a length changed, the angle turned or (alpha_free) the alpha changed. */
void shape_mutate(shape_t *s, rng_t *r, const frame_t *f, double step, int alpha_free)
{
    double move = 16.0 * f->scale * step, w = f->w, h = f->h, most = 2.0 * (w > h ? w : h);
    double *p = s->p;
    int k = s->kind, nparams = PARAMS[k];
    int points = k == SH_TRIANGLE || k == SH_RECTANGLE || k == SH_POLYGON ? nparams / 2
               : k == SH_LINE ? 2 : k == SH_BEZIER ? 3 : 1;
    int lengths = nparams - 2 * points - (k == SH_ROTATED_RECTANGLE || k == SH_ROTATED_ELLIPSE);
    int choices = points + lengths + (k == SH_ROTATED_RECTANGLE || k == SH_ROTATED_ELLIPSE) + (alpha_free != 0);
    int c = (int)(rng_uniform(r) * choices);
    if (c < points) {
        p[2 * c] = clampd(p[2 * c] + move * rng_normal(r), -0.1 * w, 1.1 * w);
        p[2 * c + 1] = clampd(p[2 * c + 1] + move * rng_normal(r), -0.1 * h, 1.1 * h);
    } else if (c < points + lengths) {
        int at = 2 * points + (c - points);
        int width = k == SH_LINE || k == SH_BEZIER; /* a line stays a line: at most LINE_WIDTH at 256 px */
        p[at] = clampd(p[at] + (width ? 0.25 : 1.0) * move * rng_normal(r), width ? 1.0 : 0.5,
                       width ? LINE_WIDTH * f->scale : most);
    } else if (c < choices - (alpha_free != 0)) {
        p[4] = fmod(p[4] + 32.0 * step * rng_normal(r) + 360.0, 180.0);
    } else {
        s->alpha = clampd(s->alpha + 0.06 * step * rng_normal(r), 0.05, 1.0);
    }
    keep_aspect(s);
}
