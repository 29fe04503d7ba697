/* Loading OTB-layout sequences and finding them in a folder tree. */
#include "sequence.h"

#include "boxfile.h"
#include "error.h"
#include "frames.h"
#include "score.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A tree deeper than this is almost certainly a link loop. */
#define MAX_DEPTH 16

/* Image files found in img/; only the JPEG ones can be decoded (frames.h),
 * the others are found so that a sequence of them is refused by name rather
 * than taken for a folder without frames. */
static const char *const frame_extensions[] = {
  ".jpg", ".jpeg", ".png", ".bmp", ".ppm", ".pgm", ".tif", ".tiff",
};
static const char *const jpeg_extensions[] = { ".jpg", ".jpeg" };

/* ------------------------------------------------------------- frame list */

gint64
bench_frame_number (const char *file_name)
{
  const char *dot = strrchr (file_name, '.');
  const char *end = dot ? dot : file_name + strlen (file_name);
  const char *run_start = NULL, *run_end = NULL;

  /* Scan back from the extension to the last run of digits. */
  for (const char *p = end; p > file_name; p--) {
    if (isdigit ((unsigned char) p[-1])) {
      if (!run_end)
        run_end = p;
      run_start = p - 1;
    } else if (run_end) {
      break;
    }
  }
  if (!run_end)
    return -1;

  gint64 number = 0;
  for (const char *p = run_start; p < run_end; p++) {
    if (number > G_MAXINT64 / 10 - 10)
      return G_MAXINT64;  /* absurdly long: sorts last, still deterministic */
    number = number * 10 + (*p - '0');
  }
  return number;
}

static bool
has_extension (const char *name, const char *const *extensions, size_t n)
{
  const char *dot = strrchr (name, '.');
  if (!dot || name[0] == '.')
    return false;
  for (size_t i = 0; i < n; i++)
    if (g_ascii_strcasecmp (dot, extensions[i]) == 0)
      return true;
  return false;
}

static bool
is_frame_file (const char *name)
{
  return has_extension (name, frame_extensions, G_N_ELEMENTS (frame_extensions));
}

static const char *
file_name_of (const char *path)
{
  const char *slash = strrchr (path, G_DIR_SEPARATOR);
  return slash ? slash + 1 : path;
}

/* By number, then by name, so 0002.jpg < 0010.jpg and names without a
 * number (-1 is made the largest) come last in name order. */
static int
compare_frames (gconstpointer a, gconstpointer b)
{
  const char *na = file_name_of (*(const char *const *) a);
  const char *nb = file_name_of (*(const char *const *) b);
  guint64 ka = (guint64) bench_frame_number (na);
  guint64 kb = (guint64) bench_frame_number (nb);
  return ka < kb ? -1 : ka > kb ? 1 : strcmp (na, nb);
}

/* The frames are in the order of their numbers, so a file without one among
 * numbered frames (a stray copy, "cover.jpg") would be scored as the last
 * frame against a ground-truth line meant for another. All numbered or none.
 * Two files with one number would leave their order to their names: refused
 * too. */
static bool
check_numbering (GPtrArray *frames, GError **error)
{
  const char *first = frames->pdata[0];
  bool numbered = bench_frame_number (file_name_of (first)) >= 0;
  for (guint i = 1; i < frames->len; i++) {
    const char *frame = frames->pdata[i], *previous = frames->pdata[i - 1];
    gint64 number = bench_frame_number (file_name_of (frame));
    /* unnumbered names sort last, so a mix shows as an unnumbered frame */
    if (numbered && number < 0) {
      g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
          "%s: no frame number in its name, while %s has one; the frames must "
          "all be numbered or none", frame, first);
      return false;
    }
    if (numbered && number == bench_frame_number (file_name_of (previous))) {
      g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
          "%s and %s have the same frame number %" G_GINT64_FORMAT, previous, frame, number);
      return false;
    }
  }
  return true;
}

/* Every frame the size of the first, from the JPEG headers, before anything
 * runs: a tracker fed a frame of another size mid-sequence would be scored
 * on boxes in another frame's coordinates. */
static bool
check_sizes (GPtrArray *frames, GError **error)
{
  BenchFrame *probe = bench_frame_new ((BenchDecoding) { .pixels = BENCH_PIXELS_BGR, .idct = BENCH_IDCT_DEFAULT });
  int width0 = 0, height0 = 0;
  bool ok = true;
  for (guint i = 0; i < frames->len && ok; i++) {
    int width, height;
    if (!(ok = bench_frame_read_size (probe, frames->pdata[i], &width, &height, error)))
      break;
    if (i == 0) {
      width0 = width;
      height0 = height;
    } else if (width != width0 || height != height0) {
      g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
          "%s: frame %u is %dx%d, the sequence's first frame (%s) is %dx%d",
          (const char *) frames->pdata[i], i + 1, width, height,
          (const char *) frames->pdata[0], width0, height0);
      ok = false;
    }
  }
  bench_frame_free (probe);
  return ok;
}

