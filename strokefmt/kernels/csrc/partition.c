/* Partition brushes (cone, legacy, curved): every pixel to the stroke of least
 * distance, as strokefmt/render/partition.py describes (Haeberli's z-buffered
 * cones; Kasao & Miyata Equations 4 and 5-9). */
#include <math.h>
#include <stdlib.h>

#include "kernels.h"

/* Squared distance of a pixel offset (dx, dy) to stroke q: the same order as the distance. */
static inline double distance2(const double *q, double dx, double dy)
{
    double along = dx * q[Q_UX] + dy * q[Q_UY], across = dx * q[Q_UY] - dy * q[Q_UX];
    double inv_a = 1.0 / q[Q_A], inv_b = 1.0 / q[Q_B];
    switch ((int)q[Q_KIND]) {
    case K_CONE:
        return (dx * dx + dy * dy) * inv_a * inv_a;
    case K_LEGACY: { /* the angle to the axis as the pseudo-angle |y| / (|x| + |y|) */
        double ratio = q[Q_B] * inv_a, aa = fabs(along), cc = fabs(across);
        double wgt = (ratio + (1.0 - ratio) * cc / (aa + cc + 1e-12)) * inv_b;
        return (dx * dx + dy * dy) * wgt * wgt;
    }
    default: {
        double bent = across - q[Q_CURV] * along * along;
        return (along * inv_a) * (along * inv_a) + (bent * inv_b) * (bent * inv_b);
    }
    }
}

/* Where stroke q's squared distance can be at most depth2: L >= r / a for the cone and the legacy brush
 * (r / b when b > a), and for the curved brush |along| <= depth a with the bent across within depth b. */
static reach partition_reach(const double *q, double depth2)
{
    double depth = sqrt(depth2), a = q[Q_A], b = q[Q_B];
    int kind = (int)q[Q_KIND];
    if (kind == K_CONE)
        return (reach){.r = depth * a + 1e-9};
    if (kind == K_LEGACY)
        return (reach){.r = depth * (a > b ? a : b) + 1e-9};
    double lift = q[Q_CURV] * (depth * a) * (depth * a);
    return (reach){.r = 0.0, .al0 = -depth * a - 1e-9, .al1 = depth * a + 1e-9,
                   .ac0 = (lift < 0 ? lift : 0) - depth * b - 1e-9, .ac1 = (lift > 0 ? lift : 0) + depth * b + 1e-9};
}

/* One row's pixels [x0, x1) against stroke q: the kind chosen once, along and across stepped by ux and uy. */
static void partition_row(const partition_job *job, const double *q, int32_t idx, long base, long x0, long x1,
                          double dy)
{
    double ux = q[Q_UX], uy = q[Q_UY], dx0 = x0 + 0.5 - q[Q_OX];
    double along0 = dx0 * ux + dy * uy, across0 = dx0 * uy - dy * ux;
    double inv_a = 1.0 / q[Q_A], inv_b = 1.0 / q[Q_B], ratio = q[Q_B] * inv_a, curv = q[Q_CURV];
    int kind = (int)q[Q_KIND];
    for (long px = x0; px < x1; px++) {
        if (job->fixed[base + px])
            continue;
        long i = px - x0;
        double along = along0 + i * ux, across = across0 + i * uy, dist;
        if (kind == K_CURVED) {
            double bent = across - curv * along * along;
            dist = (along * inv_a) * (along * inv_a) + (bent * inv_b) * (bent * inv_b);
        } else {
            double dx = dx0 + i, r2 = dx * dx + dy * dy;
            if (kind == K_CONE) {
                dist = r2 * inv_a * inv_a;
            } else { /* legacy: the angle to the axis as the pseudo-angle |y| / (|x| + |y|) */
                double aa = fabs(along), cc = fabs(across);
                double wgt = (ratio + (1.0 - ratio) * cc / (aa + cc + 1e-12)) * inv_b;
                dist = r2 * wgt * wgt;
            }
        }
        if (dist > job->max_distance2)
            continue;
        double z = job->zbuf[base + px];
        if (dist < z || (dist == z && idx < job->owner[base + px])) {
            job->zbuf[base + px] = dist;
            job->owner[base + px] = idx;
        }
    }
}

