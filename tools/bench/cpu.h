/* The processor a run was measured on, for the report: the same code rounds
 * differently on another processor, because OpenCV 4.6 dispatches the
 * network's convolutions and matrix products to AVX-512 where the processor
 * has it and to AVX2 otherwise, and a sequence that forks follows the
 * rounding (docs/protocol.md, "Two processor paths"). */
#ifndef BENCH_CPU_H
#define BENCH_CPU_H

#include <stdbool.h>

typedef struct {
  char *model;                     /* "model name" of /proc/cpuinfo; NULL when unknown */
  bool avx512;                     /* its flags name avx512f */
  const char *opencv_cpu_disable;  /* $OPENCV_CPU_DISABLE (OpenCV's features turned
                                    * off, e.g. AVX512-SKX), NULL when unset */
} BenchCpu;

/* Reads /proc/cpuinfo's first processor and the environment. */
void bench_cpu_read (BenchCpu *cpu);

/* Whether OpenCV's AVX-512 kernels run: the processor has them and
 * OPENCV_CPU_DISABLE does not name AVX512-SKX. */
bool bench_cpu_opencv_avx512 (const BenchCpu *cpu);

void bench_cpu_clear (BenchCpu *cpu);

#endif
