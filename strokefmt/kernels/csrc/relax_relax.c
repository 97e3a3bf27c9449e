/* Haeberli's relaxation of a whole painting (1990, Figure 10): "stochastically perturbing the attributes of
 * the brush strokes, while minimizing the root mean squared difference".  Each round picks a stroke and tries
 * `proposals` mutations of it (in parallel, one random stream each); the best that lowers the error is kept.
 *
 * A proposal is judged exactly over the pixels the stroke covered or covers: they are recomposited over the
 * background with every stroke that touches them, the moved one with colour 0.  Compositing is linear in that
 * colour, so each pixel ends as A + B c, and the colour that minimises sum (T - A - B c)^2 is
 * sum B (T - A) / sum B^2 per channel (clipped to [0, 1]); the error follows in closed form from the same
 * sums.  So the moved stroke gets the best colour for what lies under it and over it. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "relax.h"

typedef struct {
    span_t *spans;
    long n, cap;
    int y0, y1, x0, x1; /* rows [y0, y1), columns [x0, x1) */
    long *row;          /* the spans of row y: spans[row[y - y0]] .. spans[row[y - y0 + 1] - 1] */
} covered;

/* The spans of s into c (its buffers grown as needed); 0 when out of memory. */
static int cover(const shape_t *s, const frame_t *f, covered *c, span_t *scratch)
{
    long n = shape_spans(s, f, scratch);
    if (n + 1 > c->cap) {
        free(c->spans), free(c->row);
        c->cap = n + 1;
        c->spans = malloc(sizeof(span_t) * c->cap);
        c->row = malloc(sizeof(long) * ((long)f->h + 2));
        if (!c->spans || !c->row)
            return 0;
    } else if (!c->row && !(c->row = malloc(sizeof(long) * ((long)f->h + 2)))) {
        return 0;
    }
    memcpy(c->spans, scratch, sizeof(span_t) * n);
    c->n = n, c->y0 = n ? scratch[0].y : 0, c->y1 = n ? scratch[n - 1].y + 1 : 0, c->x0 = f->w, c->x1 = 0;
    for (long y = 0; y <= c->y1 - c->y0; y++)
        c->row[y] = 0;
    for (long k = 0; k < n; k++) {
        c->row[scratch[k].y - c->y0 + 1] = k + 1;
        c->x0 = scratch[k].x0 < c->x0 ? scratch[k].x0 : c->x0;
        c->x1 = scratch[k].x1 > c->x1 ? scratch[k].x1 : c->x1;
    }
    for (long y = 1; y <= c->y1 - c->y0; y++) /* a row without spans starts where the row before ended */
        if (c->row[y] < c->row[y - 1])
            c->row[y] = c->row[y - 1];
    return 1;
}

typedef struct {
    model_t *m;
    const double *background;
    double *rows; /* the painting: n rows of SHAPE_ROW */
    covered *covers;
    long n, stroke, proposals;
    int alpha_free;
    double step, temperature;
    uint64_t seed, round;
    /* one of each a proposal */
    shape_t *trial;
    covered *trial_cover;
    double *delta, (*colour)[3], *a_buf, *b_buf;
    long *overlap;
    span_t *scratch;
    int *failed;
    long *place; /* a proposal that moves the stroke in the painting's order: its new index; -1 for the rest */
} relax_job;

static double alpha_of(const double *row) { return row[9]; }

/* A (3 a pixel) and B over [x0, x1) of row y: every stroke of overlap composited over the background, the
 * moved stroke (relax_job.stroke) as `moved` at `moved_alpha` with colour 0. */
/* Stroke k of overlap composited over [x0, x1) of row y into A and B (the moved one with colour 0). */
static void composite_stroke(const relax_job *job, long k, const covered *moved, double moved_alpha, long y,
                             long x0, long x1, double *A, double *B)
{
    int is_moved = k == job->stroke;
    const covered *c = is_moved ? moved : &job->covers[k];
    if (y < c->y0 || y >= c->y1)
        return;
    const double *row = job->rows + k * SHAPE_ROW;
    double a = is_moved ? moved_alpha : alpha_of(row), keep = 1.0 - a;
    double paint[3] = {is_moved ? 0.0 : row[10] * a, is_moved ? 0.0 : row[11] * a, is_moved ? 0.0 : row[12] * a};
    for (long s = c->row[y - c->y0]; s < c->row[y - c->y0 + 1]; s++) {
        long lo = c->spans[s].x0 > x0 ? c->spans[s].x0 : x0, hi = c->spans[s].x1 < x1 ? c->spans[s].x1 : x1;
        for (long x = lo; x < hi; x++) {
            B[x] = B[x] * keep + (is_moved ? a : 0.0);
            for (int ch = 0; ch < 3; ch++)
                A[3 * x + ch] = A[3 * x + ch] * keep + paint[ch];
        }
    }
}