void partition_band(void *arg, long band)
{
    const partition_job *job = arg;
    long by0 = band * PARTITION_BAND_ROWS;
    long by1 = by0 + PARTITION_BAND_ROWS < job->h ? by0 + PARTITION_BAND_ROWS : job->h;

    for (long m = job->bins.start[band]; m < job->bins.start[band + 1]; m++) {
        const double *q = job->q + job->bins.items[m] * Q_COUNT;
        long y0 = (long)q[Q_Y0] > by0 ? (long)q[Q_Y0] : by0, y1 = (long)q[Q_Y1] < by1 ? (long)q[Q_Y1] : by1;
        long x0 = (long)q[Q_X0] > 0 ? (long)q[Q_X0] : 0, x1 = (long)q[Q_X1] < job->w ? (long)q[Q_X1] : job->w;
        int32_t idx = (int32_t)q[Q_ORDER];
        reach r = partition_reach(q, job->max_distance2);
        for (long py = y0; py < y1; py++) {
            double dy = py + 0.5 - q[Q_OY];
            long base = py * job->w, sx0 = x0, sx1 = x1;
            row_span(&r, q[Q_OX], q[Q_UX], q[Q_UY], dy, &sx0, &sx1);
            partition_row(job, q, idx, base, sx0, sx1, dy);
        }
    }
}

/* Keep the k nearest centres seen so far, ordered by (distance, index). */
static void keep_nearest(double *near_d, long *near_j, int k, int *count, double d, long j)
{
    int pos;
    if (*count < k)
        pos = (*count)++;
    else if (d < near_d[k - 1] || (d == near_d[k - 1] && j < near_j[k - 1]))
        pos = k - 1;
    else
        return;
    while (pos > 0 && (near_d[pos - 1] > d || (near_d[pos - 1] == d && near_j[pos - 1] > j))) {
        near_d[pos] = near_d[pos - 1];
        near_j[pos] = near_j[pos - 1];
        pos--;
    }
    near_d[pos] = d;
    near_j[pos] = j;
}

/* The eight strokes whose centres are nearest (x, y), ring by ring of grid cells. */
static int nearest_centres(const nearest_job *job, double x, double y, double *near_d, long *near_j)
{
    const int k = 8;
    long cx = clamp_long(floor(x / job->cell), 0, job->ncx - 1), cy = clamp_long(floor(y / job->cell), 0, job->ncy - 1);
    int count = 0;
    for (long ring = 0;; ring++) {
        for (long yy = cy - ring; yy <= cy + ring; yy++)
            for (long xx = cx - ring; xx <= cx + ring; xx++) {
                long ry = labs(yy - cy), rx = labs(xx - cx);
                if ((ry > rx ? ry : rx) != ring || yy < 0 || xx < 0 || yy >= job->ncy || xx >= job->ncx)
                    continue;
                long c = yy * job->ncx + xx;
                for (long m = job->starts[c]; m < job->starts[c + 1]; m++) {
                    long j = job->order[m];
                    const double *q = job->q + j * Q_COUNT;
                    double d = (x - q[Q_OX]) * (x - q[Q_OX]) + (y - q[Q_OY]) * (y - q[Q_OY]);
                    keep_nearest(near_d, near_j, k, &count, d, j);
                }
            }
        double reach = (ring > 1 ? ring - 1 : 0) * job->cell; /* no centre beyond this ring is nearer */
        if ((count == k && reach * reach > near_d[k - 1]) || ring > job->ncx + job->ncy)
            return count;
    }
}

void nearest_chunk(void *arg, long chunk)
{
    const nearest_job *job = arg;
    double near_d[8];
    long near_j[8];
    long end = (chunk + 1) * NEAREST_CHUNK < job->count ? (chunk + 1) * NEAREST_CHUNK : job->count;

    for (long i = chunk * NEAREST_CHUNK; i < end; i++) {
        int count = nearest_centres(job, job->px[i], job->py[i], near_d, near_j);
        double best = 1e300;
        long best_j = -1;
        for (int m = 0; m < count; m++) {
            const double *q = job->q + near_j[m] * Q_COUNT;
            double d = sqrt(distance2(q, job->px[i] - q[Q_OX], job->py[i] - q[Q_OY]));
            if (d < best || (d == best && near_j[m] < best_j)) {
                best = d;
                best_j = near_j[m];
            }
        }
        job->out[i] = (int32_t)best_j;
    }
}

void composite_band(void *arg, long band)
{
    const composite_job *job = arg;
    long y0 = band * PARTITION_BAND_ROWS;
    long y1 = y0 + PARTITION_BAND_ROWS < job->h ? y0 + PARTITION_BAND_ROWS : job->h;

    for (long i = y0 * job->w; i < y1 * job->w; i++) {
        long o = job->owner[i];
        if (o < 0 || o >= job->n)
            continue;
        const float *c = job->colour + 4 * o;
        float *px = job->canvas + 4 * i;
        float a = c[3];
        for (int k = 0; k < 3; k++)
            px[k] = c[k] * a + px[k] * (1 - a);
        px[3] = a + px[3] * (1 - a);
    }
}
