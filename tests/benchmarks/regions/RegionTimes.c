/* Times every OpenMP parallel region of a program, for finding where a second thread
 * gains little: preloaded into a run, it wraps libgomp's GOMP_parallel (the entry of every
 * `#pragma omp parallel`, also of those whose `if` clause keeps them on one thread), and at
 * exit writes one line per outlined region function:
 *
 *     <address> <offset in its object> <calls> <seconds inside> <object file>
 *
 * to the file named by KEELSON_REGION_TIMES (default region-times.txt). compareRegions.py
 * puts a one-thread and a two-thread run side by side, with the function names.
 *
 *   KEELSON_REGION_TIMES=one.txt OMP_NUM_THREADS=1 LD_PRELOAD=.../libkeelson-region-times.so \
 *       keelson-batch run case.json --threads 1
 *
 * C, not C++: it must not depend on the program's own runtime. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef void (*ParallelEntry)(void (*)(void*), void*, unsigned, unsigned);

enum { kSlots = 8192 };
static void* regionFunction[kSlots];
static long regionCalls[kSlots];
static double regionSeconds[kSlots];

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Not locked: keelson-batch starts its parallel regions from one thread (nested regions
 * are off). */
void GOMP_parallel(void (*fn)(void*), void* data, unsigned threads, unsigned flags)
{
    static ParallelEntry real;
    if (!real) real = (ParallelEntry)dlvsym(RTLD_NEXT, "GOMP_parallel", "GOMP_4.0");
    const double start = now();
    real(fn, data, threads, flags);
    const double seconds = now() - start;
    size_t slot = ((uintptr_t)fn >> 4) % kSlots;
    while (regionFunction[slot] && regionFunction[slot] != (void*)fn) slot = (slot + 1) % kSlots;
    regionFunction[slot] = (void*)fn;
    ++regionCalls[slot];
    regionSeconds[slot] += seconds;
}

__attribute__((destructor)) static void writeRegionTimes(void)
{
    /* A process that started no region writes nothing: the preload is also loaded into
     * whatever runs the program (/usr/bin/time, a shell), which exits after it and would
     * otherwise replace its list with an empty one. */
    int any = 0;
    for (size_t slot = 0; slot < kSlots && !any; ++slot) any = regionFunction[slot] != 0;
    if (!any) return;
    const char* name = getenv("KEELSON_REGION_TIMES");
    FILE* out = fopen(name ? name : "region-times.txt", "w");
    if (!out) {
        perror("region times");
        return;
    }
    for (size_t slot = 0; slot < kSlots; ++slot) {
        if (!regionFunction[slot]) continue;
        Dl_info info;
        if (!dladdr(regionFunction[slot], &info)) continue;
        fprintf(out, "%p %lx %ld %.6f %s\n", regionFunction[slot],
                (unsigned long)((char*)regionFunction[slot] - (char*)info.dli_fbase),
                regionCalls[slot], regionSeconds[slot], info.dli_fname);
    }
    fclose(out);
}
