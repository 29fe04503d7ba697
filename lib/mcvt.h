/* MCVT: multiple-cue correlation-filter tracker for UAV video.
 *
 * The public C API of libmcvt. One tracker object follows one target: create it
 * with a parameter struct, init it on the first frame and box, then call
 * mcvt_tracker_track() once per frame. Everything runs on the calling thread,
 * allocates only when the target size is set (init; the Siamese network, when
 * on, allocates inside OpenCV as it runs), and is deterministic.
 *
 * Errors are returned as an McvtStatus; when an McvtError pointer is given it
 * receives the code and a message. The library never prints.
 */
#ifndef MCVT_H
#define MCVT_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------ errors */

typedef enum {
  MCVT_OK = 0,
  MCVT_ERROR_INVALID_ARGUMENT, /* a NULL pointer, a box outside the frame, ... */
  MCVT_ERROR_UNSUPPORTED_FORMAT,
  MCVT_ERROR_IO,               /* a file could not be opened or read */
  MCVT_ERROR_BAD_FILE,         /* a file was read but its content is wrong */
  MCVT_ERROR_NO_MEMORY,
  MCVT_ERROR_NOT_INITIALISED,  /* track() before init() */
} McvtStatus;

typedef struct {
  McvtStatus code;
  char message[512];
} McvtError;

/* ------------------------------------------------------------------ images */

/* Pixel formats as cameras and decoders deliver them. Packed formats use
 * plane 0 only; I420 has Y, U, V planes; NV12 has Y and interleaved UV.
 * New formats are added at the end, so the values of the others stay. */
typedef enum {
  MCVT_FORMAT_RGB,
  MCVT_FORMAT_BGR,
  MCVT_FORMAT_RGBX,
  MCVT_FORMAT_BGRX,
  MCVT_FORMAT_I420,
  MCVT_FORMAT_NV12,
  /* Packed 4:2:2, two bytes a pixel, chroma shared by each pair of pixels
   * (USB webcams): YUY2 is Y0 U Y1 V, UYVY is U Y0 V Y1. Full-range BT.601,
   * as for I420 and NV12. */
  MCVT_FORMAT_YUY2,
  MCVT_FORMAT_UYVY,
  /* One byte of luma a pixel (thermal cameras), read as R = G = B = Y: the
   * Colour-Names cue then sees only shades of grey. */
  MCVT_FORMAT_GRAY8,
} McvtFormat;

/* A borrowed view of one frame: the tracker reads the pixels it needs during
 * the call and keeps no pointer to them afterwards. */
typedef struct {
  McvtFormat format;
  int width, height;
  const uint8_t *plane[3];
  int stride[3]; /* bytes per row of each plane */
} McvtImage;

/* Fills @image for a one-plane format (RGB, BGR, RGBX, BGRX, YUY2, UYVY,
 * GRAY8) with rows of @stride bytes. Returns MCVT_ERROR_UNSUPPORTED_FORMAT
 * for a planar format, MCVT_ERROR_INVALID_ARGUMENT for a stride shorter
 * than a row (3 or 4 bytes a pixel for RGB, 2 for YUY2 and UYVY, whose odd
 * last pixel still takes a whole 4-byte pair, 1 for GRAY8). */
McvtStatus mcvt_image_init_packed (McvtImage *image, McvtFormat format,
    int width, int height, const uint8_t *data, int stride);

/* Fills @image for I420 or NV12 laid out contiguously in @data the way
 * GStreamer's default strides lay it out (even width and height required). */
McvtStatus mcvt_image_init_planar (McvtImage *image, McvtFormat format,
    int width, int height, const uint8_t *data);

/* ------------------------------------------------------------------- boxes */

/* A box in frame pixels: top-left corner and size. */
typedef struct {
  double x, y, width, height;
} McvtBox;

/* @box cut to a @width x @height frame: *@clipped is the part of it inside.
 * An error, naming the box and the frame, when the box has a non-finite
 * coordinate, is smaller than one pixel, or has less than half its area in
 * the frame (a target mostly out of view cannot be learned from it). A box
 * wholly inside is returned as it is. */
McvtStatus mcvt_box_clip (const McvtBox *box, int width, int height, McvtBox *clipped,
    McvtError *error);

/* --------------------------------------------------------------- the cues */

typedef enum {
  MCVT_CUE_HOG = 0,
  MCVT_CUE_GRAY = 1,
  MCVT_CUE_CN = 2,
  MCVT_N_CUES = 3,
} McvtCue;