static GPtrArray *
list_frames (const char *img_dir, bool decoded, GError **error)
{
  GError *dir_error = NULL;
  GDir *dir = g_dir_open (img_dir, 0, &dir_error);
  if (!dir) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_IO, "%s: %s", img_dir,
        dir_error->message);
    g_error_free (dir_error);
    return NULL;
  }

  GPtrArray *frames = g_ptr_array_new_with_free_func (g_free);
  const char *name;
  while ((name = g_dir_read_name (dir)))
    if (is_frame_file (name))
      g_ptr_array_add (frames, g_build_filename (img_dir, name, NULL));
  g_dir_close (dir);

  if (frames->len == 0) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_NOT_A_SEQUENCE,
        "%s: no frames (.jpg, .jpeg) in this folder", img_dir);
    g_ptr_array_unref (frames);
    return NULL;
  }
  g_ptr_array_sort (frames, compare_frames);

  /* Before anything runs, not at the first frame that is not a JPEG. */
  for (guint i = 0; i < frames->len; i++) {
    const char *frame = frames->pdata[i];
    if (!has_extension (file_name_of (frame), jpeg_extensions, G_N_ELEMENTS (jpeg_extensions))) {
      g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
          "%s: only JPEG frames (.jpg, .jpeg) are supported", frame);
      g_ptr_array_unref (frames);
      return NULL;
    }
  }
  if (!check_numbering (frames, error) || (decoded && !check_sizes (frames, error))) {
    g_ptr_array_unref (frames);
    return NULL;
  }
  return frames;
}

/* ------------------------------------------------------------ ground truth */

static GArray *
load_truth (const char *path, guint n_frames, GError **error)
{
  GArray *truth = bench_boxfile_read (path, error);
  if (!truth)
    return NULL;

  if (truth->len < n_frames) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: %u ground-truth lines for %u frames", path, truth->len, n_frames);
    g_array_free (truth, TRUE);
    return NULL;
  }
  if (truth->len > n_frames) {
    g_printerr ("note: %s: %u ground-truth lines for %u frames; the extra lines are ignored\n",
        path, truth->len, n_frames);
    g_array_set_size (truth, n_frames);
  }

  /* Every tracker starts from the first box, so it must be a real one. */
  if (!bench_box_is_scored (&g_array_index (truth, BenchBox, 0))) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s:1: the first box is NaN or has no size; trackers cannot start from it", path);
    g_array_free (truth, TRUE);
    return NULL;
  }
  return truth;
}

/* -------------------------------------------------------------- attributes */

static char **
split_fields (const char *line)
{
  char **fields = g_strsplit (line, ",", -1);
  for (char **f = fields; *f; f++)
    g_strstrip (*f);
  return fields;
}

/* attributes.txt: names on line 1, 0/1 flags on line 2, both comma separated. */
static bool
load_attributes (const char *path, GPtrArray *attributes, GError **error)
{
  char *text;
  GError *read_error = NULL;

  if (!g_file_get_contents (path, &text, NULL, &read_error)) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_IO, "%s", read_error->message);
    g_error_free (read_error);
    return false;
  }
  char **lines = g_strsplit_set (text, "\r\n", -1);
  g_free (text);

  /* g_strsplit_set leaves an empty string between \r and \n; drop those. */
  GPtrArray *kept = g_ptr_array_new ();
  for (char **l = lines; *l; l++)
    if (**l)
      g_ptr_array_add (kept, *l);

  bool ok = false;
  char **names = NULL, **flags = NULL;
  if (kept->len < 2) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: expected a line of attribute names and a line of 0/1 flags", path);
    goto out;
  }
  names = split_fields (kept->pdata[0]);
  flags = split_fields (kept->pdata[1]);
  if (g_strv_length (names) != g_strv_length (flags)) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: %u attribute names but %u flags", path, g_strv_length (names),
        g_strv_length (flags));
    goto out;
  }
  for (int i = 0; names[i]; i++) {
    if (strcmp (flags[i], "0") != 0 && strcmp (flags[i], "1") != 0) {
      g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
          "%s:2: flag %d is \"%s\", expected 0 or 1", path, i + 1, flags[i]);
      goto out;
    }
    if (flags[i][0] == '1')
      g_ptr_array_add (attributes, g_strdup (names[i]));
  }
  ok = true;

out:
  g_strfreev (names);
  g_strfreev (flags);
  g_ptr_array_unref (kept);
  g_strfreev (lines);
  return ok;
}

/* ---------------------------------------------------------------- sequence */

