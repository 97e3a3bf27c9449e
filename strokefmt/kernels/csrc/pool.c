/* run_parallel: bands handed out one at a time from a shared counter, so the
 * threads stay busy when bands cost unequal work. */
#include <pthread.h>

#include "kernels.h"

#define MAX_THREADS 64

typedef struct {
    band_fn fn;
    void *ctx;
    long nbands;
    long next;
} pool_t;

static void *worker(void *arg)
{
    pool_t *pool = arg;
    for (;;) {
        long band = __atomic_fetch_add(&pool->next, 1, __ATOMIC_RELAXED);
        if (band >= pool->nbands)
            return NULL;
        pool->fn(pool->ctx, band);
    }
}

void run_parallel(long nbands, int threads, band_fn fn, void *ctx)
{
    pool_t pool = {fn, ctx, nbands, 0};
    pthread_t ids[MAX_THREADS];
    int started = 0;

    if (threads > MAX_THREADS)
        threads = MAX_THREADS;
    if (threads > nbands)
        threads = (int)nbands;
    for (int t = 1; t < threads; t++)
        if (pthread_create(&ids[started], NULL, worker, &pool) == 0)
            started++;
    worker(&pool); /* this thread works too; a thread that failed to start is covered by the others */
    for (int t = 0; t < started; t++)
        pthread_join(ids[t], NULL);
}
