/* Throughput of the instructions that bound the batch kernels (benches/README.md, "Why the
 * remaining targets are not met"): eight independent instructions per loop iteration, timed
 * over 10^8 iterations, reported per cycle at the clock measured by a chain of dependent
 * `imul` (3 cycles each). Then the store floor of `batch/quat_to_mat3`: `memset` of the bytes
 * that N matrices of 9 f32 take (36 B each), best of 15 passes, in ns per matrix.
 *
 *     gcc -O2 benches/ports.c -o /tmp/rot-ports && nice -n -15 /tmp/rot-ports
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

#define N 100000000L
#define EIGHT(op, r) \
    op " %%" r "0, %%" r "9, %%" r "1\n" op " %%" r "0, %%" r "9, %%" r "2\n" \
    op " %%" r "0, %%" r "9, %%" r "3\n" op " %%" r "0, %%" r "9, %%" r "4\n" \
    op " %%" r "0, %%" r "9, %%" r "5\n" op " %%" r "0, %%" r "9, %%" r "6\n" \
    op " %%" r "0, %%" r "9, %%" r "7\n" op " %%" r "0, %%" r "9, %%" r "8\n"
#define TIME(name, body)                                                               \
    do {                                                                               \
        double t = now();                                                              \
        for (long i = 0; i < N; i++)                                                   \
            __asm__ volatile(body ::: "xmm1", "xmm2", "xmm3", "xmm4", "xmm5", "xmm6",   \
                             "xmm7", "xmm8");                                          \
        printf("%-34s %5.2f per cycle\n", name, 8.0 * N / ((now() - t) * ghz * 1e9)); \
    } while (0)

int main(void) {
    double t = now();
    long x = 3;
    for (long i = 0; i < N; i++) __asm__ volatile("imul %0, %0\n imul %0, %0" : "+r"(x));
    double ghz = 6.0 * N / ((now() - t) * 1e9);
    printf("clock %.2f GHz (dependent imul)\n", ghz);
    TIME("vfmadd231ps ymm", EIGHT("vfmadd231ps", "ymm"));
    TIME("vfmadd231ps zmm", EIGHT("vfmadd231ps", "zmm"));
    TIME("vaddps ymm", EIGHT("vaddps", "ymm"));
    TIME("vunpcklps ymm (in-lane shuffle)", EIGHT("vunpcklps", "ymm"));
    TIME("vshufps $0x4e ymm (in-lane shuffle)", EIGHT("vshufps $0x4e,", "ymm"));
    TIME("vunpcklps zmm", EIGHT("vunpcklps", "zmm"));
    TIME("vpermt2ps zmm (two-source permute)", EIGHT("vpermt2ps", "zmm"));
    TIME("vblendvps ymm", EIGHT("vblendvps %%ymm10,", "ymm"));
    for (size_t n = 1024; n <= 16384; n *= 4) {
        size_t bytes = 36 * n;
        int passes = (int)(4e8 / bytes);
        unsigned char *out = aligned_alloc(64, bytes);
        double best = 1e9;
        for (int k = 0; k < 15; k++) {
            double t0 = now();
            for (int i = 0; i < passes; i++) {
                memset(out, i, bytes);
                __asm__ volatile("" ::"r"(out) : "memory");
            }
            double ns = (now() - t0) / passes / n * 1e9;
            best = ns < best ? ns : best;
        }
        printf("memset of N = %5zu matrices (%3zu KB)   %5.3f ns per matrix\n", n, bytes >> 10, best);
        free(out);
    }
    return 0;
}
