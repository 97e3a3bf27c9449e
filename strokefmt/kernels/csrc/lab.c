/* CIE L*a*b* (D65, the 2-degree observer) of sRGB pixels, by scikit-image's rgb2lab formula: the sRGB curve,
 * its xyz_from_rgb matrix, the white (0.95047, 1, 1.08883) and the cube root with its linear toe at 0.008856.
 * Computed in double whatever the pixels' type. */
#include <math.h>

#include "imaging.h"
#include "kernels.h"

#define LAB_CHUNK 16384


static inline double linear(double c) { return c > 0.04045 ? pow((c + 0.055) / 1.055, 2.4) : c / 12.92; }

/* The sRGB curve at the 256 levels of an 8-bit image as its readers give them: k / 255 in double, rounded to
 * float, or k times the float 1 / 255 (OpenImageIO's).  Most pixels of a photo are one of these, and a table
 * answers them with the same value pow() would. */
#define LEVEL_FORMS 3

typedef struct {
    double level[LEVEL_FORMS][256], value[LEVEL_FORMS][256];
} levels_t;

static void make_levels(levels_t *t)
{
    for (int k = 0; k < 256; k++) {
        t->level[0][k] = k / 255.0;
        t->level[1][k] = (double)(float)(k / 255.0);
        t->level[2][k] = (double)((float)k * (1.0f / 255.0f));
        for (int f = 0; f < LEVEL_FORMS; f++)
            t->value[f][k] = linear(t->level[f][k]);
    }
}

static inline double linear_level(const levels_t *t, double c)
{
    if (c >= 0.0 && c <= 1.0) {
        int k = (int)(c * 255.0 + 0.5);
        for (int f = 0; f < LEVEL_FORMS; f++)
            if (c == t->level[f][k])
                return t->value[f][k];
    }
    return linear(c);
}

typedef struct {
    const void *rgb;
    void *lab;
    long n;
    int is_double;
    levels_t levels;
} lab_job;

static inline double toe(double t) { return t > 0.008856 ? cbrt(t) : 7.787 * t + 16.0 / 116.0; }

static void lab_chunk(void *arg, long chunk)
{
    const lab_job *job = arg;
    long i0 = chunk * LAB_CHUNK, i1 = i0 + LAB_CHUNK < job->n ? i0 + LAB_CHUNK : job->n;
    for (long i = i0; i < i1; i++) {
        double c[3], v[3];
        for (int k = 0; k < 3; k++)
            c[k] = linear_level(&job->levels, job->is_double ? ((const double *)job->rgb)[3 * i + k]
                                         : ((const float *)job->rgb)[3 * i + k]);
        double x = toe((0.412453 * c[0] + 0.357580 * c[1] + 0.180423 * c[2]) / 0.95047);
        double y = toe(0.212671 * c[0] + 0.715160 * c[1] + 0.072169 * c[2]);
        double z = toe((0.019334 * c[0] + 0.119193 * c[1] + 0.950227 * c[2]) / 1.08883);
        v[0] = 116.0 * y - 16.0;
        v[1] = 500.0 * (x - y);
        v[2] = 200.0 * (y - z);
        for (int k = 0; k < 3; k++) {
            if (job->is_double)
                ((double *)job->lab)[3 * i + k] = v[k];
            else
                ((float *)job->lab)[3 * i + k] = (float)v[k];
        }
    }
}

void lab_image(const void *rgb, void *lab, long n, int is_double, int threads)
{
    lab_job job = {.rgb = rgb, .lab = lab, .n = n, .is_double = is_double};
    make_levels(&job.levels);
    run_parallel((n + LAB_CHUNK - 1) / LAB_CHUNK, threads, lab_chunk, &job);
}