#define MCVT_CUE_BIT(cue) (1u << (cue))
#define MCVT_CUES_ALL (MCVT_CUE_BIT (MCVT_CUE_HOG) | MCVT_CUE_BIT (MCVT_CUE_GRAY) | MCVT_CUE_BIT (MCVT_CUE_CN))
/* The cues of the full tracker, the network tracking beside the filters:
 * fHOG alone. There the filters only bridge the frames between the
 * network's runs, and fHOG alone places the target better than the three
 * fused (the gray and Colour-Names responses are broad and pull the
 * product's peak towards where the search started); chosen by leaving one
 * dataset out, every fold choosing it (docs/protocol.md). Without the
 * network the three fused are better (docs/ablation.md): MCVT_CUES_ALL,
 * mcvt_params_init()'s default. */
#define MCVT_CUES_WITH_NETWORK MCVT_CUE_BIT (MCVT_CUE_HOG)

/* Short lowercase name of a cue ("hog", "gray", "cn"). */
const char *mcvt_cue_name (McvtCue cue);

/* ------------------------------------------------------------ ISLR and gate */

typedef enum {
  MCVT_ISLR_2D,          /* the paper: main lobe and total power over discs */
  MCVT_ISLR_ROW_COLUMN,  /* the reference code: the row and the column through the peak */
} McvtIslrForm;

typedef enum {
  MCVT_GATE_PASS = 0,
  MCVT_GATE_FAIL = 1,
} McvtGateVerdict;

/* How the cue responses are normalised before their softmax product. */
typedef enum {
  /* Each response rescaled to mean 0 and peak 1 first, so that no cue
   * outweighs the others by the range of its response (the default:
   * docs/design.md has the measurement). */
  MCVT_FUSION_RANGE_SOFTMAX,
  /* The softmax of the raw responses, as the paper and the reference code
   * write it; the fused arg-max is then that of their sum, and the cue with
   * the widest range (gray and CN here, the weaker cues) dominates. */
  MCVT_FUSION_SOFTMAX,
} McvtFusion;

/* When the Siamese network (stage 2) checks the prediction. */
typedef enum {
  /* Correlation filters only: the gate is computed and reported, nothing acts
   * on it (mcvt-cf). No network is loaded. */
  MCVT_VERIFY_OFF,
  /* MCVT: the network verifies the frames the gate doubts and, when the
   * verification fails, corrects the box. */
  MCVT_VERIFY_GATED,
  /* Verification on every frame, the gate bypassed (for measurements). */
  MCVT_VERIFY_ALWAYS,
} McvtVerify;

/* --------------------------------------------------------------- parameters */

