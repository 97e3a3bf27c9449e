/* The brush of a paint medium (medium.h tells the model; strokefmt/render/bristles.py is the numpy twin): a
 * stroke's tables, made once a stroke and band, and its pixels painted a row at a time. */
#include <math.h>
#include <stdint.h>

#include "media.h"

/* The octaves of the streaks across a brush of `width` pixels, at its n entries (a = i / (n - 1)): the tone
 * (octaves of equal strength, over the square root of their number), the groove (strength halving an octave)
 * and octave 2's value.  Each octave's lattice values are hashed once a cell, not once an entry. */
/* The single hairs of a brush, of one width on the canvas (`hair` pixels, MEDIUM_HAIR of its longer side, as a
 * real brush's are), added to its streaks at MEDIUM_HAIRS of their strength where they come to MEDIUM_HAIR_TO
 * pixels or more, fading out below: a print shows them as a close look at a canvas does (grooves falling as 1/f with the other octaves).
 * Each hair's value is the difference of two neighbouring ones of a value noise (times sqrt 2: the same spread):
 * its mean over k hairs falls as 1/k, not 1/sqrt k, so a print averaged down to the painting's size keeps
 * little of them while a close look shows them all. */
static void medium_hairs(uint32_t seed, double width, double hair, long n, double *tone, double *groove)
{
    double cells = width / (hair > 1e-9 ? hair : 1e-9), entries = (double)(n - 1) / cells;
    double fade = medium_step(MEDIUM_HAIR_FROM, MEDIUM_HAIR_TO, hair < entries ? hair : entries) * MEDIUM_HAIRS;
    if (fade <= 0.0)
        return;
    uint32_t salt = seed ^ SALT_HAIR;
    int64_t cell = -1;
    double before = 0.0, lo = 0.0, hi = 0.0;
    for (long i = 0; i < n; i++) {
        double x = (double)i / (double)(n - 1) * cells, fx = (double)(int64_t)x;
        if ((int64_t)fx != cell) {
            cell = (int64_t)fx;
            before = medium_cell(salt, cell - 1), lo = medium_cell(salt, cell), hi = medium_cell(salt, cell + 1);
        }
        double s = medium_smooth(x - fx);
        double value = MEDIUM_SQRT2 * ((lo + (hi - lo) * s) - (before + (lo - before) * s));
        tone[i] += fade * value;
        groove[i] += fade * value * MEDIUM_CLUMPS / cells;
    }
}

static void medium_streaks(double bristles, double hair, uint32_t seed, double width, long n, double *tone,
                           double *groove, double *second)
{
    double scale = 1.0, octaves = 0.0;
    for (long i = 0; i < n; i++)
        tone[i] = groove[i] = 0.0, second[i] = 0.5;
    for (double cells = MEDIUM_CLUMPS; cells <= bristles; cells *= 2.0, scale *= 0.5, octaves += 1.0) {
        double px = width / cells, entries = (double)(n - 1) / cells;
        double fade = medium_step(1.0, 2.5, px < entries ? px : entries);
        fade *= cells < MEDIUM_FULL ? sqrt(cells / MEDIUM_FULL) : 1.0; /* the clumps streak less */
        uint32_t salt = seed ^ (SALT_OCTAVE * (uint32_t)(octaves + 1.0));
        int64_t cell = -1;
        double lo = 0.0, hi = 0.0;
        for (long i = 0; i < n; i++) {
            double x = (double)i / (double)(n - 1) * cells, fx = (double)(int64_t)x; /* x >= 0: floor */
            if ((int64_t)fx != cell) {
                cell = (int64_t)fx;
                lo = medium_cell(salt, cell), hi = medium_cell(salt, cell + 1);
            }
            double value = lo + (hi - lo) * medium_smooth(x - fx);
            tone[i] += fade * (2.0 * value - 1.0);
            groove[i] += fade * (2.0 * value - 1.0) * scale;
            if (octaves == 2.0)
                second[i] = value;
        }
    }
    double norm = 1.0 / sqrt(octaves > 1.0 ? octaves : 1.0);
    for (long i = 0; i < n; i++)
        tone[i] *= norm;
    medium_hairs(seed, width, hair, n, tone, groove);
}

/* The table across a brush of `width` pixels and `aspect` (length over width): n entries of A_COUNT; its streaks
 * octaves run to `finest` cells across, its tracks are `bristles` / MEDIUM_TRACK. */
