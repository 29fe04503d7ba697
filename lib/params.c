/* The reference parameter values of MCVT (the spec's fDSST settings and the
 * reference gate thresholds), and where the Colour-Names table is found. */
#include "mcvt.h"

#include <math.h>

#include <stdio.h>
#include <stdlib.h>

#ifndef MCVT_ASSETS_DIR
#define MCVT_ASSETS_DIR "assets"
#endif

void
mcvt_params_init (McvtParams *p)
{
  p->cues = MCVT_CUES_ALL;

  p->padding = 2.0;
  p->output_sigma_factor = 1.0 / 16.0;
  p->lambda = 1e-2;
  p->learning_rate = 0.025;
  p->cell_size = 4;
  p->hog_compressed_dims = 18;
  p->cn_compressed_dims = 2;
  /* The search patch is sampled down to about 100 x 100 pixels (25 x 25
   * cells): larger patches cost time on a board and add no accuracy on
   * ../shared/data (docs/design.md has the measurement). */
  p->max_patch_area = 100.0 * 100.0;

  p->n_scales = 17;
  p->n_interp_scales = 33;
  p->scale_step = 1.02;
  p->scale_sigma_factor = 1.0 / 16.0;
  p->scale_model_max_area = 512.0;
  /* fDSST samples a small target at its own size: one of 10 x 9 pixels
   * becomes 2 x 2 fHOG cells, too few to see a change of scale
   * (wakeboard10's box shrank to 0.79 and stayed there while the target
   * grew fourfold). 5 cells is what a square target of the model's 512
   * pixels gets along each side (docs/design.md, "Scale sample of small
   * targets"). */
  p->scale_model_min_cells = 5;

  p->fusion = MCVT_FUSION_RANGE_SOFTMAX;
  p->islr_form = MCVT_ISLR_2D;
  /* The reference's 0.8 / 0.5 / -2.5 dB were made for its row-column ISLR;
   * on the 2-D form they fail 88 % of the frames. These fail 5 % on the 12
   * sequences of ../shared/data, the onset of half of the tracking failures
   * among them (docs/siamese.md, "Calibration"). */
  p->gate_g1 = -7.0;
  p->gate_g2 = -10.0;
  p->gate_g3 = -10.0;

  p->colornames_path = NULL;

  /* Off by default: verification needs the network files. mcvt-bench's
   * "mcvt" and the mcvtbin element turn it on (docs/siamese.md has what it
   * adds over the correlation filters). */
  p->verify = MCVT_VERIFY_OFF;
  p->backbone_path = NULL;
  p->head_path = NULL;
  /* NanoTrack v2 head logits, calibrated on the 12 sequences of
   * ../shared/data (docs/siamese.md): a correction needs the prediction below
   * tau1, a candidate at tau2 and 2 above the prediction, and the filters'
   * peaks below 0.95 of their recent mean; without that last condition the
   * network moves the box to look-alikes (Gull2: 1.00 -> 0.20 P@20). */
  p->tau1 = 2.0;
  p->tau2 = 4.0;
  p->correct_margin = 2.0;
  p->correct_peak_ratio = 0.95;
  /* Logit 0: the network finds the prediction more likely background than
   * the target. Not learning such a frame lets the next one be doubted and
   * corrected: wakeboard7 and S0601 (0.38 -> 0.83 P@20) come back, one frame
   * each, with the library's decoding only; no other sequence moves by more
   * than 0.013 (docs/siamese.md, step 6). */
  p->hidden_score = 0.0;
  /* A lost target is looked for on every 5th frame: on ../shared/data the
   * full tracker then runs the network 91 times (166 with every lost frame
   * checked), and car14's car, which leaves the view and comes back 370 px
   * away, is found again on its frame 322. Each interval measured (1, 3, 5,
   * 8) finds it, the 12 sequences' P@20 within 0.015 of each other
   * (docs/siamese.md, steps 7 and 8). */
  p->lost_check_interval = 5;
  /* The network tracks as well as verifies: after each frame where its box
   * and the filters' disagreed it runs on the next, and half as often after
   * each where they agreed, at least every 2nd frame. Chosen by the
   * leave-one-dataset-out protocol of docs/protocol.md over 0 (verification
   * only), 2, 4, 8 and 16: accuracy falls with the interval in every fold,
   * every fold chooses 2 (held out: 0.537, 0.513, 0.474, 0.452 AUC for 2, 4,
   * 8, 16 against 0.475 for 0, both decodings). A longer interval is a trade
   * of accuracy for time (docs/siamese.md, "Cost"). */
  p->network_interval = 2;
  p->external_verifier = 0;
  /* The reference keeps verifying after a failed gate until a verification
   * passes; on ../shared/data that scores no better than verifying the
   * gated frames only (0.759 / 0.496 against 0.760 / 0.498) with 12.5
   * instead of 7.4 network runs per 100 frames (docs/siamese.md). */
  p->sticky_doubt = 0;
  p->dnn_threads = 1;
}

const char *
mcvt_default_colornames_path (void)
{
  static char path[4096];
  const char *explicit_path = getenv ("MCVT_COLORNAMES");
  const char *assets = getenv ("MCVT_ASSETS_DIR");

  if (explicit_path && *explicit_path)
    return explicit_path;
  snprintf (path, sizeof path, "%s/colornames/w2crs.f32",
      assets && *assets ? assets : MCVT_ASSETS_DIR);
  return path;
}

const char *
mcvt_cue_name (McvtCue cue)
{
  static const char *const names[MCVT_N_CUES] = { "hog", "gray", "cn" };
  return (unsigned) cue < MCVT_N_CUES ? names[cue] : "unknown";
}