/* A (3 a pixel) and B over [x0, x1) of row y: every stroke of overlap composited over the background in
 * order, the moved stroke (relax_job.stroke) as `moved` at `moved_alpha` with colour 0, at index `place` of
 * the order (its own index, or where a reordering proposal puts it). */
static void composite_row(const relax_job *job, const long *overlap, long count, const covered *moved,
                          double moved_alpha, long place, long y, long x0, long x1, double *A, double *B)
{
    for (long x = x0; x < x1; x++) {
        for (int ch = 0; ch < 3; ch++)
            A[3 * x + ch] = job->background[ch];
        B[x] = 0.0;
    }
    int drawn = 0; /* whether the moved stroke is drawn yet */
    for (long j = 0; j < count; j++) {
        long k = overlap[j];
        if (k == job->stroke)
            continue;
        if (!drawn && (place < job->stroke ? k >= place : k > place)) {
            composite_stroke(job, job->stroke, moved, moved_alpha, y, x0, x1, A, B);
            drawn = 1;
        }
        composite_stroke(job, k, moved, moved_alpha, y, x0, x1, A, B);
    }
    if (!drawn)
        composite_stroke(job, job->stroke, moved, moved_alpha, y, x0, x1, A, B);
}

/* The union of the spans of two covers on row y, merged, into lo/hi; returns the count. */
static int row_union(const covered *a, const covered *b, long y, long *lo, long *hi)
{
    int n = 0;
    const covered *both[2] = {a, b};
    for (int i = 0; i < 2; i++)
        if (y >= both[i]->y0 && y < both[i]->y1)
            for (long s = both[i]->row[y - both[i]->y0]; s < both[i]->row[y - both[i]->y0 + 1]; s++) {
                int j = n++;
                lo[j] = both[i]->spans[s].x0, hi[j] = both[i]->spans[s].x1;
                for (; j > 0 && lo[j - 1] > lo[j]; j--) {
                    long t0 = lo[j], t1 = hi[j];
                    lo[j] = lo[j - 1], hi[j] = hi[j - 1], lo[j - 1] = t0, hi[j - 1] = t1;
                }
            }
    int m = 0;
    for (int k = 0; k < n; k++)
        if (m && lo[k] <= hi[m - 1])
            hi[m - 1] = hi[k] > hi[m - 1] ? hi[k] : hi[m - 1];
        else
            lo[m] = lo[k], hi[m] = hi[k], m++;
    return m;
}

/* Proposal j judged (colour and change of squared error into job->colour[j], job->delta[j]); with `write`,
 * the current image takes the recomposited pixels with colour `paint` instead. */
static void judge(relax_job *job, long j, int write, const double *paint)
{
    const model_t *m = job->m;
    const covered *old = &job->covers[job->stroke], *now = &job->trial_cover[j];
    double *A = job->a_buf + j * 3 * m->f.w, *B = job->b_buf + j * m->f.w;
    long *overlap = job->overlap + j * job->n, count = 0;
    int y0 = old->n && (!now->n || old->y0 < now->y0) ? old->y0 : now->y0;
    int y1 = old->y1 > now->y1 ? old->y1 : now->y1, x0 = old->x0 < now->x0 ? old->x0 : now->x0;
    int x1 = old->x1 > now->x1 ? old->x1 : now->x1;
    for (long k = 0; k < job->n; k++) {
        const covered *c = &job->covers[k];
        if (k == job->stroke || (c->n && c->y0 < y1 && c->y1 > y0 && c->x0 < x1 && c->x1 > x0))
            overlap[count++] = k;
    }
    double e2[3] = {0}, be[3] = {0}, bb = 0.0, before = 0.0;
    long lo[2 * SPANS_PER_ROW], hi[2 * SPANS_PER_ROW];
    for (long y = y0; y < y1; y++) {
        int runs = row_union(old, now, y, lo, hi);
        for (int r = 0; r < runs; r++) {
            long place = job->place[j] >= 0 ? job->place[j] : job->stroke;
            composite_row(job, overlap, count, now, job->trial[j].alpha, place, y, lo[r], hi[r], A, B);
            const float *t = m->target + (y * m->f.w) * 3;
            float *cur = m->current + (y * m->f.w) * 3;
            for (long x = lo[r]; x < hi[r]; x++) {
                for (int ch = 0; ch < 3; ch++) {
                    double e = t[3 * x + ch] - A[3 * x + ch], was = t[3 * x + ch] - cur[3 * x + ch];
                    e2[ch] += e * e, be[ch] += B[x] * e, before += was * was;
                    if (write)
                        cur[3 * x + ch] = (float)(A[3 * x + ch] + B[x] * paint[ch]);
                }
                bb += B[x] * B[x];
            }
        }
    }
    double after = 0.0;
    for (int ch = 0; ch < 3; ch++) {
        double c = bb > 0 ? be[ch] / bb : job->rows[job->stroke * SHAPE_ROW + 10 + ch];
        c = c < 0 ? 0 : c > 1 ? 1 : c;
        job->colour[j][ch] = c;
        after += e2[ch] - 2 * c * be[ch] + c * c * bb;
    }
    job->delta[j] = after - before;
}

