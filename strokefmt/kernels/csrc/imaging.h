/* The compiled kernels of the photo analysis (strokefmt/imaging): CIE L*a*b* of an image, SLIC superpixels and
 * the moments of a label image.  Plain C over flat arrays, no Python; imaging_module.c binds them. */
#ifndef STROKEFMT_IMAGING_H
#define STROKEFMT_IMAGING_H

#include <stdint.h>

/* Index i of a line of n extended as scipy.ndimage extends it: "mirror" (d c b | a b c d | c b a) when mirror,
 * else "reflect" (d c b a | a b c d | d c b a); any i, the extension repeated as scipy repeats it. */
static inline long extended_index(long i, long n, int mirror)
{
    if (n == 1)
        return 0;
    long period = mirror ? 2 * n - 2 : 2 * n, m = i % period;
    if (m < 0)
        m += period;
    return m < n ? m : period - (mirror ? 0 : 1) - m;
}

/* sRGB (n x 3, float32 or float64) to L*a*b* (D65, 2 degrees) in the same type, on `threads` threads. */
void lab_image(const void *rgb, void *lab, long n, int is_double, int threads);

/* SLIC's pre-blur: lab (h x w x 3) blurred by the symmetric kernel weights[0 .. radius] (the centre's first)
 * as scipy.ndimage blurs scikit-image's (1, h, w, 3) image, times scale, into planes (3 x h x w). */
void blur_planes(const double *lab, double *planes, long h, long w, const double *weights, long radius,
                 double scale, int threads);

/* A float32 plane (h x w) blurred as scipy.ndimage.gaussian_filter blurs it (gauss32.c): the symmetric kernels
 * wy[0 .. ry] along the columns and wx[0 .. rx] along the rows (a radius of 0: no pass), mode mirror (1) or
 * reflect (0); in and out must not overlap.  rows (h flags), when not NULL, names the rows to blur; the others
 * are set to 0. */
void gaussian_plane(const float *in, float *out, long h, long w, const double *wy, long ry, const double *wx,
                    long rx, int mirror, const uint8_t *rows, int threads);

/* Mean shift (meanshift.c): each of the nseeds seeds (d doubles) moved over the n points (n x d) with a flat
 * kernel of the bandwidth, its mode into modes and the count of points around it into counts. */
void mean_shift_seeds(const double *points, long n, long d, const double *seeds, long nseeds, double bandwidth,
                      long max_iterations, double *modes, int64_t *counts, int threads);
/* Each pixel of lab (h x w x 3 float32) to its nearest of the m centres (m x 5 float32, |c|^2 in c2) in the
 * features (L*a*b* / colour, (x, y) + 0.5 times scale / hs), into out (h x w). */
void nearest_modes(const float *lab, long h, long w, const float *centres, const float *c2, long m, float colour,
                   double scale, double hs, int32_t *out, int threads);

/* Bilinear samples (bilinear.c) of an image (h x w x channels, float32 or float64) at the n array coordinates
 * (column xs, row ys: pixel centres at integers), as scipy's map_coordinates(order=1, mode="nearest"), into out
 * (n x channels) of the image's type. */
void bilinear_samples(const void *image, long h, long w, long channels, int is_double, const double *xs,
                      const double *ys, long n, void *out, int threads);
/* Lay a (gh, gw, 4) float ground image, sampled at rows ys x columns xs, over a (rows, cols, 4) canvas (bilinear.c);
 * 0 when out of memory. */
int ground_over(const float *image, long gh, long gw, const double *ys, const double *xs, float *canvas, long rows,
                long cols, int threads);

/* The box mean of size x size of a float32 plane (h x w) as scipy.ndimage.uniform_filter(mode="mirror") takes
 * it (box.c), into out; 0 when out of memory. */
int box_plane(const float *in, float *out, long h, long w, long size, int threads);
/* The same of a float64 plane, mode mirror (1) or reflect (0). */
int box_plane64(const double *in, double *out, long h, long w, long size, int mirror, int threads);

/* One warp of iterative Lucas-Kanade (ilk.c) of reference and moving (h x w, both at least 2), the flow
 * (2 x h x w: rows, then columns) updated in place, the window 2 radius + 1 wide; 0 when out of memory. */
int ilk_warp(const float *reference, const float *moving, float *flow, long h, long w, long radius, int threads);

/* Guo's grounding (quilt.c): the blocks at origins (nblocks x 2: y, x) of out (oh x ow x 3, zero), each the best
 * of its candidates (draws: nblocks x 2 x candidates, rows then columns in detail, sh x sw x 3); 0 when out of
 * memory.  The caller checks that every block lies inside detail and out. */
