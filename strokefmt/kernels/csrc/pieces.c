/* The neighbour each small piece of a label image joins (strokefmt/methods/guo/segment.py, _absorb_pieces):
 * the one it shares the longest border with (4-connected pixel pairs), a neighbour that is not small itself
 * ahead of any that is, the lowest label among equals.  The border lengths are counted in a hash table of
 * (piece, neighbour) pairs, where numpy sorted every pair of the image. */
#include <stdlib.h>

#include "imaging.h"

typedef struct {
    int64_t *keys; /* piece * n + neighbour, or -1 for an empty slot */
    int64_t *counts;
    size_t mask;
} border_table;

static void count_border(border_table *t, int64_t key)
{
    size_t slot = (size_t)((uint64_t)key * 0x9E3779B97F4A7C15ULL >> 17) & t->mask;
    while (t->keys[slot] != -1 && t->keys[slot] != key)
        slot = (slot + 1) & t->mask;
    t->keys[slot] = key;
    t->counts[slot]++;
}

/* Count each pair (a, b) of different labels side by side where a is small, both ways round. */
static void count_pair(border_table *t, const uint8_t *small, int64_t n, int64_t a, int64_t b)
{
    if (a == b)
        return;
    if (small[a])
        count_border(t, a * n + b);
    if (small[b])
        count_border(t, b * n + a);
}

/* How many (piece, neighbour) borders there can be: the pixel pairs that would be counted. */
static size_t borders_at_most(const int64_t *labels, long h, long w, const uint8_t *small)
{
    size_t count = 0;
    for (long y = 0; y < h; y++)
        for (long x = 0; x < w; x++) {
            const int64_t *at = labels + y * w + x;
            if (x + 1 < w && at[0] != at[1])
                count += (size_t)small[at[0]] + small[at[1]];
            if (y + 1 < h && at[0] != at[w])
                count += (size_t)small[at[0]] + small[at[w]];
        }
    return count;
}

int piece_neighbours(const int64_t *labels, long h, long w, long n, const uint8_t *small, int64_t *target)
{
    size_t slots = 1024, most = borders_at_most(labels, h, w, small);
    while (slots < 2 * most) /* (a table at most half full) */
        slots <<= 1;
    border_table t = {malloc(sizeof(int64_t) * slots), calloc(slots, sizeof(int64_t)), slots - 1};
    int64_t *best = malloc(sizeof(int64_t) * (size_t)(n > 0 ? n : 1));
    if (!t.keys || !t.counts || !best) {
        free(t.keys);
        free(t.counts);
        free(best);
        return 0;
    }
    for (size_t s = 0; s < slots; s++)
        t.keys[s] = -1;
    for (long y = 0; y < h; y++)
        for (long x = 0; x < w; x++) {
            const int64_t *at = labels + y * w + x;
            if (x + 1 < w)
                count_pair(&t, small, n, at[0], at[1]);
            if (y + 1 < h)
                count_pair(&t, small, n, at[0], at[w]);
        }
    for (long i = 0; i < n; i++)
        target[i] = -1, best[i] = -1;
    int64_t pixels = (int64_t)h * w;
    for (size_t s = 0; s < slots; s++) {
        if (t.keys[s] == -1)
            continue;
        int64_t a = t.keys[s] / n, b = t.keys[s] % n;
        int64_t score = t.counts[s] + (small[b] ? 0 : pixels);
        if (score > best[a] || (score == best[a] && b < target[a]))
            best[a] = score, target[a] = b;
    }
    free(t.keys);
    free(t.counts);
    free(best);
    return 1;
}
