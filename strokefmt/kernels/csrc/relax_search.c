/* strokes-relax's growth, primitive's search in compiled code: for a new shape, `climbs` independent hill
 * climbs (one per stream, on every core), each from the best of `candidates` random shapes, mutated until
 * `age` mutations in a row fail.  A shape is scored over its own spans only, with its best colour in closed
 * form, and both come from per-row prefix sums of T, C, CT and CC: a candidate costs a few operations a row,
 * not a few a pixel. */
#include <math.h>
#include <stdlib.h>

#include "relax.h"

#define AT(m, y, x) ((m)->prefix + ((long)(y) * ((m)->f.w + 1) + (x)) * PREFIX_TERMS)

void prefix_rows(model_t *m, long y0, long y1)
{
    long w = m->f.w;
    for (long y = y0; y < y1; y++) {
        double acc[PREFIX_TERMS] = {0};
        double *out = AT(m, y, 0);
        const float *t = m->target + y * w * 3, *c = m->current + y * w * 3;
        for (int q = 0; q < PREFIX_TERMS; q++)
            out[q] = 0.0;
        for (long x = 0; x < w; x++) {
            out += PREFIX_TERMS;
            for (int k = 0; k < 3; k++) {
                double tv = t[3 * x + k], cv = c[3 * x + k];
                acc[k] += tv, acc[3 + k] += cv, acc[6 + k] += cv * tv, acc[9 + k] += cv * cv;
            }
            for (int q = 0; q < PREFIX_TERMS; q++)
                out[q] = acc[q];
        }
    }
}

/* With d = colour - C and e = T - C over the n pixels a shape covers, painting it at alpha a changes the
 * squared error by sum((e - a d)^2 - e^2) = -2a sum(d e) + a^2 sum(d^2), which the sums give in closed form;
 * the colour that minimises it is the mean of (T - (1 - a) C) / a, clipped to [0, 1] (primitive, Geometrize). */
double shape_gain(const model_t *m, const shape_t *s, const span_t *spans, long n, double colour[3])
{
    double sum[PREFIX_TERMS] = {0}, count = 0.0, a = s->alpha, delta = 0.0;
    for (long k = 0; k < n; k++) {
        const double *p0 = AT(m, spans[k].y, spans[k].x0), *p1 = AT(m, spans[k].y, spans[k].x1);
        for (int q = 0; q < PREFIX_TERMS; q++)
            sum[q] += p1[q] - p0[q];
        count += spans[k].x1 - spans[k].x0;
    }
    for (int c = 0; c < 3; c++) {
        if (count == 0) {
            colour[c] = 0.0;
            continue;
        }
        double st = sum[c], sc = sum[3 + c], sct = sum[6 + c], scc = sum[9 + c];
        double v = (st - (1 - a) * sc) / (a * count);
        v = v < 0 ? 0 : v > 1 ? 1 : v;
        colour[c] = v;
        double de = v * st - v * sc - sct + scc, dd = v * v * count - 2 * v * sc + scc;
        delta += -2 * a * de + a * a * dd;
    }
    return delta;
}

void shape_draw(model_t *m, const shape_t *s, const span_t *spans, long n, const double colour[3])
{
    float a = (float)s->alpha, keep = 1.0f - a, paint[3] = {(float)colour[0] * a, (float)colour[1] * a,
                                                           (float)colour[2] * a};
    for (long k = 0; k < n; k++) {
        float *px = m->current + ((long)spans[k].y * m->f.w + spans[k].x0) * 3;
        for (long x = spans[k].x0; x < spans[k].x1; x++, px += 3)
            for (int c = 0; c < 3; c++)
                px[c] = px[c] * keep + paint[c];
    }
    if (n && m->prefix)
        prefix_rows(m, spans[0].y, spans[n - 1].y + 1);
}

typedef struct {
    const model_t *m;
    const int *kinds;
    int nkinds, alpha_free;
    double alpha;
    long candidates, age;
    uint64_t seed, index;
    span_t **scratch;   /* one buffer a climb */
    shape_t *best;      /* one a climb */
    double *delta;
    double (*colour)[3];
} grow_job;

static void climb(void *ctx, long c)
{
    grow_job *job = ctx;
    const model_t *m = job->m;
    span_t *spans = job->scratch[c];
    rng_t r;
    rng_seed(&r, job->seed, job->index, (uint64_t)c);
    shape_t best, trial;
    double best_delta = INFINITY, colour[3], best_colour[3] = {0};
    for (long i = 0; i < job->candidates; i++) {
        int kind = job->kinds[(int)(rng_uniform(&r) * job->nkinds)];
        shape_random(&trial, kind, &r, &m->f, job->alpha);
        double d = shape_gain(m, &trial, spans, shape_spans(&trial, &m->f, spans), colour);
        if (d < best_delta)
            best = trial, best_delta = d, best_colour[0] = colour[0], best_colour[1] = colour[1],
            best_colour[2] = colour[2];
    }
    for (long failed = 0; failed < job->age;) {
        trial = best;
        shape_mutate(&trial, &r, &m->f, 1.0, job->alpha_free);
        double d = shape_gain(m, &trial, spans, shape_spans(&trial, &m->f, spans), colour);
        if (d < best_delta) {
            best = trial, best_delta = d, failed = 0;
            for (int k = 0; k < 3; k++)
                best_colour[k] = colour[k];
        } else {
            failed++;
        }
    }
    job->best[c] = best, job->delta[c] = best_delta;
    for (int k = 0; k < 3; k++)
        job->colour[c][k] = best_colour[k];
}

/* Grow one shape (the best of `climbs` climbs, the first on a tie), draw it, and write its row to out. */
int relax_grow(model_t *m, const int *kinds, int nkinds, double alpha, long candidates, long climbs, long age,
               uint64_t seed, uint64_t index, int threads, double *out, double *delta)
{
    grow_job job = {m, kinds, nkinds, alpha <= 0, alpha, candidates < 1 ? 1 : candidates, age, seed, index};
    job.scratch = calloc(climbs, sizeof *job.scratch);
    job.best = calloc(climbs, sizeof *job.best);
    job.delta = calloc(climbs, sizeof *job.delta);
    job.colour = calloc(climbs, sizeof *job.colour);
    int ok = job.scratch && job.best && job.delta && job.colour;
    for (long c = 0; ok && c < climbs; c++)
        ok = (job.scratch[c] = malloc(sizeof(span_t) * SPANS_PER_ROW * (m->f.h + 1))) != NULL;
    if (ok) {
        run_parallel(climbs, threads, climb, &job);
        long pick = 0;
        for (long c = 1; c < climbs; c++)
            if (job.delta[c] < job.delta[pick])
                pick = c;
        shape_t *s = &job.best[pick];
        shape_draw(m, s, job.scratch[0], shape_spans(s, &m->f, job.scratch[0]), job.colour[pick]);
        out[0] = s->kind, out[9] = s->alpha, *delta = job.delta[pick];
        for (int k = 0; k < SHAPE_GEOMETRY; k++)
            out[1 + k] = s->p[k];
        for (int k = 0; k < 3; k++)
            out[10 + k] = job.colour[pick][k];
    }
    for (long c = 0; job.scratch && c < climbs; c++)
        free(job.scratch[c]);
    free(job.scratch), free(job.best), free(job.delta), free(job.colour);
    return ok;
}
