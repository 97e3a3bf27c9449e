/* sRGB frames to BT.709 limited-range Y'CbCr 4:2:0 (FFmpeg's yuv420p) for the video encoder, in float32 in
 * the order strokefmt/render/video.py's numpy reference computes it: Y' = 0.2126 R + 0.7152 G + 0.0722 B,
 * Cb = (B - Y') / 1.8556, Cr = (R - Y') / 1.5748, chroma the mean of each 2 x 2 block. */
#include <math.h>

#include "kernels.h"

static inline uint8_t clip_level(float v)
{
    v = nearbyintf(v);
    return (uint8_t)(v < 0.0f ? 0.0f : (v > 255.0f ? 255.0f : v));
}

void yuv_levels(yuv_job *job)
{
    for (int level = 0; level < 256; level++)
        job->unit[level] = level / 255.0f; /* the division each sample took, made once */
}

/* (an AVX2 clone where the processor has it: its roundings are single instructions, not calls) */
__attribute__((target_clones("avx2", "default"))) void yuv_band(void *arg, long band)
{
    const yuv_job *job = arg;
    long w = job->w, cw = w / 2;
    uint8_t *cb_plane = job->out + job->h * w, *cr_plane = cb_plane + (job->h / 2) * cw;

    for (long cx = 0; cx < cw; cx++) {
        float cb = 0.0f, cr = 0.0f;
        for (int dy = 0; dy < 2; dy++)
            for (int dx = 0; dx < 2; dx++) {
                long y = 2 * band + dy, x = 2 * cx + dx;
                const uint8_t *px = job->rgb + (y * w + x) * 3;
                float r = job->unit[px[0]], g = job->unit[px[1]], b = job->unit[px[2]];
                float luma = 0.2126f * r + 0.7152f * g + 0.0722f * b;
                job->out[y * w + x] = clip_level(16.0f + 219.0f * luma);
                cb += (b - luma) / 1.8556f;
                cr += (r - luma) / 1.5748f;
            }
        cb_plane[band * cw + cx] = clip_level(128.0f + 224.0f * (cb / 4.0f));
        cr_plane[band * cw + cx] = clip_level(128.0f + 224.0f * (cr / 4.0f));
    }
}
