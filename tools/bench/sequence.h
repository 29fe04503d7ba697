/* Sequences in OTB layout, and finding them under a folder.
 *
 * A sequence folder holds img/ (the frames, JPEG files, in the order of the
 * number in their file names: 0001.jpg, 000001.jpg, img00001.jpg, ...) and
 * groundtruth_rect.txt (one x,y,w,h box per frame, NaN where the target is
 * absent), and optionally attributes.txt (a line of attribute names, then a
 * line of 0/1 flags, both comma separated). */
#ifndef BENCH_SEQUENCE_H
#define BENCH_SEQUENCE_H

#include "box.h"

#include <glib.h>
#include <stdbool.h>

typedef struct {
  char *path;            /* the folder, as found */
  char *real_path;       /* the folder with links resolved, to load it once */
  char *canonical_path;  /* absolute, without "." and "..", links kept */
  char *base;            /* its base name: what stored results are named after */
  char *name;            /* the key in reports: the base name, or more of the
                          * path where two sequences share one (DTB70/Gull2) */
  GPtrArray *frames;     /* char *: the frame files, in order */
  GArray *truth;         /* BenchBox: one per frame, no more, no less */
  GPtrArray *attributes; /* char *: names of the attributes flagged 1 */
  int first_frame;       /* 1-based number in the folder of frames[0]: 1 unless
                          * bench_sequence_start_at() cut the frames before */
  bool has_attributes;   /* attributes.txt was there */
} BenchSequence;

/* Loads the sequence in folder @path: its frame list, ground truth and
 * attributes. Fails, naming the file, when img/ or groundtruth_rect.txt is
 * missing, img/ holds no frame or an image that is not a .jpg or .jpeg
 * (.png, .bmp, ...), a frame without a number in its name among numbered
 * ones or two frames with one number, when @decoded (a tracker will decode
 * the frames; stored results need none) a frame whose size, read from its
 * JPEG header, is not the first frame's, the ground truth has fewer boxes than there
 * are frames or a line that is not a box, the first box is not a valid start
 * box, or attributes.txt is malformed. Extra ground-truth lines are dropped
 * with a note on stderr. */
BenchSequence *bench_sequence_load (const char *path, bool decoded, GError **error);

/* Drops the frames before @fraction (0 <= @fraction < 1) of the sequence's
 * length, and then those up to the first whose ground truth is a box a
 * tracker can start from, so that the run starts there as OTB's temporal
 * robustness evaluation (TRE) starts its later segments; first_frame says
 * where. Fails, naming the sequence, when no frame from there on has such a
 * box. */
bool bench_sequence_start_at (BenchSequence *sequence, double fraction, GError **error);

/* Frees @sequence and all it holds; NULL is allowed. */
void bench_sequence_free (BenchSequence *sequence);

/* Appends to @sequences (of BenchSequence *) the sequence at @path, or every
 * sequence in the tree below @path when @path itself has no img/ (a folder
 * without img/ is not a sequence and is walked into; hidden folders are
 * skipped). A folder found twice, through two PATHs or a link, is loaded
 * once, as bench_sequence_load() with @decoded. A sequence below @path that fails to load is skipped: the reason,
 * naming the file, is appended to @skipped (of char *). Fails when @path is
 * not a folder, is a sequence that fails to load, or holds no sequence that
 * loads. */
bool bench_sequences_find (const char *path, bool decoded, GPtrArray *sequences,
    GPtrArray *skipped, GError **error);

/* Gives every sequence in @sequences a unique name: the base name where it is
 * unique, otherwise as many trailing path components as make it unique. */
void bench_sequences_name (GPtrArray *sequences);

/* The number in a frame's file name (the last run of digits before the
 * extension), or -1 when it has none. */
gint64 bench_frame_number (const char *file_name);

#endif
