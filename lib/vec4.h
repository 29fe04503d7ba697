/* Four floats or four ints in one vector register, with GCC's and Clang's
 * vector extension: SSE on x86-64, NEON on arm64, from plain C and with no
 * intrinsics. The operators act lane by lane, so a loop written on V4 does
 * what its scalar form does in each lane, bit for bit. */
#ifndef MCVT_VEC4_H
#define MCVT_VEC4_H

#include <stdint.h>
#include <string.h>

typedef float V4 __attribute__ ((vector_size (16)));
typedef int32_t V4i __attribute__ ((vector_size (16)));

static inline V4
v4_splat (float x)
{
  return (V4) { x, x, x, x };
}

/* Four floats from @p, which need not be aligned. */
static inline V4
v4_load (const float *p)
{
  V4 v;
  memcpy (&v, p, sizeof v);
  return v;
}

static inline void
v4_store (float *p, V4 v)
{
  memcpy (p, &v, sizeof v);
}

#endif