typedef struct {
  unsigned cues;               /* MCVT_CUE_BIT mask of the enabled cues; default all three (the filters alone); with the network, MCVT_CUES_WITH_NETWORK */

  /* fDSST translation filter */
  double padding;              /* search patch = (1 + padding) x target; 2.0 */
  double output_sigma_factor;  /* Gaussian label sigma / sqrt(target area); 1/16 */
  double lambda;               /* regularisation; 1e-2 */
  double learning_rate;        /* eta per frame; 0.025 (an update after k frames without one takes 1-(1-eta)^k) */
  int cell_size;               /* pixels per feature cell; 4 */
  int hog_compressed_dims;     /* PCA dims of fHOG (31 -> 18) */
  int cn_compressed_dims;      /* PCA dims of Color Names (10 -> 2) */
  double max_patch_area;       /* the search patch is sampled down to about this many pixels (its sides are then rounded up to FFT-friendly sizes of at least 8 cells) */

  /* fDSST scale filter */
  int n_scales;                /* 17 */
  int n_interp_scales;         /* 33 */
  double scale_step;           /* 1.02 */
  double scale_sigma_factor;   /* 1/16 */
  double scale_model_max_area; /* 512 */
  int scale_model_min_cells;   /* a target with fewer cells than this along its shorter side is sampled up to it; 5 */

  McvtFusion fusion;           /* MCVT_FUSION_RANGE_SOFTMAX */

  /* ISLR gate: fails when all three ISLRs < g1, two < g2, or one < g3 (dB) */
  McvtIslrForm islr_form;
  double gate_g1, gate_g2, gate_g3;

  /* Colour-Names table (w2crs.f32: 32768 x 10 float32). NULL: the default
   * path, see mcvt_default_colornames_path(). Only read when the CN cue is on. */
  const char *colornames_path;

  /* Stage 2: Siamese verification and correction (NanoTrack's backbone and
   * head, ONNX, through OpenCV DNN). Scores are head logits, foreground minus
   * background, of the first frame's target against the frame. */
  McvtVerify verify;           /* MCVT_VERIFY_OFF by default: it needs the network files */
  const char *backbone_path;   /* NULL: NanoTrack v2 in the assets folder */
  const char *head_path;       /* NULL: its head, in the form this OpenCV loads */
  double tau1;                 /* the prediction is kept when its score >= tau1 */
  double tau2;                 /* the best correction replaces it when its score >= tau2 */
  double correct_margin;       /* ... and beats the prediction's score by at least this much */
  double correct_peak_ratio;   /* ... and the filters' peak_ratio (McvtResult) is below this */
  /* The target is taken as hidden (occluded, out of view) when the prediction
   * scores below this and no candidate reaches tau2 (with network_interval:
   * when the network's own box scores below this): the box stays where it
   * was (carried by the camera's motion once the target is lost) and the
   * filters learn nothing from the frame. */
  double hidden_score;
  /* From then on the target is lost. The network checks the next frame and
   * then every lost_check_interval-th, whatever the gate says. The track is
   * held (the filters learn nothing) on the frames between, and on checked
   * frames where neither the prediction scores tau1 nor a candidate tau2;
   * other verdicts are decided as on any verified frame. A held track is
   * carried by the camera's motion, measured over the whole frame: it stays
   * over the ground where the target was, at the size the camera's zoom
   * gives it, and on the frame's edge where the target left the view. The
   * loss ends when a prediction scores tau2 (not tau1) or a correction
   * fires. Only verdicts given to mcvt_tracker_finish() (the library's own
   * verifier, or a synchronous caller) start a loss. With network_interval
   * the network looks on every lost frame instead, and the loss ends when
   * its box scores hidden_score again. */
  int lost_check_interval;
  /* 1: the tracker decides when to verify and takes verdicts from the
   * caller (mcvt_tracker_finish(), a McvtVerifier on another thread, as the
   * GStreamer elements do) and loads no network itself; 0: it runs its own
   * verifier inside mcvt_tracker_track(). Only read when verify is not OFF. */
  int external_verifier;
  /* The network also tracks, on a schedule of its own beside the frames the
   * gate doubts: on the frame after each one where its box and the filters'
   * prediction disagreed (more than one cell of its score map apart, about a
   * quarter of the target), then half as often after each one where they
   * agreed, at least every network_interval-th frame, and on every frame of
   * a loss. Its own box (McvtVerdict.tracked) replaces the prediction, the
   * filters learning there, when its logit reaches hidden_score; otherwise
   * the target is taken as hidden. The filters learn only on the frames
   * sent to the network, not on those between. 0: the network only verifies
   * the frames the gate doubts, with tau1, tau2 and hidden_score deciding,
   * and the filters learn on every frame. Default 2 (docs/protocol.md). */
  int network_interval;
  int sticky_doubt;            /* once the gate fails, verify every frame until a verification passes (the reference's rule) */
  int dnn_threads;             /* OpenCV threads (process-wide: the network's and the camera motion's); 0 leaves them as they are */
} McvtParams;

/* Fills @params with the reference values of the spec, and for what is
 * specific to this implementation (the gate on the 2-D ISLR, the network's
 * thresholds) the values calibrated in docs/siamese.md. */
void mcvt_params_init (McvtParams *params);

/* The Colour-Names table used when params->colornames_path is NULL: the
 * environment variable MCVT_COLORNAMES if set, otherwise
 * $MCVT_ASSETS_DIR/colornames/w2crs.f32, otherwise the installed data
 * folder's (<prefix>/<datadir>/mcvt, compiled in), where meson install puts
 * it; no other place is tried. Returns a static string. */
const char *mcvt_default_colornames_path (void);

/* ----------------------------------------------------------------- results */

