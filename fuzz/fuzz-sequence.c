/* mcvt-bench's sequence reader (tools/bench/sequence.c) on random folders:
 * frame file names (the number in a name orders the frames), the ground
 * truth and attributes.txt, written into a fresh sequence folder under
 * $TMPDIR for each input and loaded with bench_sequence_load() without
 * decoding (the frames are empty files; fuzz-jpeg covers decoding).
 *
 * Input: byte 0 the number of frames (1..16) and whether attributes.txt is
 * written (bit 7); then the names, each up to a '\n' (bytes that cannot be
 * in a file name, '/' and NUL, become '_'; "." and ".." are skipped), then
 * the ground truth up to a NUL, then attributes.txt.
 *
 * Checks: a sequence that loads has one ground-truth box per frame, a
 * first box with a size, and frames in strictly increasing number order
 * (bench_frame_number() of each, numbered or all unnumbered); a refusal
 * names a file of the folder. */
#include "fuzz-common.h"

#include "score.h"
#include "sequence.h"

#include <glib/gstdio.h>

#define MAX_FRAMES 16

/* The next field of @in, up to @end (excluded) or the input's end. */
static gchar *
next_field (FuzzInput *in, char end)
{
  const char *start = (const char *) in->data + in->pos;
  size_t n = 0;
  while (in->pos + n < in->size && start[n] != end)
    n++;
  gchar *field = g_strndup (start, n);
  in->pos += n + (in->pos + n < in->size);
  return field;
}

static void
write_text (const char *path, const char *text)
{
  fuzz_write_file (path, text, strlen (text));
}

/* Writes the frames named by @in into @img; returns how many files. */
static guint
write_frames (const char *img, FuzzInput *in, guint n)
{
  guint written = 0;
  for (guint i = 0; i < n && in->pos < in->size; i++) {
    gchar *name = next_field (in, '\n');
    for (char *p = name; *p; p++)
      if (*p == '/')
        *p = '_';
    if (*name && strcmp (name, ".") != 0 && strcmp (name, "..") != 0 && strlen (name) < 200) {
      gchar *path = g_build_filename (img, name, NULL);
      write_text (path, "");
      g_free (path);
      written++;
    }
    g_free (name);
  }
  return written;
}

static void
check_sequence (const BenchSequence *seq)
{
  FUZZ_CHECK (seq->frames->len > 0 && seq->truth->len == seq->frames->len);
  FUZZ_CHECK (bench_box_is_scored (&g_array_index (seq->truth, BenchBox, 0)));
  for (guint i = 1; i < seq->frames->len; i++) {
    const char *a = strrchr (seq->frames->pdata[i - 1], '/') + 1;
    const char *b = strrchr (seq->frames->pdata[i], '/') + 1;
    gint64 na = bench_frame_number (a), nb = bench_frame_number (b);
    FUZZ_CHECK (na < nb || (na == -1 && nb == -1));
  }
}

/* Removes the folder's files (one level of img/ and the two text files). */
static void
clear_folder (const char *dir, const char *img)
{
  GDir *d = g_dir_open (img, 0, NULL);
  const char *name;
  while (d && (name = g_dir_read_name (d))) {
    gchar *path = g_build_filename (img, name, NULL);
    g_remove (path);
    g_free (path);
  }
  if (d)
    g_dir_close (d);
  g_rmdir (img);
  gchar *gt = g_build_filename (dir, "groundtruth_rect.txt", NULL);
  gchar *attr = g_build_filename (dir, "attributes.txt", NULL);
  g_remove (gt);
  g_remove (attr);
  g_free (gt);
  g_free (attr);
}

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  static gchar *dir;
  FuzzInput in = { data, size, 0 };
  GError *error = NULL;

  if (!dir) {
    const char *tmp = getenv ("TMPDIR");
    dir = g_build_filename (tmp && *tmp ? tmp : "/tmp", "mcvt-fuzz-seq-XXXXXX", NULL);
    if (!g_mkdtemp (dir))
      abort ();
  }
  gchar *img = g_build_filename (dir, "img", NULL);
  gchar *gt = g_build_filename (dir, "groundtruth_rect.txt", NULL);
  gchar *attr = g_build_filename (dir, "attributes.txt", NULL);
  clear_folder (dir, img);
  if (g_mkdir (img, 0700) != 0)
    abort ();

  guint head = fuzz_u8 (&in);
  write_frames (img, &in, 1 + head % MAX_FRAMES);
  gchar *truth = next_field (&in, '\0');
  write_text (gt, truth);
  if (head & 0x80) {
    gchar *attributes = next_field (&in, '\0');
    write_text (attr, attributes);
    g_free (attributes);
  }

  BenchSequence *seq = bench_sequence_load (dir, false, &error);
  if (seq) {
    FUZZ_CHECK (error == NULL);
    check_sequence (seq);
    bench_sequence_free (seq);
  } else {
    FUZZ_CHECK (error != NULL && strstr (error->message, dir) != NULL);
    g_error_free (error);
  }
  g_free (truth);
  g_free (attr);
  g_free (gt);
  g_free (img);
  return 0;
}