int quilt_blocks(const double *detail, long sh, long sw, const int64_t *origins, long nblocks,
                 const int64_t *draws, long candidates, double *out, long oh, long ow, long block, long overlap);
/* Guo's compass operator on the rows x cols cells of `cell` pixels from (x0, y0) of a label image (H x W,
 * labels 0 .. bins-1), into angles and responses (rows x cols); 0 when out of memory. */
int compass_grid(const int32_t *labels, long H, long W, long x0, long y0, long cell, long rows, long cols,
                 long stride, double radius, const double *ct, const double *st, long orientations, long bins,
                 double *angles, double *responses, int threads);

/* Felzenszwalb's segmentation as scikit-image runs it (felzenszwalb.c): the edge count of an h x w image, the
 * edges' weights of the smoothed image (h x w x channels), and the labels (h x w, 0 ..) from the weights taken
 * in ``order`` (numpy's argsort of them); 0 when out of memory. */
long felzenszwalb_edge_count(long h, long w);
void felzenszwalb_costs(const double *image, long h, long w, long channels, double *costs);
int felzenszwalb_labels(const double *costs, const int64_t *order, long h, long w, double scale, long min_size,
                        int64_t *labels);

/* For each label 0 .. n-1 of an image (h x w) that is small, the neighbour it shares the longest border with
 * (pieces.c), non-small neighbours first and the lowest label among equals, into target; -1 for the others and
 * for a small piece with no neighbour; 0 when out of memory.  Labels must lie in 0 .. n-1. */
int piece_neighbours(const int64_t *labels, long h, long w, long n, const uint8_t *small, int64_t *target);

/* numpy's bit generator interface (numpy/random/bitgen.h), as a Generator's bit_generator.capsule holds it. */
typedef struct {
    void *state;
    uint64_t (*next_uint64)(void *state);
    uint32_t (*next_uint32)(void *state);
    double (*next_double)(void *state);
    uint64_t (*next_raw)(void *state);
} bitgen_t;

/* Guo's direction synthesis (synthesis.c): the n sample cells' vectors (n x 2), their neighbourhoods at the k
 * causal offsets (n x k x 2, NaN outside the sample; offsets k x 2: rows, then columns), the grid to make. */
typedef struct {
    const double *sample, *candidates;
    const int64_t *offsets;
    long n, k, rows, cols;
    double tolerance;
} synthesis_args;

/* The rows x cols grid of vectors into out (rows x cols x 2), drawing from g as numpy's Generator.integers;
 * n at most 2**32; 0 when out of memory. */
int synthesize_directions(const synthesis_args *a, bitgen_t *g, double *out);

/* SLIC's k-means (slic.c): planes are the three colour planes (h x w, already divided by the compactness), seg
 * the n centres (y, x, L, a, b), moved in place; labels (h x w) the nearest centre, -1 for a pixel no window
 * ever reached; distance (h x w) scratch, given by the caller (numpy's allocations use huge pages).  0 when out
 * of memory. */
typedef struct {
    const double *planes;
    double *seg;
    int64_t *labels;
    double *distance;
    long h, w, n, step_y, step_x, iterations;
    double spatial_weight;
} slic_args;

int slic_kmeans(const slic_args *a, int threads);

/* Relabel the connected components of labels (h x w) into out, components under min_size joined to a
 * neighbour, as SLIC's post-processing does; returns the number of labels, or -1 when out of memory. */
long slic_connect(const int64_t *labels, int64_t *out, long h, long w, long min_size, long max_size);

/* Per label (0 .. n-1) of an h x w label image: count, sum of x and sum of y of the pixel centres into
 * sums (n x 3), in raster order. */
void label_sums(const int64_t *labels, long h, long w, long n, double *sums);
/* Per label: the sums of dx^2, dy^2, dx dy about the centres (cx, cy) and of the three colour channels
 * (colour h x w x 3) into out (n x 6). */
void label_spread(const int64_t *labels, long h, long w, long n, const double *cx, const double *cy,
                  const double *colour, double *out);
/* Per label and part (0: t > cut, 1: between, 2: t < -cut, with t = dx u1 + dy u2 along the label's axis):
 * count, sum x, sum y, max t, min t into out (3n x 5). */
void label_parts(const int64_t *labels, long h, long w, long n, const double *cx, const double *cy,
                 const double *u1, const double *u2, const double *cut, double *out);

#endif
