/* The reference parameter values of MCVT (the spec's fDSST settings and the
 * reference gate thresholds), and where the Colour-Names table is found. */
#include "mcvt.h"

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

  p->fusion = MCVT_FUSION_RANGE_SOFTMAX;
  p->islr_form = MCVT_ISLR_2D;
  p->gate_g1 = 0.8;
  p->gate_g2 = 0.5;
  p->gate_g3 = -2.5;

  p->colornames_path = NULL;

  /* Off until the gate and tau2 are calibrated for this network: with the
   * reference gate thresholds on the 2-D ISLR most frames are verified, and
   * corrections at tau2 = 4.6 jump to look-alikes (docs/siamese.md). */
  p->verify = MCVT_VERIFY_OFF;
  p->backbone_path = NULL;
  p->head_path = NULL;
  /* NanoTrack v2 head logits (probability 0.97 and 0.99): where true and
   * displaced boxes separate on car14 and Deer (docs/siamese.md). */
  p->tau1 = 3.5;
  p->tau2 = 4.6;
  p->sticky_doubt = 1;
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