static void row_to_shape(const double *row, shape_t *s)
{
    s->kind = (int)row[0], s->alpha = row[9];
    for (int k = 0; k < SHAPE_GEOMETRY; k++)
        s->p[k] = row[1 + k];
}

/* The proposals of a round move the stroke by steps of different sizes (times the round's step): fine moves
 * polish a stroke in place, coarse ones carry it to where it is needed more. */
static const double STEP_SCALE[4] = {0.5, 1.0, 2.0, 0.25};
/* The share of rounds whose last proposal moves the stroke in the painting's order instead (by up to
 * REORDER_REACH places): what lies over a stroke decides what it can do, and the order is fixed by growth. */
#define REORDER_SHARE 0.5
#define REORDER_REACH 40.0

static void propose(void *ctx, long j)
{
    relax_job *job = ctx;
    rng_t r;
    rng_seed(&r, job->seed, 0x5245ULL + job->round, (uint64_t)j);
    row_to_shape(job->rows + job->stroke * SHAPE_ROW, &job->trial[j]);
    if (job->place[j] < 0)
        shape_mutate(&job->trial[j], &r, &job->m->f, job->step * STEP_SCALE[j % 4], job->alpha_free);
    span_t *scratch = job->scratch + j * SPANS_PER_ROW * ((long)job->m->f.h + 1);
    if (!cover(&job->trial[j], &job->m->f, &job->trial_cover[j], scratch)) {
        job->failed[j] = 1, job->delta[j] = INFINITY;
        return;
    }
    judge(job, j, 0, NULL);
}

/* Stroke `from` moved to index `to` of the painting's order, the strokes between shifted by one. */
static void move_in_order(relax_job *job, long from, long to)
{
    double row[SHAPE_ROW];
    covered c = job->covers[from];
    memcpy(row, job->rows + from * SHAPE_ROW, sizeof row);
    long step = to > from ? 1 : -1;
    for (long k = from; k != to; k += step) {
        memcpy(job->rows + k * SHAPE_ROW, job->rows + (k + step) * SHAPE_ROW, sizeof row);
        job->covers[k] = job->covers[k + step];
    }
    memcpy(job->rows + to * SHAPE_ROW, row, sizeof row);
    job->covers[to] = c;
}

/* Whether a change that raises the squared error by `delta` is kept anyway (annealing: with probability
 * exp(-delta / temperature), so that the search can leave a minimum of single-stroke moves). */
static int accept_worse(const relax_job *job, double delta)
{
    if (!(job->temperature > 0.0) || !isfinite(delta))
        return 0;
    rng_t r;
    rng_seed(&r, job->seed, 0x414EULL, job->round);
    return rng_uniform(&r) < exp(-delta / job->temperature);
}

/* One round: stroke `stroke` tried `proposals` ways, the best kept if it lowers the error; 1 if kept. */
static int round_of(relax_job *job, int threads)
{
    run_parallel(job->proposals, threads, propose, job);
    long best = 0;
    for (long j = 1; j < job->proposals; j++)
        if (job->delta[j] < job->delta[best])
            best = j;
    if (!(job->delta[best] < -1e-12) && !accept_worse(job, job->delta[best]))
        return 0;
    double paint[3] = {job->colour[best][0], job->colour[best][1], job->colour[best][2]};
    judge(job, best, 1, paint);
    double *row = job->rows + job->stroke * SHAPE_ROW;
    shape_t *s = &job->trial[best];
    row[9] = s->alpha;
    for (int k = 0; k < SHAPE_GEOMETRY; k++)
        row[1 + k] = s->p[k];
    for (int ch = 0; ch < 3; ch++)
        row[10 + ch] = paint[ch];
    covered swap = job->covers[job->stroke];
    job->covers[job->stroke] = job->trial_cover[best], job->trial_cover[best] = swap;
    if (job->place[best] >= 0)
        move_in_order(job, job->stroke, job->place[best]);
    return 1;
}

