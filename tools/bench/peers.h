/* OpenCV's trackers behind a C API, so the benchmark runs them through the
 * same harness as MCVT: CSRT, KCF and MIL (cv::Tracker) and MOSSE and
 * MedianFlow (cv::legacy::Tracker). Built into mcvt-bench-opencv.so;
 * mcvt-bench calls these through the module's table (opencv.h). The frames
 * are the harness's BGR buffers, wrapped in a cv::Mat header, not copied. */
#ifndef BENCH_PEERS_H
#define BENCH_PEERS_H

#include "box.h"
#include "frames.h"

#include <glib.h>
#include <stdbool.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct _BenchPeer BenchPeer;

/* Creates the OpenCV tracker @name ("csrt", "kcf", "mil", "mosse",
 * "medianflow") with OpenCV's default parameters, or "kcf-ungated": KCF with
 * its loss check off. Returns NULL and sets @error for an unknown name or
 * when OpenCV throws. */
BenchPeer *bench_peer_new (const char *name, GError **error);

/* Starts the track on @box of @frame. cv::Tracker takes integer boxes, so
 * for CSRT, KCF and MIL the box is rounded to whole pixels. Returns false
 * and sets @error when OpenCV refuses or throws. */
bool bench_peer_init (BenchPeer *peer, const BenchFrame *frame,
    const BenchBox *box, GError **error);

/* Tracks into @frame and stores the new box in @box. Returns false when the
 * tracker reports the target lost, leaving @box as it was; when OpenCV
 * threw, @error also says why. */
bool bench_peer_update (BenchPeer *peer, const BenchFrame *frame,
    BenchBox *box, GError **error);

/* Frees @peer; NULL is allowed. */
void bench_peer_free (BenchPeer *peer);

#ifdef __cplusplus
}
#endif

#endif
