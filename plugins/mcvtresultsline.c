/* OTB and JSON lines from a buffer's metas. */
#include "mcvtresultsline.h"

#include <math.h>

#include "mcvtbox.h"
#include "mcvtcapturetime.h"

static const gchar *cue_names[GST_MCVT_N_CUES] = { "hog", "gray", "cn" };

/* @buffer's GstMcvtMeta of @track (MCVT_RESULTS_ANY_TRACK: the first). */
static const GstMcvtMeta *
meta_of_track (GstBuffer *buffer, gint64 track)
{
  gpointer state = NULL;
  GstMeta *m;

  while ((m = gst_buffer_iterate_meta_filtered (buffer, &state, GST_MCVT_META_API_TYPE)))
    if (track == MCVT_RESULTS_ANY_TRACK || ((GstMcvtMeta *) m)->track_id == track)
      return (GstMcvtMeta *) m;
  return NULL;
}

McvtResultsSource
mcvt_results_source (GstBuffer *buffer, gint64 track)
{
  McvtResultsSource src = { meta_of_track (buffer, track), NULL };

  /* a region of interest stands for the track only when any track will do */
  if (!src.meta && track == MCVT_RESULTS_ANY_TRACK)
    src.roi = gst_buffer_get_video_region_of_interest_meta (buffer);
  return src;
}

void
mcvt_results_append_otb (GString *s, const McvtResultsSource *src)
{
  const GstVideoRegionOfInterestMeta *roi = src->roi;
  GstMcvtBox box;

  if (src->meta)
    box = src->meta->box;
  else if (roi)
    box = (GstMcvtBox) { roi->x, roi->y, roi->w, roi->h };
  mcvt_box_append (s, src->meta || roi ? &box : NULL);
  g_string_append_c (s, '\n');
}

/* JSON has no NaN: a number or null. */
static void
json_number (GString *s, gdouble v)
{
  if (isfinite (v))
    mcvt_box_append_number (s, v);
  else
    g_string_append (s, "null");
}

static void
json_string (GString *s, const gchar *text)
{
  g_string_append_c (s, '"');
  for (const guchar *p = (const guchar *) text; *p; p++) {
    if (*p == '"' || *p == '\\')
      g_string_append_printf (s, "\\%c", *p);
    else if (*p < 0x20)
      g_string_append_printf (s, "\\u%04x", *p);
    else
      g_string_append_c (s, *p);
  }
  g_string_append_c (s, '"');
}

static void
json_box (GString *s, const gchar *key, const GstMcvtBox *b)
{
  g_string_append_printf (s, ",\"%s\":[", key);
  json_number (s, b->x);
  g_string_append_c (s, ',');
  json_number (s, b->y);
  g_string_append_c (s, ',');
  json_number (s, b->width);
  g_string_append_c (s, ',');
  json_number (s, b->height);
  g_string_append_c (s, ']');
}

static void
json_per_cue (GString *s, const gchar *key, const GstMcvtMeta *m, const gdouble *v)
{
  const gchar *sep = "";

  g_string_append_printf (s, ",\"%s\":{", key);
  for (int c = 0; c < GST_MCVT_N_CUES; c++) {
    if (!(m->cues & (1u << c)))
      continue;
    g_string_append_printf (s, "%s\"%s\":", sep, cue_names[c]);
    json_number (s, v[c]);
    sep = ",";
  }
  g_string_append_c (s, '}');
}

static void
json_key_number (GString *s, const gchar *key, gdouble v)
{
  g_string_append_printf (s, ",\"%s\":", key);
  json_number (s, v);
}

static void
json_track (GString *s, const GstMcvtMeta *m)
{
  g_string_append_printf (s, ",\"track-id\":%u,\"state\":\"%s\",\"initialised\":%s",
      m->track_id, gst_mcvt_state_get_name (m->state), m->initialised ? "true" : "false");
  json_key_number (s, "confidence", m->confidence);
  json_box (s, "box", &m->box);
  json_box (s, "predicted", &m->predicted);
  g_string_append_printf (s, ",\"gate\":\"%s\"", m->gate_passed ? "pass" : "fail");
  json_per_cue (s, "islr", m, m->islr);
  json_per_cue (s, "peak", m, m->peak);
  g_string_append_printf (s, ",\"verified\":%s,\"corrected\":%s",
      m->verified ? "true" : "false", m->corrected ? "true" : "false");
  json_key_number (s, "verify-score", m->verify_score);
  json_key_number (s, "correct-score", m->correct_score);
  /* The candidate exists only when a correction was searched. */
  if (isfinite (m->correct_score))
    json_box (s, "correction", &m->correction);
}

void
mcvt_results_append_json (GString *s, GstBuffer *buffer, guint64 frame,
    const McvtResultsSource *src)
{
  const GstMcvtMeta *meta = src->meta;
  const GstVideoRegionOfInterestMeta *roi = src->roi;
  guint64 capture_us;

  g_string_append_printf (s, "{\"frame\":%" G_GUINT64_FORMAT, frame);
  if (GST_BUFFER_PTS_IS_VALID (buffer))
    g_string_append_printf (s, ",\"pts\":%" G_GUINT64_FORMAT, GST_BUFFER_PTS (buffer));
  else
    g_string_append (s, ",\"pts\":null");
  /* the frame's name in a target selection (mcvtselect, mcvtklvdec) */
  if (mcvt_capture_time_get (buffer, &capture_us))
    g_string_append_printf (s, ",\"capture-time\":%" G_GUINT64_FORMAT, capture_us);
  if (meta) {
    json_track (s, meta);
  } else if (roi) {
    GstMcvtBox b = { roi->x, roi->y, roi->w, roi->h };
    g_string_append (s, ",\"state\":null,\"roi-type\":");
    json_string (s, roi->roi_type ? g_quark_to_string (roi->roi_type) : "");
    g_string_append_printf (s, ",\"id\":%d", roi->id);
    json_box (s, "box", &b);
  } else {
    g_string_append (s, ",\"state\":null,\"box\":null");
  }
  g_string_append (s, "}\n");
}

void
mcvt_results_append_otb_missing (GString *s)
{
  mcvt_box_append (s, NULL);
  g_string_append_c (s, '\n');
}

void
mcvt_results_append_json_missing (GString *s, guint64 frame, GstClockTime pts)
{
  g_string_append_printf (s, "{\"frame\":%" G_GUINT64_FORMAT, frame);
  if (GST_CLOCK_TIME_IS_VALID (pts))
    g_string_append_printf (s, ",\"pts\":%" G_GUINT64_FORMAT, pts);
  else
    g_string_append (s, ",\"pts\":null");
  g_string_append (s, ",\"state\":\"missing\",\"box\":null}\n");
}
