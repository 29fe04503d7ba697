/* The public verifier: the Siamese network of stages 6 and 7 with its first-
 * frame target, as an object of its own so that a pipeline can run it on
 * another thread than the tracker (mcvt_tracker_finish() takes its verdicts).
 * The tracker uses one inside when it verifies by itself. */
#include "mcvt.h"
#include "error.h"
#include "siamese.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

struct _McvtVerifier {
  McvtSiamese *siamese;
  char backbone_path[4096], head_path[4096];
};

McvtVerifier *
mcvt_verifier_new (const McvtParams *params, McvtError *error)
{
  McvtParams defaults;
  McvtVerifier *v;

  if (!params) {
    mcvt_params_init (&defaults);
    params = &defaults;
  }
  v = calloc (1, sizeof *v);
  if (!v) {
    mcvt_set_error (error, MCVT_ERROR_NO_MEMORY, "out of memory for the verifier");
    return NULL;
  }
  snprintf (v->backbone_path, sizeof v->backbone_path, "%s", params->backbone_path
      ? params->backbone_path : mcvt_default_model_path (mcvt_siamese_default_backbone ()));
  snprintf (v->head_path, sizeof v->head_path, "%s", params->head_path
      ? params->head_path : mcvt_default_model_path (mcvt_siamese_default_head ()));
  v->siamese = mcvt_siamese_new (v->backbone_path, v->head_path, params->dnn_threads, error);
  if (!v->siamese) {
    free (v);
    return NULL;
  }
  return v;
}

void
mcvt_verifier_free (McvtVerifier *v)
{
  if (!v)
    return;
  mcvt_siamese_free (v->siamese);
  free (v);
}

const char *
mcvt_verifier_backbone_path (const McvtVerifier *v)
{
  return v->backbone_path;
}

const char *
mcvt_verifier_head_path (const McvtVerifier *v)
{
  return v->head_path;
}

McvtStatus
mcvt_verifier_set_target (McvtVerifier *v, const McvtImage *image, const McvtBox *box,
    McvtError *error)
{
  if (!v)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "no verifier given");
  return mcvt_siamese_set_template (v->siamese, image, box, error);
}

McvtStatus
mcvt_verifier_check (McvtVerifier *v, const McvtImage *image, const McvtBox *predicted,
    McvtVerdict *verdict, McvtError *error)
{
  McvtSiameseVerdict s;
  McvtStatus status;

  if (!v || !verdict)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "no verifier or verdict given");
  status = mcvt_siamese_evaluate (v->siamese, image, predicted, &s, error);
  if (status != MCVT_OK)
    return status;
  verdict->predicted = *predicted;
  verdict->score = s.score;
  verdict->best_score = s.best_score;
  verdict->best_box = s.best_box;
  verdict->tracked = s.track_box;
  verdict->tracked_score = s.track_score;
  verdict->cell = s.cell;
  verdict->ms = s.ms;
  return MCVT_OK;
}

static double
clamp (double v, double lo, double hi)
{
  return v < lo ? lo : (v > hi ? hi : v);
}

/* OpenCV's TrackerNano keeps the centre in the frame and the sides between
 * 10 pixels and the frame's. */
McvtStatus
mcvt_verifier_track (McvtVerifier *v, const McvtImage *image, McvtBox *box,
    double *score, McvtError *error)
{
  McvtVerdict verdict;
  McvtStatus status;

  if (!box)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "no box given");
  if ((status = mcvt_verifier_check (v, image, box, &verdict, error)) != MCVT_OK)
    return status;
  const McvtBox *t = &verdict.tracked;
  double cx = clamp (t->x + t->width / 2, 0, image->width);
  double cy = clamp (t->y + t->height / 2, 0, image->height);
  double w = clamp (t->width, 10, image->width), h = clamp (t->height, 10, image->height);
  *box = (McvtBox) { cx - w / 2, cy - h / 2, w, h };
  if (score)
    *score = 1 / (1 + exp (-verdict.tracked_score));
  return MCVT_OK;
}
