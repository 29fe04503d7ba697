/* The Siamese network of stages 6 and 7 (spec: verification and correction):
 * a NanoTrack backbone embeds the first-frame target T_obj once, and per call
 * a search crop centred on the predicted box; the NanoTrack head compares the
 * two and gives a score map with a regressed box per cell. The centre cell's
 * score verifies the prediction; the best cell of the correction region
 * corrects it. The networks run through OpenCV's DNN module on the CPU.
 *
 * Crops follow NanoTrack: the template is the square of side
 * s_z = sqrt((w + p)(h + p)), p = (w + h) / 2, around the box, sampled to
 * 127 x 127 pixels; the search crop has the same centre and side
 * s_x = s_z * 255 / 127, sampled to 255 x 255. Both are sampled straight from
 * the frame in its own pixel format; pixels outside the frame repeat the
 * border. Scores are logits: the foreground minus the background output of
 * the head at a cell (probability 0.97 is 3.5, 0.99 is 4.6). */
#ifndef MCVT_SIAMESE_H
#define MCVT_SIAMESE_H

#include "mcvt.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The NanoTrack v2 pair, relative to the models folder; the head is the form
 * the OpenCV of the build loads (the _ocv46 rewrite before OpenCV 4.7). */
const char *mcvt_siamese_default_backbone (void);
const char *mcvt_siamese_default_head (void);

/* $MCVT_ASSETS_DIR/models/@file, or the installed data folder's
 * (<prefix>/<datadir>/mcvt/models, compiled in; mcvt-fetch-models fills it)
 * when the variable is unset or empty. Returns a string owned by the library
 * that stays valid for the next three calls on the same thread (so two paths
 * can be passed to one call). */
const char *mcvt_default_model_path (const char *file);

/* One verifier; use it from one thread at a time (separate objects may run
 * on separate threads). */
typedef struct _McvtSiamese McvtSiamese;

/* Loads the backbone and head ONNX files (NULL: the default of each, see
 * mcvt_siamese_default_backbone()) and checks their shapes by one forward on
 * zeros: the backbone must map 127 x 127 and 255 x 255 crops to C x a x a and
 * C x b x b features with b > a, the head must take them as inputs "input1"
 * and "input2" and give a 2-channel score map and a 4-channel box map of one
 * square size. A missing file is MCVT_ERROR_IO, a file OpenCV cannot parse or
 * of the wrong shapes MCVT_ERROR_BAD_FILE, the message naming the path. A
 * backbone and a head of different NanoTrack releases are refused too
 * (MCVT_ERROR_BAD_FILE, "not a pair", naming both paths) when their channels
 * differ: the head fails on the backbone's features, or one of its
 * convolutions takes another channel count than the features have (which
 * OpenCV would otherwise run as grouped, giving meaningless scores: v3's
 * 96-channel backbone with v2's head). The v1 and v2 backbones both give
 * 48-channel features and pass with either head: that pairing cannot be seen
 * in the shapes.
 * @threads > 0 calls cv::setNumThreads(@threads), which sets the thread count
 * of all of OpenCV in the process; 0 leaves it as it is. Results are
 * reproducible bit for bit with one thread. OpenCV's log level is silenced
 * while the files are parsed and restored afterwards. Returns NULL on error;
 * free with mcvt_siamese_free(). */
McvtSiamese *mcvt_siamese_new (const char *backbone_path, const char *head_path,
    int threads, McvtError *error);

/* Frees the networks and buffers; NULL is allowed. */
void mcvt_siamese_free (McvtSiamese *s);

/* Embeds the target T_obj: the template crop around @box of @image (one
 * backbone pass). The embedding is kept until the next call; the image is not
 * referenced afterwards. The box must overlap the frame and be at least one
 * pixel each way. */
McvtStatus mcvt_siamese_set_template (McvtSiamese *s, const McvtImage *image,
    const McvtBox *box, McvtError *error);

typedef struct {
  double score;       /* logit of the centre cell: the prediction's verification score */
  double best_score;  /* logit of the best cell in the correction region */
  McvtBox best_box;   /* that cell's box: its regressed centre, the predicted size */
  int best_row, best_col;  /* that cell in the score map */
  int map_size;       /* the score map is map_size x map_size cells ... */
  double cell;        /* ... this many frame pixels apart: what the network resolves */
  /* NanoTrack's own tracking step over the whole map: the box it moves the
   * target to (its regressed centre and a size between the predicted and the
   * regressed one) and the logit of its cell */
  McvtBox track_box;
  double track_score;
  double ms;          /* wall-clock time of the backbone and head passes */
} McvtSiameseVerdict;

/* Verifies and corrects @predicted in @image against the template: one
 * backbone pass on the search crop centred on @predicted and one head pass.
 * The correction region is the square of side 1.6 x the diagonal of
 * @predicted around its centre (at least the centre cell); its cells are a
 * quarter of the context size apart, about a quarter of the target size.
 * @predicted needs finite coordinates and sides of at least a thousandth of
 * a pixel, below one pixel too (the template's box needs one pixel each
 * way).
 * Fills @out; every field but ms is the same on every run with one thread.
 * MCVT_ERROR_NOT_INITIALISED before mcvt_siamese_set_template(). */
McvtStatus mcvt_siamese_evaluate (McvtSiamese *s, const McvtImage *image,
    const McvtBox *predicted, McvtSiameseVerdict *out, McvtError *error);

/* The score map of the last evaluation: @size x @size logits, row-major,
 * owned by @s and overwritten by the next evaluation; NULL before the first.
 * @size may be NULL. */
const float *mcvt_siamese_score_map (const McvtSiamese *s, int *size);

/* The frame position (@x, @y) of cell (@row, @col) of the last evaluation's
 * score map, before the regressed offset. Returns 1 when the cell lies in the
 * correction region (a candidate), 0 when not, -1 for a cell outside the map
 * or before the first evaluation (then @x, @y are left alone). */
int mcvt_siamese_cell_position (const McvtSiamese *s, int row, int col,
    double *x, double *y);

#ifdef __cplusplus
}
#endif

#endif