static void medium_across(double finest, double bristles, double hair, uint32_t seed, double width, double aspect,
                          double dry_from, long n, double *scratch, float *out)
{
    double *tone = scratch, *groove = scratch + n, *second = scratch + 2 * n;
    medium_streaks(finest, hair, seed, width, n, tone, groove, second);
    /* each track's own values (a clump of MEDIUM_TRACK bristles), faded to their mean when the tracks come
     * closer than about two pixels */
    double tracks = bristles / MEDIUM_TRACK, px = width / tracks, entries = (double)(n - 1) / tracks;
    double wb = medium_step(1.0, 2.5, px < entries ? px : entries), pressure = medium_cell(seed ^ SALT_PRESSURE, 0);
    int64_t track = -1;
    double own_end = 0.5, own_phase = 0.5, own_splay = 0.5;
    for (long i = 0; i < n; i++) {
        double a = (double)i / (double)(n - 1), v = 2.0 * a - 1.0;
        int64_t b = (int64_t)(a * tracks); /* a >= 0: floor */
        if (b != track) {
            track = b;
            own_end = wb * medium_cell(seed ^ SALT_END, b) + (1.0 - wb) * 0.5;
            own_phase = wb * medium_cell(seed ^ SALT_PHASE, b) + (1.0 - wb) * 0.5;
            own_splay = wb * medium_cell(seed ^ SALT_SPLAY, b) + (1.0 - wb) * 0.5;
        }
        double round = 1.0 - sqrt(1.0 - v * v);
        double start = MEDIUM_HEAD * (0.5 + pressure) * round / aspect + 0.04 * own_end / aspect;
        double end = 1.0 - MEDIUM_TAIL * round / aspect - (1.0 - dry_from) * 0.45 * (0.4 * second[i] + 0.6 * own_end);
        float *row = out + i * A_COUNT;
        row[A_TONE] = (float)tone[i];
        row[A_GROOVE] = (float)groove[i];
        row[A_START] = (float)start;
        row[A_END] = (float)(end > start + 0.05 ? end : start + 0.05);
        row[A_PHASE] = (float)(MEDIUM_PHASES * own_phase);
        row[A_SPLAY] = (float)own_splay;
    }
}

/* Make the brush of a stroke: its seed, and its length and width in pixels. */
void medium_brush_init(medium_brush *br, const double *m, double seed, double length, double width)
{
    length = length > 1e-9 ? length : 1e-9;
    width = width > 1e-9 ? width : 1e-9;
    br->kind = (int)m[M_KIND];
    if (br->kind != MEDIUM_OIL) { /* the other media need the stroke's seed and size, and their noises */
        br->m = m, br->seed = (uint32_t)seed, br->width = width;
        br->length = length / width < MEDIUM_MAX_ALONG ? length : width * MEDIUM_MAX_ALONG; /* (their lattices fit) */
        if (br->kind == MEDIUM_WATERCOLOR)
            watercolor_init(br);
        else if (br->kind == MEDIUM_INK)
            ink_init(br);
        else
            pastel_init(br);
        return;
    }
    double aspect = length / width;
    aspect = aspect < MEDIUM_MAX_ALONG ? aspect : MEDIUM_MAX_ALONG;
    br->m = m;
    br->seed = (uint32_t)seed;
    br->length = length, br->width = width;
    /* the tail dries and the brush lifts over a part of the length, at most 1.8 and 1.35 widths */
    br->dry_from = 1.0 - 0.6 * m[M_DRY] * (aspect > 3.0 ? 3.0 / aspect : 1.0);
    br->lift_from = 1.0 - 0.45 * (aspect > 3.0 ? 3.0 / aspect : 1.0);
    double na = ceil(width < MEDIUM_MAX_BODY ? width : MEDIUM_MAX_BODY) + 2.0;
    br->na = na < MEDIUM_ACROSS_MAX ? (long)na : MEDIUM_ACROSS_MAX;
    /* a narrower brush has fewer tracks: as many times the square root of its part of MEDIUM_BROAD; its streaks
     * run to the finest bristles all the same (they fade out where they come too close) */
    double part = sqrt(width / (MEDIUM_BROAD * (m[M_SIDE] > 1.0 ? m[M_SIDE] : 1.0)));
    br->bristles = m[M_BRISTLES] * (part < 1.0 ? part : 1.0);
    br->bristles = br->bristles > MEDIUM_FEWEST ? br->bristles : MEDIUM_FEWEST;
    double canvas = m[M_SIDE] > 1.0 ? m[M_SIDE] : 1.0;
    medium_across(m[M_BRISTLES], br->bristles, MEDIUM_HAIR * canvas, br->seed, width, aspect, br->dry_from, br->na,
                  br->scratch, br->across);
    double rate = aspect / MEDIUM_DASH, most = (MEDIUM_ALONG_MAX - 3.0 * MEDIUM_PHASES - 3.0) / MEDIUM_SKIPS;
    br->dash_rate = rate < most ? rate : most;
    br->nl = (long)ceil(br->dash_rate * MEDIUM_SKIPS + 3.0 * MEDIUM_PHASES) + 2; /* the skips reach furthest */
    for (long i = 0; i < br->nl; i++)
        br->along[i] = (float)medium_cell(br->seed ^ SALT_DASH, i);
    double side = 2.0 * aspect, most_side = MEDIUM_ALONG_MAX - 3.0;
    br->side_rate = side < most_side ? side : most_side;
    br->ns = (long)ceil(br->side_rate) + 2;
    for (long i = 0; i < br->ns; i++)
        br->sides[i] = (float)medium_cell(br->seed ^ SALT_SIDE, i);
    br->wdash = medium_step(1.0, 2.5, width * MEDIUM_DASH);
    br->lift = MEDIUM_LIFT * medium_cell(br->seed ^ SALT_LIFT, 0);
}

