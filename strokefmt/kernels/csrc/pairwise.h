/* numpy's pairwise summation of a[0 .. n) (numpy/_core/src/umath/loops_utils.h): from 0.0 below eight items,
 * eight lanes up to 128, halves beyond, as its add.reduce sums a contiguous run.  Inline, for the kernels
 * that must reproduce numpy's sums to the bit (quilt.c, synthesis.c). */
#ifndef STROKEFMT_PAIRWISE_H
#define STROKEFMT_PAIRWISE_H

static inline double pairwise_sum(const double *a, long n)
{
    if (n < 8) {
        double res = 0.0;
        for (long i = 0; i < n; i++)
            res += a[i];
        return res;
    }
    if (n <= 128) {
        double r[8];
        for (int j = 0; j < 8; j++)
            r[j] = a[j];
        long i = 8;
        for (; i < n - (n % 8); i += 8)
            for (int j = 0; j < 8; j++)
                r[j] += a[i + j];
        double res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
        for (; i < n; i++)
            res += a[i];
        return res;
    }
    long half = n / 2;
    half -= half % 8;
    return pairwise_sum(a, half) + pairwise_sum(a + half, n - half);
}

#endif
