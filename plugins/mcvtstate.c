/* Track state and confidence from an McvtResult. */
#include "mcvtstate.h"

#include "mcvtbox.h"

#ifdef HAVE_GST_ANALYTICS
#include "mcvtanalytics.h"
#endif

/* The meta's cue flags and index order are the library's. */
G_STATIC_ASSERT (GST_MCVT_CUE_HOG == MCVT_CUE_BIT (MCVT_CUE_HOG));
G_STATIC_ASSERT (GST_MCVT_CUE_GRAY == MCVT_CUE_BIT (MCVT_CUE_GRAY));
G_STATIC_ASSERT (GST_MCVT_CUE_CN == MCVT_CUE_BIT (MCVT_CUE_CN));
G_STATIC_ASSERT (GST_MCVT_N_CUES == MCVT_N_CUES);

GstMcvtState
mcvt_state_of_result (const McvtResult *r, const McvtParams *p)
{
  if (r->lost)
    return GST_MCVT_STATE_LOST;
  if (r->corrected)
    return GST_MCVT_STATE_CORRECTED;
  if (r->verified)
    return r->verify_score >= p->tau1 ? GST_MCVT_STATE_VERIFIED : GST_MCVT_STATE_DOUBTFUL;
  return r->gate == MCVT_GATE_PASS ? GST_MCVT_STATE_TRACKING : GST_MCVT_STATE_DOUBTFUL;
}

GstMcvtState
mcvt_state_follow (GstMcvtState state, McvtStateRun *run, guint lost_after)
{
  if (state == GST_MCVT_STATE_DOUBTFUL) {
    if (run->doubtful < G_MAXUINT)
      run->doubtful++;
    if (lost_after > 0 && run->doubtful >= lost_after)
      run->lost = TRUE;
    return run->lost ? GST_MCVT_STATE_LOST : state;
  }
  run->doubtful = 0;
  if (state == GST_MCVT_STATE_LOST) {
    run->lost = TRUE;
    return state;
  }
  if (run->lost) {
    run->lost = FALSE;
    return GST_MCVT_STATE_REACQUIRED;
  }
  return state;
}

static GstMcvtBox
box_of (const McvtBox *b)
{
  return (GstMcvtBox) { b->x, b->y, b->width, b->height };
}

void
mcvt_state_fill_meta (GstMcvtMeta *m, const McvtResult *r)
{
  m->box = box_of (&r->box);
  m->predicted = box_of (&r->predicted);
  m->correction = box_of (&r->correction);
  m->gate_passed = r->gate == MCVT_GATE_PASS;
  m->cues = (GstMcvtCues) (r->cues & GST_MCVT_CUES_ALL);
  for (int c = 0; c < MCVT_N_CUES; c++) {
    m->islr[c] = r->islr[c];
    m->peak[c] = r->peak[c];
  }
  m->verified = r->verified;
  m->corrected = r->corrected;
  m->verify_score = r->verify_score;
  m->correct_score = r->correct_score;
}

void
mcvt_state_attach (GstElement *element, GstBuffer *buf, const GstMcvtMeta *meta,
    gint width, gint height, gboolean lost_roi, McvtStateRun *run)
{
  GstVideoRegionOfInterestMeta *roi G_GNUC_UNUSED;  /* read by the analytics metas only */
  const GstMcvtMeta *added = gst_buffer_add_mcvt_meta_from (buf, meta);

  /* A consumer that follows any ROI (a gimbal) may want no box at all
   * rather than a held one. */
  if (meta->state == GST_MCVT_STATE_LOST && !lost_roi)
    return;
  roi = gst_mcvt_meta_add_roi (buf, added, width, height);
#ifdef HAVE_GST_ANALYTICS
  if (!mcvt_analytics_add (buf, roi, meta, &run->first_seen))
    GST_WARNING_OBJECT (element, "the analytics metas were not attached");
#endif
}

void
mcvt_state_post (GstElement *element, GstMcvtState *posted, GstMcvtState state,
    guint track_id, guint64 frame, GstClockTime pts, gdouble confidence,
    const GstMcvtBox *box)
{
  GValue array = G_VALUE_INIT;
  GstStructure *s;

  if (state == *posted)
    return;
  *posted = state;
  mcvt_box_to_value (box, &array);
  s = gst_structure_new ("mcvt-state", "state", GST_TYPE_MCVT_STATE, state,
      "track-id", G_TYPE_UINT, track_id, "frame", G_TYPE_UINT64, frame,
      "pts", G_TYPE_UINT64, pts, "confidence", G_TYPE_DOUBLE, confidence, NULL);
  gst_structure_take_value (s, "box", &array);
  gst_element_post_message (element, gst_message_new_element (GST_OBJECT (element), s));
}

GParamSpec *
mcvt_state_param_lost_roi (void)
{
  return g_param_spec_boolean ("lost-roi", "ROI meta on lost frames",
      "Attach the region-of-interest meta (and the analytics metas) on lost frames "
      "too, with the held box (its \"mcvt-track\" params say lost); FALSE: lost "
      "frames carry only GstMcvtMeta", TRUE,
      G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
}

GParamSpec *
mcvt_state_param_gate (guint index)
{
  static const gchar *const names[3] = { "gate-g1", "gate-g2", "gate-g3" };
  static const gchar *const nicks[3] = { "Gate G1", "Gate G2", "Gate G3" };
  static const gchar *const blurbs[3] = {
    "The ISLR gate fails when all cues' ISLRs (dB, 2-D form) are below this "
        "(read when the pipeline starts)",
    "... or when two cues' ISLRs (dB) are below this",
    "... or when one cue's ISLR (dB) is below this",
  };
  gdouble defaults[3];

  g_return_val_if_fail (index < 3, NULL);
  mcvt_state_default_gate (defaults);
  return g_param_spec_double (names[index], nicks[index], blurbs[index], -100, 100,
      defaults[index], G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY);
}

void
mcvt_state_default_gate (gdouble gate[3])
{
  McvtParams defaults;

  mcvt_params_init (&defaults);
  gate[0] = defaults.gate_g1;
  gate[1] = defaults.gate_g2;
  gate[2] = defaults.gate_g3;
}

void
mcvt_state_fill_init (GstMcvtMeta *meta, const GstMcvtBox *box, McvtStateRun *run)
{
  *run = (McvtStateRun) { 0 };
  meta->initialised = TRUE;
  meta->state = GST_MCVT_STATE_TRACKING;
  meta->confidence = 1.0;
  meta->gate_passed = TRUE;
  meta->box = meta->predicted = *box;
}

void
mcvt_state_fill_tracked (GstMcvtMeta *meta, const McvtResult *result,
    const McvtParams *params, McvtStateRun *run, guint lost_after)
{
  mcvt_state_fill_meta (meta, result);
  meta->confidence = result->confidence;
  meta->state = mcvt_state_follow (mcvt_state_of_result (result, params), run, lost_after);
}