/* A chunk of at most MEDIUM_CHUNK pixels of medium_row.  Its stages are branch-free loops over the chunk, so
 * they vectorize (the table lookups as gathers): every pixel computes the dry tail's and the sides' terms, and a
 * blend keeps them where they apply, which costs less than a branch a pixel. */

/* smoothstep((x - lo) * inv) with inv = 1 / (hi - lo): medium_step without its division */
static inline double ramp(double x, double lo, double inv)
{
    double t = (x - lo) * inv;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    return t * t * (3.0 - 2.0 * t);
}

static inline double clip01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

/* A chunk's pixels: u and v clipped, and each one's entry of the table across with its linear mix in e. */
typedef struct {
    double u[MEDIUM_CHUNK], v[MEDIUM_CHUNK], e[A_COUNT][MEDIUM_CHUNK], dash[MEDIUM_CHUNK];
    int index[MEDIUM_CHUNK];
} chunk;

#define INLINE static inline __attribute__((always_inline))

/* the smoothstep blend of a lattice at x >= 0 (its last pair held) */
INLINE double lattice(const float *restrict points, int last_pair, double x)
{
    int j = (int)x;
    double s = x - (double)j, lo;
    j = j < last_pair ? j : last_pair;
    lo = points[j];
    return lo + ((double)points[j + 1] - lo) * (s * s * (3.0 - 2.0 * s));
}

INLINE void chunk_places(const medium_brush *restrict br, int n, const double *restrict u_in,
                         const double *restrict v_in, chunk *restrict c)
{
    const float *restrict across = br->across;
    double last = (double)(br->na - 1);
    int na2 = (int)br->na - 2;
    for (int i = 0; i < n; i++) {
        c->u[i] = u_in[i] < 0.0 ? 0.0 : (u_in[i] > 1.0 ? 1.0 : u_in[i]);
        c->v[i] = v_in[i] < -1.0 ? -1.0 : (v_in[i] > 1.0 ? 1.0 : v_in[i]);
        int k = (int)((c->v[i] + 1.0) * 0.5 * last);
        c->index[i] = k < na2 ? k : na2;
    }
    for (int k = 0; k < A_COUNT; k++) /* the table across at v: its entries' linear mix */
        for (int i = 0; i < n; i++) {
            double fa = (c->v[i] + 1.0) * 0.5 * last, lo = across[c->index[i] * A_COUNT + k];
            c->e[k][i] = lo + ((double)across[c->index[i] * A_COUNT + k + A_COUNT] - lo) * (fa - (double)c->index[i]);
        }
}

/* the track's dashes: its paint thicker and thinner along it, and the tone the streaks lay on the colour */
INLINE void chunk_tones(const medium_brush *restrict br, int n, chunk *restrict c, double *restrict tone)
{
    double rate = br->dash_rate, streak_k = br->m[M_STREAK], wdash = br->wdash;
    int nl2 = (int)br->nl - 2;
    for (int i = 0; i < n; i++) {
        c->dash[i] = lattice(br->along, nl2, c->u[i] * rate + c->e[A_PHASE][i]);
        tone[i] = 1.0 + streak_k * ((1.0 - DASH_SHARE) * c->e[A_TONE][i]
                                    + DASH_SHARE * wdash * (2.0 * c->dash[i] - 1.0));
    }
}

/* where the tracks are: their starts and ends (anti-aliased over a pixel along); past dry_from their break-up,
 * the lightest paint first, until each one's end; and the sides, which wander and close in towards the tail as
 * the brush lifts, their outer bristles splayed, each outer track reaching out as far as its own value and its
 * skips take it */