typedef struct {
  McvtBox box;                   /* the tracker's output for this frame */
  double scale;                  /* target size relative to the initial box */
  unsigned cues;                 /* which entries of the per-cue arrays are valid */
  double peak[MCVT_N_CUES];      /* maximum of each un-normalised response */
  double islr[MCVT_N_CUES];      /* ISLR of each un-normalised response, dB */
  double fused_peak;             /* maximum of the fused (softmax product) map */
  double peak_ratio;             /* the cues' peaks relative to their recent average (mean over cues) */
  McvtGateVerdict gate;          /* stage-1 verdict on this frame */
  double gate_margin;            /* dB from the thresholds that decide it: >= 0 exactly when it passes if every ISLR is finite (NAN: none is) */
  int needs_verification;        /* the gate (or a sticky doubt) asks the network about this frame */

  /* stage 2 */
  McvtBox predicted;             /* the fused prediction, before any correction */
  int verified;                  /* the network scored the prediction this frame */
  int corrected;                 /* verification failed and a correction replaced the prediction */
  int hidden;                    /* the network saw the target nowhere (params.hidden_score): box and filters kept as they were */
  int lost;                      /* hidden on this frame or an earlier one, and not found since (params.lost_check_interval) */
  double verify_score;           /* the prediction's score (NAN when not verified) */
  double correct_score;          /* the best correction's score (NAN when verification passed or did not run) */
  McvtBox correction;            /* that best correction; when corrected, box takes its centre (the size is the scale filter's) */
  double dnn_ms;                 /* time spent in the network this frame */
  /* How sure the tracker is, 0..1: the probability of the network's last
   * tracked_score (1 until it first runs; with an asynchronous verifier, of
   * the last verdict applied late); without the network (verify OFF)
   * the logistic of gate_margin (0.5 on the gate's thresholds). mcvt-bench
   * measures how well it predicts failure (docs/benchmark.md). */
  double confidence;
} McvtResult;

/* ----------------------------------------------------------------- tracker */

typedef struct _McvtTracker McvtTracker;

/* Creates a tracker. Reads the Colour-Names table when the CN cue is enabled,
 * and loads the Siamese networks when verify is not OFF and the verifier is
 * not external; a missing or wrong file is an error naming its path. Returns
 * NULL on error. The parameters are copied. */
McvtTracker *mcvt_tracker_new (const McvtParams *params, McvtError *error);

/* Frees the tracker; NULL is allowed. */
void mcvt_tracker_free (McvtTracker *tracker);

/* Starts (or restarts) the track on @box of @image, cut to the frame by
 * mcvt_box_clip() (an error when less than half of it is inside); the image
 * must be at least 8 x 8 pixels. The track starts on the clipped box: call
 * mcvt_box_clip() first to know it. */
McvtStatus mcvt_tracker_init (McvtTracker *tracker, const McvtImage *image,
    const McvtBox *box, McvtError *error);

/* Tracks the target into @image and fills @result. */
McvtStatus mcvt_tracker_track (McvtTracker *tracker, const McvtImage *image,
    McvtResult *result, McvtError *error);

/* The parameters the tracker runs with (after defaults were resolved). */
const McvtParams *mcvt_tracker_get_params (const McvtTracker *tracker);

/* The fused map (the softmax product of the cue responses) of the last
 * frame mcvt_tracker_fuse() or mcvt_tracker_track() ran on: *@width x
 * *@height floats (the search patch's pixels), row-major, positive, its
 * maximum result->fused_peak. It is periodic and in wrapped (FFT) order, as
 * the tracker reads it: index (0, 0) is zero displacement (the target where
 * it was on the frame before), and column c (row r) a displacement of
 * ((c + (width - 1) / 2) mod width) - (width - 1) / 2 patch pixels (integer
 * division), indices past the middle standing for negative offsets. Its
 * maximum is where the target moved. To show it centred, move index i
 * of each axis of n samples to (i + (n - 1) / 2) mod n: zero displacement
 * lands at ((width - 1) / 2, (height - 1) / 2). The library does not shift
 * it; the GStreamer elements do when they copy it into a frame's meta.
 * Owned by the tracker, valid until the next mcvt_tracker_fuse(),
 * mcvt_tracker_track(), mcvt_tracker_init() or mcvt_tracker_free(). NULL,
 * with 0 x 0, before the first frame of a track is fused (after new() and
 * after each init()). @width and @height may be NULL. */
const float *mcvt_tracker_fused_map (const McvtTracker *tracker, int *width, int *height);

/* ----------------------------------------------------------- the verifier */

/* The Siamese network of stage 2 with its first-frame target T_obj, on its
 * own so that it can run on another thread than the tracker. One verifier
 * must be used from one thread at a time. */
typedef struct _McvtVerifier McvtVerifier;

/* What the network says about one predicted box. */
typedef struct {
  McvtBox predicted;             /* the box that was checked */
  double score;                  /* the prediction's score (head logit at its centre) */
  double best_score;             /* the best candidate of the correction region */
  McvtBox best_box;              /* that candidate */
  double ms;                     /* time in the network */
  /* NanoTrack's own tracking step on the same search crop: the box the
   * network alone would move the target to (the best cell of the whole map
   * after its size and motion penalties, its regressed box) and that cell's
   * logit */
  McvtBox tracked;
  double tracked_score;
  double cell;                   /* frame pixels between two cells of the network's score map */
} McvtVerdict;

