/* BenchBox: one axis-aligned box in frame pixels, the unit every part of
 * mcvt-bench passes around (ground truth, tracker output, stored results). */
#ifndef BENCH_BOX_H
#define BENCH_BOX_H

/* Top-left corner and size, as OTB-style files write them ("x,y,w,h").
 * A ground-truth box with a NaN field means "target absent". */
typedef struct {
  double x, y, w, h;
} BenchBox;

#endif
