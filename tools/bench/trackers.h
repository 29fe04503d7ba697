/* The trackers mcvt-bench knows, as one table: MCVT variants (run through
 * lib/mcvt.h), OpenCV's trackers (run through peers.h, in the module
 * mcvt-bench-opencv.so: see opencv.h), and "reference=DIR"
 * (stored result files, scored without running anything). Adding a tracker
 * is adding an entry to the table in trackers.c. */
#ifndef BENCH_TRACKERS_H
#define BENCH_TRACKERS_H

#include "box.h"
#include "frames.h"
#include "mcvt.h"
#include "overrides.h"

#include <glib.h>
#include <stdbool.h>

typedef enum {
  BENCH_KIND_MCVT,    /* lib/mcvt.h with parameters set by the entry */
  BENCH_KIND_OPENCV,  /* an OpenCV tracker from peers.h, in mcvt-bench-opencv.so */
  BENCH_KIND_NETWORK, /* lib/mcvt.h's verifier tracking alone (mcvt_verifier_track) */
  BENCH_KIND_STORED,  /* result files DIR/<sequence>.txt; takes "=DIR" */
} BenchKind;

typedef struct {
  const char *name;     /* on the command line (before "=" for STORED) */
  BenchKind kind;
  const char *summary;  /* one line of --help */
  void (*setup) (McvtParams *params);  /* MCVT: changes from mcvt_params_init() */
  const char *peer;     /* OPENCV: the name bench_peer_new() takes */
} BenchTrackerInfo;

/* One tracker as chosen on the command line. */
typedef struct {
  char *name;    /* exactly as given, e.g. "reference=../shared/anchors/x": the report key */
  char *label;   /* safe as a file name and unique: "reference", "kcf"; used for --results
                  * folders and in the stdout tables */
  const BenchTrackerInfo *info;
  char *dir;     /* STORED: the folder of result files */
  const BenchOverrides *overrides;  /* MCVT: --param changes, not owned (NULL: none) */
} BenchTrackerSpec;

/* The table, for --help: @n receives its length. */
const BenchTrackerInfo *bench_trackers_table (int *n);

/* Parses a comma-separated --trackers list into a new array of
 * BenchTrackerSpec *. Fails on an unknown name, an empty entry, a repeated
 * name, "reference" without "=DIR" or with a DIR that is not a folder. */
GPtrArray *bench_tracker_specs_parse (const char *list, GError **error);

/* A running tracker on one sequence. */
typedef struct _BenchTracker BenchTracker;

/* Creates the tracker of @spec (not STORED), with its overrides. For MCVT this reads the
 * Colour-Names table when the CN cue is on; errors carry the library's
 * message. For OpenCV this loads mcvt-bench-opencv.so if no one has yet
 * (main() does it first, to set OpenCV's threads). */
BenchTracker *bench_tracker_new (const BenchTrackerSpec *spec, GError **error);

/* Starts the track on @box in @frame; false with @error when the tracker
 * refuses (fatal for the benchmark). */
bool bench_tracker_init (BenchTracker *tracker, const BenchFrame *frame,
    const BenchBox *box, GError **error);

/* What MCVT's two evaluation stages did over a run (zero for other trackers). */
typedef struct {
  int gated;            /* frames whose ISLR gate failed */
  int verified;         /* frames the Siamese network verified */
  int corrected;        /* frames it corrected */
  int hidden;           /* frames it found the target hidden on (box and filters kept) */
  int lost;             /* frames the track was held lost (hidden, or not found since) */
  double network_s;     /* seconds in the network */
} BenchStages;

/* Tracks into @frame and writes the new box to @box, the tracker's
 * confidence in it to @confidence (NaN when it gives none: OpenCV's) and
 * whether it says it lost the target to @lost (MCVT only); adds what MCVT's
 * stages did to @stages. Returns false when the tracker failed on this frame
 * (@box is then left as it was); @error, if set, says why. */
bool bench_tracker_track (BenchTracker *tracker, const BenchFrame *frame,
    BenchBox *box, double *confidence, bool *lost, BenchStages *stages, GError **error);

/* Frees @tracker (NULL is allowed). */
void bench_tracker_free (BenchTracker *tracker);

/* Frees @spec (NULL is allowed); the specs array does this for its items. */
void bench_tracker_spec_free (BenchTrackerSpec *spec);

#endif
