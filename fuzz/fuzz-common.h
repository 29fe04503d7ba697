/* Helpers shared by the libFuzzer targets (fuzz/meson.build). */
#ifndef MCVT_FUZZ_COMMON_H
#define MCVT_FUZZ_COMMON_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* A file of this process's own under $TMPDIR (or /tmp), made once and
 * rewritten on every input: the readers under test take a path. */
static inline const char *
fuzz_temp_path (const char *tag)
{
  static char path[4][512];
  static int n;
  for (int i = 0; i < n; i++)
    if (strstr (path[i], tag))
      return path[i];
  if (n == 4)
    abort ();
  const char *dir = getenv ("TMPDIR");
  snprintf (path[n], sizeof path[n], "%s/mcvt-fuzz-%s-XXXXXX", dir && *dir ? dir : "/tmp", tag);
  int fd = mkstemp (path[n]);
  if (fd < 0)
    abort ();
  close (fd);
  return path[n++];
}

/* Writes @size bytes of @data to @path (whole, replacing what was there). */
static inline void
fuzz_write_file (const char *path, const void *data, size_t size)
{
  FILE *f = fopen (path, "wb");
  if (!f || (size && fwrite (data, 1, size, f) != size) || fclose (f) != 0)
    abort ();
}

/* Reads input bytes in order; past the end, zeros. */
typedef struct {
  const uint8_t *data;
  size_t size, pos;
} FuzzInput;

static inline uint32_t
fuzz_u8 (FuzzInput *in)
{
  return in->pos < in->size ? in->data[in->pos++] : 0;
}

static inline uint32_t
fuzz_u16 (FuzzInput *in)
{
  uint32_t lo = fuzz_u8 (in);
  return lo | fuzz_u8 (in) << 8;
}

static inline uint32_t
fuzz_u32 (FuzzInput *in)
{
  uint32_t lo = fuzz_u16 (in);
  return lo | fuzz_u16 (in) << 16;
}

static inline double
fuzz_double_bits (FuzzInput *in)
{
  uint64_t bits = fuzz_u32 (in);
  bits |= (uint64_t) fuzz_u32 (in) << 32;
  double v;
  memcpy (&v, &bits, sizeof v);
  return v;
}

#define FUZZ_CHECK(cond) \
  do { \
    if (!(cond)) { \
      fprintf (stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      abort (); \
    } \
  } while (0)

#endif
