/* The brush of a paint medium (medium.h tells the model; strokefmt/render/bristles.py is the numpy twin): a
 * stroke's tables, made once a stroke and band, and its pixels painted a row at a time. */
#include <math.h>
#include <stdint.h>

#include "medium.h"

/* The octaves of the streaks across a brush of `width` pixels, at its n entries (a = i / (n - 1)): the tone
 * (octaves of equal strength, over the square root of their number), the groove (strength halving an octave)
 * and octave 2's value.  Each octave's lattice values are hashed once a cell, not once an entry. */
static void medium_streaks(double bristles, uint32_t seed, double width, long n, double *tone, double *groove,
                           double *second)
{
    double scale = 1.0, octaves = 0.0;
    for (long i = 0; i < n; i++)
        tone[i] = groove[i] = 0.0, second[i] = 0.5;
    for (double cells = MEDIUM_CLUMPS; cells <= bristles; cells *= 2.0, scale *= 0.5, octaves += 1.0) {
        double px = width / cells, entries = (double)(n - 1) / cells;
        double fade = medium_step(1.0, 2.5, px < entries ? px : entries);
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
}

/* The table across a brush of `width` pixels and `aspect` (length over width): n entries of A_COUNT. */
static void medium_across(double bristles, uint32_t seed, double width, double aspect, double dry_from, long n,
                          double *scratch, float *out)
{
    double *tone = scratch, *groove = scratch + n, *second = scratch + 2 * n;
    medium_streaks(bristles, seed, width, n, tone, groove, second);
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
    /* a narrower brush has fewer bristles: as many times the square root of its part of MEDIUM_BROAD */
    double part = sqrt(width / (MEDIUM_BROAD * (m[M_SIDE] > 1.0 ? m[M_SIDE] : 1.0)));
    br->bristles = m[M_BRISTLES] * (part < 1.0 ? part : 1.0);
    br->bristles = br->bristles > MEDIUM_FEWEST ? br->bristles : MEDIUM_FEWEST;
    medium_across(br->bristles, br->seed, width, aspect, br->dry_from, br->na, br->scratch, br->across);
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

static inline __attribute__((always_inline)) void medium_chunk(const medium_brush *restrict br, int n,
                                                               const double *restrict u_in,
                                                               const double *restrict v_in, double *restrict tone,
                                                               double *restrict alpha, float *restrict height)
{
    const double *m = br->m;
    const float *restrict across = br->across, *restrict along = br->along, *restrict sides = br->sides;
    double u[MEDIUM_CHUNK], v[MEDIUM_CHUNK], e[A_COUNT][MEDIUM_CHUNK], dash[MEDIUM_CHUNK];
    int index[MEDIUM_CHUNK];
    double last = (double)(br->na - 1), length = br->length, width = br->width, dry_from = br->dry_from;
    double splay = m[M_SPLAY], band = MEDIUM_SPLAY * splay, inv_band = band > 0.0 ? 1.0 / band : 0.0;
    double wobble = MEDIUM_WOBBLE * splay * 2.0, lift = br->lift, lift_from = br->lift_from;
    double lift_rate = 1.0 / (1.0 - lift_from);
    double rate = br->dash_rate, skips = br->dash_rate * MEDIUM_SKIPS, side_rate = br->side_rate;
    double body = m[M_THICKNESS] * (width < MEDIUM_MAX_BODY ? width : MEDIUM_MAX_BODY);
    double streak_k = m[M_STREAK], cover = m[M_COVER], wdash = br->wdash;
    int na2 = (int)br->na - 2, nl2 = (int)br->nl - 2, ns2 = (int)br->ns - 2;
    for (int i = 0; i < n; i++) {
        u[i] = u_in[i] < 0.0 ? 0.0 : (u_in[i] > 1.0 ? 1.0 : u_in[i]);
        v[i] = v_in[i] < -1.0 ? -1.0 : (v_in[i] > 1.0 ? 1.0 : v_in[i]);
        double fa = (v[i] + 1.0) * 0.5 * last;
        int k = (int)fa;
        index[i] = k < na2 ? k : na2;
    }
    for (int k = 0; k < A_COUNT; k++) /* the table across at v: its entries' linear mix */
        for (int i = 0; i < n; i++) {
            double fa = (v[i] + 1.0) * 0.5 * last, lo = across[index[i] * A_COUNT + k];
            e[k][i] = lo + ((double)across[index[i] * A_COUNT + k + A_COUNT] - lo) * (fa - (double)index[i]);
        }
    for (int i = 0; i < n; i++) { /* the track's dashes: its paint thicker and thinner along it (x >= 0) */
        double x = u[i] * rate + e[A_PHASE][i];
        int j = (int)x;
        double s = x - (double)j;
        j = j < nl2 ? j : nl2;
        double lo = along[j];
        dash[i] = lo + ((double)along[j + 1] - lo) * (s * s * (3.0 - 2.0 * s));
        tone[i] = 1.0 + streak_k * ((1.0 - DASH_SHARE) * e[A_TONE][i] + DASH_SHARE * wdash * (2.0 * dash[i] - 1.0));
    }
    for (int i = 0; i < n; i++) {
        /* where the track starts and ends, anti-aliased over a pixel along */
        double shape = clip01(0.5 + (u[i] - e[A_START][i]) * length) * clip01(0.5 + (e[A_END][i] - u[i]) * length);
        /* past dry_from the tracks break up, the lightest paint first, until each one's end */
        double end = e[A_END][i], span = end > dry_from + 1e-6 ? end - dry_from : 1e-6;
        double d = (u[i] - dry_from) / span, x = u[i] * skips + e[A_PHASE][i] * 3.0;
        int g = (int)x;
        double s = x - (double)g;
        g = g < nl2 ? g : nl2;
        double lo = along[g], skip = lo + ((double)along[g + 1] - lo) * (s * s * (3.0 - 2.0 * s));
        double wet = 0.5 + 0.5 * (0.5 * (2.0 * skip - 1.0) + 0.3 * (2.0 * dash[i] - 1.0) + 0.2 * e[A_TONE][i]);
        double dry = ramp(wet, 1.1 * d - 0.2, 5.0);
        shape *= u[i] > dry_from ? dry : 1.0;
        /* the sides wander and close in towards the tail as the brush lifts, and the outer bristles splay:
         * each outer track reaches out as far as its own value and its skips take it */
        double av = fabs(v[i]), y = u[i] * side_rate;
        int q = (int)y;
        double t = y - (double)q;
        q = q < ns2 ? q : ns2;
        double slo = sides[q], wander = slo + ((double)sides[q + 1] - slo) * (t * t * (3.0 - 2.0 * t));
        double envelope = 1.0 - wobble * wander - lift * ramp(u[i], lift_from, lift_rate);
        double side = clip01(0.5 + (envelope - av) * width * 0.5);
        double far = (av - envelope + band) * inv_band;
        double splayed = far > 0.0 ? ramp(0.4 * e[A_SPLAY][i] + 0.6 * skip, far - 0.1, 5.0) : 1.0;
        shape *= side * splayed;
        alpha[i] *= shape;
    }
    /* a rounded bead of paint, thickest where the brush first touched, thinning to the tail, grooved by the
     * bristles; it covers the relief under it as smoothly */
    for (int i = 0; i < n; i++) {
        double w = u[i], profile = 1.0 - v[i] * v[i];
        double taper = ramp(w, 0.0, 1.0 / 0.12) * (1.0 - 0.85 * ramp(w, 0.8, 5.0));
        double f = 1.0 - w * (1.0 / 0.3), first = w < 0.3 ? f * f * f : 0.0;
        double load = (1.0 - 0.5 * w * w) * (1.0 + 0.3 * first) * taper;
        double paint = body * load * (profile + GROOVE * e[A_GROOVE][i]);
        double covered = alpha[i] * cover * profile * taper;
        height[i] = (float)(height[i] * (1.0 - covered) + alpha[i] * (paint > 0.0 ? paint : 0.0));
    }
}

__attribute__((target_clones("avx2", "default"))) void medium_row(const medium_brush *br, long n, const double *u,
                                                                   const double *v, double *tone, double *alpha,
                                                                   float *height)
{
    for (long i = 0; i < n; i += MEDIUM_CHUNK) {
        int count = n - i < MEDIUM_CHUNK ? (int)(n - i) : MEDIUM_CHUNK;
        medium_chunk(br, count, u + i, v + i, tone + i, alpha + i, height + i);
    }
}
