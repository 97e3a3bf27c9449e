/* Felzenszwalb and Huttenlocher's graph segmentation as scikit-image's felzenszwalb runs it (the brush
 * library's marks, strokefmt/methods/guo/brushes.py): the pixels' 8-connected edges weighted by the colour
 * distance of the smoothed image, taken in the caller's order (numpy's argsort of the weights, whose ties
 * the result depends on); two components merge when the edge is lighter than each one's inner cost plus
 * scale / size (in float32, as scikit-image declares it), then components under min_size merge along the
 * remaining edges in the same order.  The union-find keeps the smallest pixel index as each tree's root, so
 * the halving of paths, which scikit-image does not do, changes no root and no decision. */
#include <math.h>
#include <stdlib.h>

#include "imaging.h"

/* The edges in scikit-image's order: right (h x w-1), down (h-1 x w), down-right and up-right (h-1 x w-1). */
static void edge_ends(long e, long h, long w, long *a, long *b)
{
    long right = h * (w - 1), down = (h - 1) * w, diagonal = (h - 1) * (w - 1);
    if (e < right) {
        long y = e / (w - 1), x = e % (w - 1);
        *a = y * w + x + 1, *b = y * w + x;
    } else if ((e -= right) < down) {
        *a = e + w, *b = e;
    } else if ((e -= down) < diagonal) {
        long y = e / (w - 1), x = e % (w - 1);
        *a = (y + 1) * w + x + 1, *b = y * w + x;
    } else {
        e -= diagonal;
        long y = e / (w - 1), x = e % (w - 1);
        *a = y * w + x + 1, *b = (y + 1) * w + x;
    }
}

long felzenszwalb_edge_count(long h, long w)
{
    return h * (w - 1) + (h - 1) * w + 2 * (h - 1) * (w - 1);
}

void felzenszwalb_costs(const double *image, long h, long w, long channels, double *costs)
{
    long n = felzenszwalb_edge_count(h, w);
    for (long e = 0; e < n; e++) {
        long a, b;
        edge_ends(e, h, w, &a, &b);
        double sum = 0.0; /* numpy's sum of the channels' squares, from 0.0 */
        for (long c = 0; c < channels; c++) {
            double d = image[a * channels + c] - image[b * channels + c];
            sum += d * d;
        }
        costs[e] = sqrt(sum);
    }
}

/* The root of n's tree, halving the path on the way (the root is the same: the tree's smallest pixel) */
static int32_t find_root(int32_t *forest, int32_t n)
{
    while (forest[n] < n) {
        forest[n] = forest[forest[n]];
        n = forest[n];
    }
    return n;
}

static void set_root(int32_t *forest, int32_t n, int32_t root)
{
    while (forest[n] < n) {
        int32_t next = forest[n];
        forest[n] = root;
        n = next;
    }
    forest[n] = root;
}

static int32_t join(int32_t *forest, int32_t n, int32_t m)
{
    int32_t root = find_root(forest, n), root_m = find_root(forest, m);
    root = root < root_m ? root : root_m;
    set_root(forest, n, root);
    set_root(forest, m, root);
    return root;
}

int felzenszwalb_labels(const double *costs, const int64_t *order, long h, long w, double scale, long min_size,
                        int64_t *labels)
{
    long pixels = h * w, n = felzenszwalb_edge_count(h, w);
    int32_t *forest = malloc(sizeof(int32_t) * (size_t)pixels), *size = malloc(sizeof(int32_t) * (size_t)pixels);
    int32_t *ends = malloc(sizeof(int32_t) * 2 * (size_t)(n > 0 ? n : 1)); /* the edges' pixels, lightest first */
    double *inner = calloc((size_t)pixels, sizeof(double)), *weight = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1));
    int ok = forest && size && ends && inner && weight;
    for (long i = 0; ok && i < pixels; i++)
        forest[i] = (int32_t)i, size[i] = 1;
    for (long k = 0; ok && k < n; k++) {
        long a, b;
        edge_ends(order[k], h, w, &a, &b);
        ends[2 * k] = (int32_t)a, ends[2 * k + 1] = (int32_t)b, weight[k] = costs[order[k]];
    }
    for (long k = 0; ok && k < n; k++) {
        int32_t s0 = find_root(forest, ends[2 * k]), s1 = find_root(forest, ends[2 * k + 1]);
        if (s0 == s1)
            continue;
        float cost0 = (float)(inner[s0] + scale / (double)size[s0]);
        float cost1 = (float)(inner[s1] + scale / (double)size[s1]);
        if (weight[k] < (double)(cost1 < cost0 ? cost1 : cost0)) {
            int32_t root = join(forest, s0, s1);
            size[root] = size[s0] + size[s1];
            inner[root] = weight[k];
        }
    }
    for (long k = 0; ok && k < n; k++) { /* components under min_size join a neighbour */
        int32_t s0 = find_root(forest, ends[2 * k]), s1 = find_root(forest, ends[2 * k + 1]);
        if (s0 != s1 && (size[s0] < min_size || size[s1] < min_size)) {
            int32_t root = join(forest, s0, s1);
            size[root] = size[s0] + size[s1];
        }
    }
    /* each component's label the rank of its root (its smallest pixel), as numpy.unique's inverse */
    long next = 0;
    for (long i = 0; ok && i < pixels; i++) {
        int32_t root = find_root(forest, (int32_t)i);
        labels[i] = root == i ? next++ : labels[root];
    }
    free(forest);
    free(size);
    free(ends);
    free(inner);
    free(weight);
    return ok;
}
