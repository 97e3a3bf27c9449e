/* Rendered rows to 8-bit sRGB in one pass: un-premultiply, encode, quantize.
 *
 * A float in [0, 1] is looked up by its top bits (strokefmt/imaging/srgb8.py
 * builds the table); the few buckets that straddle a level boundary are
 * computed by the formula in float32, in the order numpy computes it
 * (strokefmt/format/colorspace.py linear_to_srgb, then round(255 v)), so the
 * bytes are the formula's exactly.  Compiled without contraction into FMA. */
#include <math.h>
#include <string.h>

#include "kernels.h"

static inline float srgb(float v)
{
    if (v <= 0.0031308f)
        return v * 12.92f;
    return 1.055f * powf(fmaxf(v, 0.0031308f), (float)(1 / 2.4)) - 0.055f;
}

static inline float clip01(float v)
{
    if (!(v > 0.0f)) /* NaN too */
        return 0.0f;
    return v < 1.0f ? v : 1.0f;
}

static inline uint8_t level(const encode_job *job, float v)
{
    uint32_t bits;
    v = clip01(v);
    memcpy(&bits, &v, 4);
    uint32_t bucket = bits >> job->shift;
    if (bucket < (uint32_t)job->table_size && job->table[bucket] != job->ambiguous)
        return (uint8_t)job->table[bucket];
    return (uint8_t)nearbyintf(clip01(srgb(v)) * 255.0f);
}

/* (an AVX2 clone where the processor has it: its roundings are single instructions, not calls) */
__attribute__((target_clones("avx2", "default"))) void encode_band(void *arg, long band)
{
    /* a copy on the stack: the byte stores below may alias anything, and would have every field of *arg read
     * again after each one (a third of the time) */
    const encode_job local = *(const encode_job *)arg, *job = &local;
    long y0 = band * ENCODE_BAND_ROWS;
    long y1 = y0 + ENCODE_BAND_ROWS < job->h ? y0 + ENCODE_BAND_ROWS : job->h;

    for (long i = y0 * job->w; i < y1 * job->w; i++) {
        const float *px = job->pixels + 4 * i;
        uint8_t *out = job->out + job->channels * i;
        float alpha = px[3], divisor = alpha > 1e-12f ? alpha : 1e-12f; /* fmaxf, for the alpha > 0 it is used at */
        for (int c = 0; c < 3; c++) {
            float straight = alpha > 0 ? (alpha == 1.0f ? px[c] : px[c] / divisor) : 0.0f;
            if (job->over_black && alpha == 1.0f) { /* opaque: the level of the straight colour */
                out[c] = job->linear ? level(job, straight) : (uint8_t)nearbyintf(clip01(straight) * 255.0f);
            } else if (job->over_black) { /* a video frame: the colour over black, no alpha channel */
                float v = clip01(straight);
                if (job->linear)
                    v = clip01(srgb(v));
                out[c] = (uint8_t)nearbyintf(v * clip01(alpha) * 255.0f);
            } else {
                out[c] = level(job, straight);
            }
        }
        if (job->channels == 4)
            out[3] = (uint8_t)nearbyintf(clip01(alpha) * 255.0f);
    }
}