static bool
has_img_dir (const char *path)
{
  char *img = g_build_filename (path, "img", NULL);
  bool found = g_file_test (img, G_FILE_TEST_IS_DIR);
  g_free (img);
  return found;
}

bool
bench_sequence_start_at (BenchSequence *seq, double fraction, GError **error)
{
  guint from = (guint) floor (fraction * seq->frames->len), first = from;

  while (first < seq->truth->len
      && !bench_box_is_scored (&g_array_index (seq->truth, BenchBox, first)))
    first++;
  if (first >= seq->truth->len) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
        "%s: no frame from %u on has a ground-truth box to start from", seq->path, from + 1);
    return false;
  }
  g_ptr_array_remove_range (seq->frames, 0, first);
  g_array_remove_range (seq->truth, 0, first);
  seq->first_frame += first;
  return true;
}

void
bench_sequence_free (BenchSequence *sequence)
{
  if (!sequence)
    return;
  g_free (sequence->path);
  g_free (sequence->real_path);
  g_free (sequence->canonical_path);
  g_free (sequence->base);
  g_free (sequence->name);
  if (sequence->frames)
    g_ptr_array_unref (sequence->frames);
  if (sequence->truth)
    g_array_free (sequence->truth, TRUE);
  if (sequence->attributes)
    g_ptr_array_unref (sequence->attributes);
  g_free (sequence);
}

BenchSequence *
bench_sequence_load (const char *path, bool decoded, GError **error)
{
  BenchSequence *seq = g_new0 (BenchSequence, 1);
  char *img = g_build_filename (path, "img", NULL);
  char *gt = g_build_filename (path, "groundtruth_rect.txt", NULL);
  char *att = g_build_filename (path, "attributes.txt", NULL);

  seq->path = g_strdup (path);
  seq->real_path = realpath (path, NULL);
  if (!seq->real_path)
    seq->real_path = g_strdup (path);
  /* From the absolute, normalised path so "." or "Deer/" name the folder. */
  seq->canonical_path = g_canonicalize_filename (path, NULL);
  seq->base = g_path_get_basename (seq->canonical_path);
  seq->name = g_strdup (seq->base);
  seq->attributes = g_ptr_array_new_with_free_func (g_free);
  seq->first_frame = 1;

  if (!g_file_test (img, G_FILE_TEST_IS_DIR)) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_NOT_A_SEQUENCE,
        "%s: not a sequence folder: it has no img/ folder", path);
    goto fail;
  }
  if (!g_file_test (gt, G_FILE_TEST_EXISTS)) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_NOT_A_SEQUENCE,
        "%s: not a sequence folder: it has img/ but no groundtruth_rect.txt", path);
    goto fail;
  }
  if (!(seq->frames = list_frames (img, decoded, error)))
    goto fail;
  if (!(seq->truth = load_truth (gt, seq->frames->len, error)))
    goto fail;
  if (g_file_test (att, G_FILE_TEST_EXISTS)) {
    if (!load_attributes (att, seq->attributes, error))
      goto fail;
    seq->has_attributes = true;
  }

  g_free (img);
  g_free (gt);
  g_free (att);
  return seq;

fail:
  g_free (img);
  g_free (gt);
  g_free (att);
  bench_sequence_free (seq);
  return NULL;
}

/* ----------------------------------------------------------------- walking */

static bool
already_found (GPtrArray *sequences, const char *path)
{
  char *real = realpath (path, NULL);
  bool found = false;
  for (guint i = 0; real && i < sequences->len && !found; i++)
    found = strcmp (((BenchSequence *) sequences->pdata[i])->real_path, real) == 0;
  free (real);
  return found;
}

static int
compare_names (gconstpointer a, gconstpointer b)
{
  /* Natural order, so car2 comes before car10 in the report. */
  char *ka = g_utf8_collate_key_for_filename (*(const char *const *) a, -1);
  char *kb = g_utf8_collate_key_for_filename (*(const char *const *) b, -1);
  int order = strcmp (ka, kb);
  g_free (ka);
  g_free (kb);
  return order;
}

/* A sequence named on the command line (depth 0) that fails to load fails
 * the run; one found in a tree below it is skipped, its reason added to
 * @skipped, so that one bad folder among many does not cost the others. */