static void free_job(relax_job *job)
{
    for (long k = 0; job->covers && k < job->n; k++)
        free(job->covers[k].spans), free(job->covers[k].row);
    for (long j = 0; job->trial_cover && j < job->proposals; j++)
        free(job->trial_cover[j].spans), free(job->trial_cover[j].row);
    free(job->covers), free(job->trial_cover), free(job->trial), free(job->delta), free(job->colour);
    free(job->a_buf), free(job->b_buf), free(job->overlap), free(job->scratch), free(job->failed), free(job->place);
}

/* `rounds` rounds of relaxation of the n strokes of `rows` (changed in place, as is the current image, which
 * must be their composite over `background`); returns the rounds that kept a change, or -1 out of memory. */
long relax_rounds(model_t *m, const double *background, double *rows, long n, long rounds, long proposals,
                  double step, int alpha_free, uint64_t seed, uint64_t round0, int threads, double temperature,
                  int reorder)
{
    long w = m->f.w, room = SPANS_PER_ROW * ((long)m->f.h + 1), kept = 0;
    relax_job job = {m, background, rows, NULL, n, 0, proposals, alpha_free, step, temperature, seed, round0};
    job.covers = calloc(n, sizeof *job.covers);
    job.trial_cover = calloc(proposals, sizeof *job.trial_cover);
    job.trial = calloc(proposals, sizeof *job.trial);
    job.delta = calloc(proposals, sizeof *job.delta);
    job.colour = calloc(proposals, sizeof *job.colour);
    job.a_buf = malloc(sizeof(double) * 3 * w * proposals);
    job.b_buf = malloc(sizeof(double) * w * proposals);
    job.overlap = malloc(sizeof(long) * (n ? n : 1) * proposals);
    job.scratch = malloc(sizeof(span_t) * room * proposals);
    job.failed = calloc(proposals, sizeof *job.failed);
    job.place = malloc(sizeof(long) * proposals);
    int ok = job.covers && job.trial_cover && job.trial && job.delta && job.colour && job.a_buf && job.b_buf
          && job.overlap && job.scratch && job.failed && job.place;
    for (long k = 0; ok && k < n; k++) {
        shape_t s;
        row_to_shape(rows + k * SHAPE_ROW, &s);
        ok = cover(&s, &m->f, &job.covers[k], job.scratch);
    }
    for (long r = 0; ok && n && r < rounds; r++) {
        rng_t pick;
        job.round = round0 + (uint64_t)r;
        rng_seed(&pick, seed, 0x5354ULL, job.round);
        job.stroke = (long)(rng_uniform(&pick) * n);
        for (long j = 0; j < proposals; j++)
            job.place[j] = -1;
        if (reorder && n > 1 && proposals > 1 && rng_uniform(&pick) < REORDER_SHARE) { /* the last one reorders */
            long to = job.stroke + (long)((rng_uniform(&pick) * 2.0 - 1.0) * REORDER_REACH);
            to = to < 0 ? 0 : to > n - 1 ? n - 1 : to;
            job.place[proposals - 1] = to != job.stroke ? to : -1;
        }
        kept += round_of(&job, threads);
        for (long j = 0; j < proposals; j++)
            ok = ok && !job.failed[j];
    }
    prefix_rows(m, 0, m->f.h);
    free_job(&job);
    return ok ? kept : -1;
}

/* The current image painted anew: the background, then each of the n strokes of rows. */
int relax_paint(model_t *m, const double *background, const double *rows, long n)
{
    span_t *spans = malloc(sizeof(span_t) * SPANS_PER_ROW * ((long)m->f.h + 1));
    if (!spans)
        return 0;
    for (long p = 0; p < (long)m->f.w * m->f.h; p++)
        for (int ch = 0; ch < 3; ch++)
            m->current[3 * p + ch] = (float)background[ch];
    model_t quiet = *m; /* no prefix sums stroke by stroke: once at the end */
    quiet.prefix = NULL;
    for (long k = 0; k < n; k++) {
        shape_t s;
        row_to_shape(rows + k * SHAPE_ROW, &s);
        shape_draw(&quiet, &s, spans, shape_spans(&s, &m->f, spans), rows + k * SHAPE_ROW + 10);
    }
    prefix_rows(m, 0, m->f.h);
    free(spans);
    return 1;
}