/* Loads the networks named by @params (backbone_path, head_path; NULL: the
 * defaults) with params->dnn_threads. A missing or wrong file is an error
 * naming it. NULL @params: the defaults. */
McvtVerifier *mcvt_verifier_new (const McvtParams *params, McvtError *error);
void mcvt_verifier_free (McvtVerifier *verifier);

/* The files it loaded. */
const char *mcvt_verifier_backbone_path (const McvtVerifier *verifier);
const char *mcvt_verifier_head_path (const McvtVerifier *verifier);

/* Embeds T_obj from @box of @image (the frame the track starts on). */
McvtStatus mcvt_verifier_set_target (McvtVerifier *verifier, const McvtImage *image,
    const McvtBox *box, McvtError *error);

/* Scores @predicted in @image and finds the best correction candidate. */
McvtStatus mcvt_verifier_check (McvtVerifier *verifier, const McvtImage *image,
    const McvtBox *predicted, McvtVerdict *verdict, McvtError *error);

/* The network tracking alone, as NanoTrack does (the peer "nanotrack" of
 * mcvt-bench): searches around *@box in @image and moves *@box to the
 * network's box (centre kept inside the frame, sides between 10 pixels and
 * the frame's); @score, if not NULL, receives its foreground probability,
 * 0..1. */
McvtStatus mcvt_verifier_track (McvtVerifier *verifier, const McvtImage *image,
    McvtBox *box, double *score, McvtError *error);

/* ------------------------------------------------------- stage by stage */

/* mcvt_tracker_track() is these calls in this order on one frame; a pipeline
 * that runs the stages in separate elements calls them one by one, each on
 * the result the previous one filled, and gets the same boxes bit for bit.
 * Every stage runs once per frame, in this order, on the same image, which
 * must stay valid until finish returns. */

/* Step 1: samples the search patch around the last position and computes
 * the features of every cue. Clears @result. */
McvtStatus mcvt_tracker_extract (McvtTracker *tracker, const McvtImage *image,
    McvtResult *result, McvtError *error);

/* Step 2: the response map of each cue, their peaks, ISLRs and peak_ratio. */
void mcvt_tracker_respond (McvtTracker *tracker, McvtResult *result);

/* Steps 3 and 4: fusion; the predicted box (result->predicted, result->box). */
void mcvt_tracker_fuse (McvtTracker *tracker, const McvtImage *image, McvtResult *result);

/* Step 5: the ISLR gate, and whether the network should check the
 * prediction (result->needs_verification). */
void mcvt_tracker_gate (McvtTracker *tracker, McvtResult *result);

/* Steps 6 to 9: takes the network's @verdict on result->predicted (NULL when
 * none was asked for or none came in time), corrects the box when the
 * verdict says so, estimates the scale at the final position and updates
 * the filters there; result->box is the frame's output. A verdict that finds
 * the target hidden (McvtParams.hidden_score) leaves the track where the
 * frame's search started, its scale and its filters as they were; so, until
 * a verdict finds the target again, does every frame without a verdict or
 * with one that sees the target nowhere sure (result->lost;
 * McvtParams.lost_check_interval), the held track then carried by the
 * camera's motion since the last frame. With an
 * internal verifier (external_verifier = 0) and @verdict NULL, runs it itself
 * when result->needs_verification. */
McvtStatus mcvt_tracker_finish (McvtTracker *tracker, const McvtImage *image,
    const McvtVerdict *verdict, McvtResult *result, McvtError *error);

/* A verdict that arrives after its frame was finished (the verifier runs
 * asynchronously; @frame is that frame's result as finish left it): when it
 * would have corrected that frame, or moved it to the network's box away from
 * the prediction (McvtParams.network_interval), the track is moved now by the same offset
 * (the filters keep what they learnt meanwhile: the cheap rule of
 * docs/architecture.md) and 1 is returned; otherwise 0 (a late verdict that
 * finds the target hidden changes nothing: the frames since were learnt
 * already). A passed verification clears the doubt. The results of the
 * frames finished from now on report the verdict's confidence. @image is the
 * current frame. */
int mcvt_tracker_apply_late_verdict (McvtTracker *tracker, const McvtImage *image,
    const McvtResult *frame, const McvtVerdict *verdict);

#ifdef __cplusplus
}
#endif

#endif /* MCVT_H */
