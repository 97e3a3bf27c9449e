/* Casting a double outside a long's range is undefined (x86 gives LONG_MIN), so a huge coordinate must be
 * clamped while it is still a double: a loop from (long)-1e38 is a loop of 2**63 rows. */
#ifndef STROKEFMT_CLAMP_H
#define STROKEFMT_CLAMP_H

/* v clamped to [lo, hi] and cast; NaN gives lo. */
static inline long clamp_long(double v, long lo, long hi)
{
    return v >= (double)hi ? hi : (v > (double)lo ? (long)v : lo);
}

#endif
