/* The paper's grain (render/paper.py, its numpy twin): equal-strength octaves of a value noise fixed to the
 * canvas, from PAPER_COARSE cells across its longer side to 2^(PAPER_OCTAVES-1) times as many, each fading out
 * as its cells come under three pixels, so a print shows the same grain at every size (the finest octaves that
 * show are of one strength) and a small one does not alias: it is the large one's grain, averaged.
 *
 * A row blends each octave's lattice down first, once a cell column (media_noise2's order), then across a
 * pixel at a time: a pixel costs a lerp an octave, not four hashes. */
#include <math.h>
#include <stdlib.h>

#include "kernels.h"
#include "media.h"

/* One octave of `cells` across the side added into sum[] over a row at y (canvas units), its columns at x0 + c. */
static inline __attribute__((always_inline)) void octave_row(uint32_t seed, double cells, double weight, double y,
                                                            double x0, double side, long cols,
                                                            double *restrict column, double *restrict sum)
{
    double gy = y * cells, iy = floor(gy), fy = gy - iy; /* (y: the row's place over the side, as paper.py's) */
    fy = fy * fy * (3.0 - 2.0 * fy);
    double rate = cells / side, first = floor((x0 + 0.5) * rate), last = floor((x0 + (double)cols - 0.5) * rate);
    for (long j = 0; j <= (long)(last - first) + 1; j++) {
        double a = media_cell2(seed, first + (double)j, iy), c = media_cell2(seed, first + (double)j, iy + 1.0);
        column[j] = a + (c - a) * fy;
    }
    for (int k = 0; k < (int)cols; k++) { /* (int counters and indices: the loop vectorizes, its reads as gathers) */
        double gx = (x0 + (double)k + 0.5) * rate, ix = floor(gx), fx = gx - ix;
        fx = fx * fx * (3.0 - 2.0 * fx);
        int j = (int)(ix - first);
        double value = column[j] + (column[j + 1] - column[j]) * fx;
        sum[k] += weight * (2.0 * value - 1.0);
    }
}

__attribute__((target_clones("avx2", "default"))) void paper_band(void *arg, long band)
{
    const paper_job *job = arg;
    long r0 = band * PAPER_BAND_ROWS, r1 = r0 + PAPER_BAND_ROWS < job->rows ? r0 + PAPER_BAND_ROWS : job->rows;
    double side = job->side > 1.0 ? job->side : 1.0;
    double *sum = malloc(sizeof(double) * (size_t)(2 * job->cols + 8));
    if (!sum) /* (no memory: the grain is flat) */
        for (long i = r0 * job->cols; i < r1 * job->cols; i++)
            job->out[i] = 0.5f;
    if (!sum)
        return;
    double *column = sum + job->cols;
    for (long r = r0; r < r1; r++) {
        double y = (job->y0 + (double)r + 0.5) / side, cells = PAPER_COARSE;
        for (long k = 0; k < job->cols; k++)
            sum[k] = 0.0;
        for (int k = 0; k < PAPER_OCTAVES; k++, cells *= 2.0) {
            double weight = medium_step(1.5, 3.0, side / cells);
            if (weight <= 0.0)
                break;
            octave_row(SALT_PAPER + (uint32_t)k, cells, weight, y, job->x0, side, job->cols, column, sum);
        }
        for (long k = 0; k < job->cols; k++)
            job->out[r * job->cols + k] = (float)media_clip01(0.5 + PAPER_SPREAD * sum[k]);
    }
    free(sum);
}