INLINE void chunk_shapes(const medium_brush *restrict br, int n, const chunk *restrict c, double *restrict alpha)
{
    double length = br->length, width = br->width, dry_from = br->dry_from, skips = br->dash_rate * MEDIUM_SKIPS;
    double splay = br->m[M_SPLAY], band = MEDIUM_SPLAY * splay, inv_band = band > 0.0 ? 1.0 / band : 0.0;
    double wobble = MEDIUM_WOBBLE * splay * 2.0, lift = br->lift, lift_from = br->lift_from;
    double lift_rate = 1.0 / (1.0 - lift_from), side_rate = br->side_rate;
    int nl2 = (int)br->nl - 2, ns2 = (int)br->ns - 2;
    for (int i = 0; i < n; i++) {
        double u = c->u[i], end = c->e[A_END][i];
        double shape = clip01(0.5 + (u - c->e[A_START][i]) * length) * clip01(0.5 + (end - u) * length);
        double span = end > dry_from + 1e-6 ? end - dry_from : 1e-6, d = (u - dry_from) / span;
        double skip = lattice(br->along, nl2, u * skips + c->e[A_PHASE][i] * 3.0);
        double wet = 0.5 + 0.5 * (0.5 * (2.0 * skip - 1.0) + 0.3 * (2.0 * c->dash[i] - 1.0) + 0.2 * c->e[A_TONE][i]);
        shape *= u > dry_from ? ramp(wet, 1.1 * d - 0.2, 5.0) : 1.0;
        double av = fabs(c->v[i]), wander = lattice(br->sides, ns2, u * side_rate);
        double envelope = 1.0 - wobble * wander - lift * ramp(u, lift_from, lift_rate);
        double side = clip01(0.5 + (envelope - av) * width * 0.5), far = (av - envelope + band) * inv_band;
        double splayed = far > 0.0 ? ramp(0.4 * c->e[A_SPLAY][i] + 0.6 * skip, far - 0.1, 5.0) : 1.0;
        alpha[i] *= shape * side * splayed;
    }
}

/* a rounded bead of paint, thickest where the brush first touched, thinning to the tail, grooved by the
 * bristles; it covers the relief under it as smoothly */
INLINE void chunk_paint(const medium_brush *restrict br, int n, const chunk *restrict c,
                        const double *restrict alpha, float *restrict height)
{
    const double *m = br->m;
    double body = m[M_THICKNESS] * (br->width < MEDIUM_MAX_BODY ? br->width : MEDIUM_MAX_BODY), cover = m[M_COVER];
    for (int i = 0; i < n; i++) {
        double w = c->u[i], profile = 1.0 - c->v[i] * c->v[i];
        double taper = ramp(w, 0.0, 1.0 / 0.12) * (1.0 - 0.85 * ramp(w, 0.8, 5.0));
        double f = 1.0 - w * (1.0 / 0.3), first = w < 0.3 ? f * f * f : 0.0;
        double load = (1.0 - 0.5 * w * w) * (1.0 + 0.3 * first) * taper;
        double paint = body * load * (profile + GROOVE * c->e[A_GROOVE][i]);
        double covered = alpha[i] * cover * profile * taper;
        height[i] = (float)(height[i] * (1.0 - covered) + alpha[i] * (paint > 0.0 ? paint : 0.0));
    }
}

__attribute__((target_clones("avx2", "default"))) void medium_row(const medium_brush *br, long n, const double *u,
                                                                   const double *v, const double *inside,
                                                                   double *tone, double *alpha, float *height)
{
    switch (br->kind) {
    case MEDIUM_WATERCOLOR:
    case MEDIUM_INK: /* (ink is a wash with a felt's noises: ink.c) */
        wash_row(br, n, u, v, inside, tone, alpha, height);
        return;
    case MEDIUM_PASTEL:
        pastel_row(br, n, u, v, inside, tone, alpha, height);
        return;
    }
    chunk c;
    for (long i = 0; i < n; i += MEDIUM_CHUNK) {
        int count = n - i < MEDIUM_CHUNK ? (int)(n - i) : MEDIUM_CHUNK;
        chunk_places(br, count, u + i, v + i, &c);
        chunk_tones(br, count, &c, tone + i);
        if (br->m[M_P0] > 0.5) /* paint mixed as pigment (mix=pigment) streaks its K/S: as much lighter where the
                                  colour would be, to first order about a mid tone */
            for (int k = 0; k < count; k++)
                tone[i + k] = 1.0 / (tone[i + k] * tone[i + k]);
        chunk_shapes(br, count, &c, alpha + i);
        chunk_paint(br, count, &c, alpha + i, height + i);
    }
}