static bool
walk (const char *path, int depth, bool decoded, GPtrArray *sequences, GPtrArray *skipped,
    GError **error)
{
  if (has_img_dir (path)) {
    if (already_found (sequences, path))
      return true;
    GError *load_error = NULL;
    BenchSequence *seq = bench_sequence_load (path, decoded, &load_error);
    if (seq) {
      g_ptr_array_add (sequences, seq);
      return true;
    }
    if (depth == 0) {
      g_propagate_error (error, load_error);
      return false;
    }
    g_ptr_array_add (skipped, g_strdup (load_error->message));
    g_error_free (load_error);
    return true;
  }
  if (depth >= MAX_DEPTH)
    return true;

  GDir *dir = g_dir_open (path, 0, NULL);
  if (!dir)
    return true;  /* an unreadable side folder is not a sequence */
  GPtrArray *names = g_ptr_array_new_with_free_func (g_free);
  const char *name;
  while ((name = g_dir_read_name (dir)))
    if (name[0] != '.')
      g_ptr_array_add (names, g_strdup (name));
  g_dir_close (dir);
  g_ptr_array_sort (names, compare_names);

  bool ok = true;
  for (guint i = 0; i < names->len && ok; i++) {
    char *child = g_build_filename (path, names->pdata[i], NULL);
    if (g_file_test (child, G_FILE_TEST_IS_DIR))
      ok = walk (child, depth + 1, decoded, sequences, skipped, error);
    g_free (child);
  }
  g_ptr_array_unref (names);
  return ok;
}

bool
bench_sequences_find (const char *path, bool decoded, GPtrArray *sequences,
    GPtrArray *skipped, GError **error)
{
  if (!g_file_test (path, G_FILE_TEST_EXISTS)) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_IO, "%s: no such file or folder", path);
    return false;
  }
  if (!g_file_test (path, G_FILE_TEST_IS_DIR)) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_NOT_A_SEQUENCE,
        "%s: not a folder (expected a sequence folder or a folder of them)", path);
    return false;
  }

  /* A ground truth beside a missing img/ means the user meant a sequence. */
  char *gt = g_build_filename (path, "groundtruth_rect.txt", NULL);
  bool looks_like_sequence = g_file_test (gt, G_FILE_TEST_EXISTS);
  g_free (gt);
  if (looks_like_sequence && !has_img_dir (path)) {
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_NOT_A_SEQUENCE,
        "%s: not a sequence folder: it has groundtruth_rect.txt but no img/ folder", path);
    return false;
  }

  guint before = sequences->len, skipped_before = skipped->len;
  gboolean was_known = already_found (sequences, path);
  if (!walk (path, 0, decoded, sequences, skipped, error))
    return false;
  if (sequences->len == before && !was_known) {
    if (skipped->len > skipped_before)
      g_set_error (error, BENCH_ERROR, BENCH_ERROR_BAD_FILE,
          "%s: no sequence below it loads; the first one failed: %s", path,
          (const char *) skipped->pdata[skipped_before]);
    else
      g_set_error (error, BENCH_ERROR, BENCH_ERROR_NOT_A_SEQUENCE,
          "%s: not a sequence folder (it has no img/) and no "
          "sequence folder below it", path);
    return false;
  }
  return true;
}

/* ------------------------------------------------------------------ naming */

/* The last @n components of @path ("a/b/c", 2 -> "b/c"). */
static char *
path_tail (const char *path, int n)
{
  char **parts = g_strsplit (path, G_DIR_SEPARATOR_S, -1);
  GPtrArray *kept = g_ptr_array_new ();
  for (char **p = parts; *p; p++)
    if (**p && strcmp (*p, ".") != 0)
      g_ptr_array_add (kept, *p);
  guint first = kept->len > (guint) n ? kept->len - n : 0;
  GString *tail = g_string_new (NULL);
  for (guint i = first; i < kept->len; i++) {
    if (tail->len)
      g_string_append_c (tail, '/');
    g_string_append (tail, kept->pdata[i]);
  }
  g_ptr_array_unref (kept);
  g_strfreev (parts);
  return g_string_free (tail, FALSE);
}

static guint
count_named (GPtrArray *sequences, const char *name)
{
  guint n = 0;
  for (guint i = 0; i < sequences->len; i++)
    n += strcmp (((BenchSequence *) sequences->pdata[i])->name, name) == 0;
  return n;
}

void
bench_sequences_name (GPtrArray *sequences)
{
  /* Lengthen clashing names one component at a time until no two are
   * equal; the paths differ (a folder is loaded once), so this ends. */
  for (int components = 2; components <= 64; components++) {
    bool clash = false;
    GPtrArray *clashing = g_ptr_array_new ();
    for (guint i = 0; i < sequences->len; i++) {
      BenchSequence *seq = sequences->pdata[i];
      if (count_named (sequences, seq->name) > 1)
        g_ptr_array_add (clashing, seq);
    }
    for (guint i = 0; i < clashing->len; i++) {
      BenchSequence *seq = clashing->pdata[i];
      g_free (seq->name);
      seq->name = path_tail (seq->canonical_path, components);
      clash = true;
    }
    g_ptr_array_unref (clashing);
    if (!clash)
      return;
  }
}
