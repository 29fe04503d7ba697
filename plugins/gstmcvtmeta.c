/* GstMcvtMeta and GstMcvtResponseMeta: registration, transforms and the ROI
 * mirror. */
#include "gstmcvtmeta.h"

#include <math.h>
#include <string.h>

/* In the enum's order, so that a state indexes its own entry. */
static const GEnumValue state_values[] = {
  {GST_MCVT_STATE_NOT_INITIALISED, "No track", "not-initialised"},
  {GST_MCVT_STATE_TRACKING, "Tracking: the ISLR gate passed", "tracking"},
  {GST_MCVT_STATE_DOUBTFUL, "Doubtful: the gate failed, nothing confirmed the box",
      "doubtful"},
  {GST_MCVT_STATE_VERIFIED, "Verified by the Siamese network", "verified"},
  {GST_MCVT_STATE_CORRECTED, "Corrected by the Siamese network", "corrected"},
  {GST_MCVT_STATE_LOST, "Lost: doubtful for lost-after frames in a row, or the verifier "
        "found the target hidden", "lost"},
  {GST_MCVT_STATE_REACQUIRED, "Re-acquired: the first confirmed frame after lost",
        "re-acquired"},
  {0, NULL, NULL},
};

GType
gst_mcvt_state_get_type (void)
{
  static GType type = 0;

  if (g_once_init_enter (&type))
    g_once_init_leave (&type, g_enum_register_static ("GstMcvtState", state_values));
  return type;
}

/* Per frame (results, overlay text): a table lookup, not the enum class. */
const gchar *
gst_mcvt_state_get_name (GstMcvtState state)
{
  if ((guint) state < G_N_ELEMENTS (state_values) - 1 && state_values[state].value == (gint) state)
    return state_values[state].value_nick;
  return "unknown";
}

GType
gst_mcvt_cues_get_type (void)
{
  static const GFlagsValue values[] = {
    {GST_MCVT_CUE_HOG, "fHOG (31 channels, PCA to 18)", "hog"},
    {GST_MCVT_CUE_GRAY, "Grayscale", "gray"},
    {GST_MCVT_CUE_CN, "Color Names (10 channels, PCA to 2)", "cn"},
    {0, NULL, NULL},
  };
  static GType type = 0;

  if (g_once_init_enter (&type))
    g_once_init_leave (&type, g_flags_register_static ("GstMcvtCues", values));
  return type;
}

/* ------------------------------------------------------------------- meta */

/* The tags of GstVideoRegionOfInterestMeta: the boxes depend on the
 * frame's size and orientation, so elements that change either drop the
 * meta or (videoscale) transform it. */
static const gchar *meta_tags[] = { GST_META_TAG_VIDEO_STR,
  GST_META_TAG_VIDEO_SIZE_STR, GST_META_TAG_VIDEO_ORIENTATION_STR, NULL
};

GType
gst_mcvt_meta_api_get_type (void)
{
  static GType type = 0;

  if (g_once_init_enter (&type))
    g_once_init_leave (&type, gst_meta_api_type_register ("GstMcvtMetaAPI", meta_tags));
  return type;
}

/* The fields after the GstMeta header, which belongs to the buffer. */
#define FIELDS(m) ((guint8 *) (m) + sizeof (GstMeta))
#define FIELDS_SIZE (sizeof (GstMcvtMeta) - sizeof (GstMeta))

void
gst_mcvt_meta_clear (GstMcvtMeta *m)
{
  memset (FIELDS (m), 0, FIELDS_SIZE);
  m->state = GST_MCVT_STATE_NOT_INITIALISED;
  m->confidence = NAN;
  m->verify_score = m->correct_score = NAN;
  for (int c = 0; c < GST_MCVT_N_CUES; c++)
    m->islr[c] = m->peak[c] = NAN;
}

static gboolean
gst_mcvt_meta_init (GstMeta *meta, gpointer params, GstBuffer *buffer)
{
  gst_mcvt_meta_clear ((GstMcvtMeta *) meta);
  return TRUE;
}

static void
scale_box (GstMcvtBox *b, gdouble sx, gdouble sy)
{
  b->x *= sx;
  b->width *= sx;
  b->y *= sy;
  b->height *= sy;
}

static gboolean
gst_mcvt_meta_transform (GstBuffer *dest, GstMeta *meta, GstBuffer *buffer,
    GQuark type, gpointer data)
{
  const GstMcvtMeta *src = (const GstMcvtMeta *) meta;
  GstMcvtMeta *out;

  if (GST_META_TRANSFORM_IS_COPY (type))
    return gst_buffer_add_mcvt_meta_from (dest, src) != NULL;
  if (GST_VIDEO_META_TRANSFORM_IS_SCALE (type)) {
    const GstVideoMetaTransform *t = data;
    gdouble sx = (gdouble) GST_VIDEO_INFO_WIDTH (t->out_info) / GST_VIDEO_INFO_WIDTH (t->in_info);
    gdouble sy = (gdouble) GST_VIDEO_INFO_HEIGHT (t->out_info) / GST_VIDEO_INFO_HEIGHT (t->in_info);

    out = gst_buffer_add_mcvt_meta_from (dest, src);
    scale_box (&out->box, sx, sy);
    scale_box (&out->predicted, sx, sy);
    scale_box (&out->correction, sx, sy);
    return TRUE;
  }
  /* Any other transform (a crop, a flip, ...) would leave the boxes wrong. */
  return FALSE;
}

const GstMetaInfo *
gst_mcvt_meta_get_info (void)
{
  static const GstMetaInfo *info = NULL;

  if (g_once_init_enter ((GstMetaInfo **) & info)) {
    const GstMetaInfo *i = gst_meta_register (GST_MCVT_META_API_TYPE, "GstMcvtMeta",
        sizeof (GstMcvtMeta), gst_mcvt_meta_init, NULL, gst_mcvt_meta_transform);
    g_once_init_leave ((GstMetaInfo **) & info, (GstMetaInfo *) i);
  }
  return info;
}

GstMcvtMeta *
gst_buffer_add_mcvt_meta (GstBuffer *buffer)
{
  g_return_val_if_fail (GST_IS_BUFFER (buffer), NULL);
  return (GstMcvtMeta *) gst_buffer_add_meta (buffer, GST_MCVT_META_INFO, NULL);
}

GstMcvtMeta *
gst_buffer_add_mcvt_meta_from (GstBuffer *buffer, const GstMcvtMeta *src)
{
  GstMcvtMeta *m = gst_buffer_add_mcvt_meta (buffer);

  if (m)
    memcpy (FIELDS (m), (const guint8 *) src + sizeof (GstMeta), FIELDS_SIZE);
  return m;
}

GstMcvtMeta *
gst_mcvt_buffer_get_meta (GstBuffer *buffer)
{
  g_return_val_if_fail (GST_IS_BUFFER (buffer), NULL);
  return gst_buffer_get_mcvt_meta (buffer);
}

/* ------------------------------------------------------- response meta */

GType
gst_mcvt_response_meta_api_get_type (void)
{
  static GType type = 0;

  /* GstMcvtMeta's tags, so that the map stays with the track's boxes. */
  if (g_once_init_enter (&type))
    g_once_init_leave (&type, gst_meta_api_type_register ("GstMcvtResponseMetaAPI",
            meta_tags));
  return type;
}

/* What gst_buffer_add_meta() hands the init function. */
typedef struct {
  guint track_id, width, height;
} ResponseParams;

static gboolean
gst_mcvt_response_meta_init (GstMeta *meta, gpointer params, GstBuffer *buffer)
{
  GstMcvtResponseMeta *m = (GstMcvtResponseMeta *) meta;
  const ResponseParams *p = params;

  /* A meta added without our parameters (gst_buffer_add_meta() by hand)
   * would have no map to give it: refuse it. */
  if (!p)
    return FALSE;
  m->track_id = p->track_id;
  m->width = p->width;
  m->height = p->height;
  m->centre_x = m->centre_y = 0;
  m->map = g_new0 (gfloat, (gsize) p->width * p->height);
  return TRUE;
}

static void
gst_mcvt_response_meta_free (GstMeta *meta, GstBuffer *buffer)
{
  GstMcvtResponseMeta *m = (GstMcvtResponseMeta *) meta;

  g_free (m->map);
  m->map = NULL;
}

static gboolean
gst_mcvt_response_meta_transform (GstBuffer *dest, GstMeta *meta, GstBuffer *buffer,
    GQuark type, gpointer data)
{
  const GstMcvtResponseMeta *src = (const GstMcvtResponseMeta *) meta;
  GstMcvtResponseMeta *out;

  /* The map is in the search patch's pixels: a scaled frame leaves it as
   * it is. Any other transform (a crop, a flip) drops it with the boxes. */
  if (!GST_META_TRANSFORM_IS_COPY (type) && !GST_VIDEO_META_TRANSFORM_IS_SCALE (type))
    return FALSE;
  out = gst_buffer_add_mcvt_response_meta (dest, src->track_id, src->width, src->height);
  if (!out)
    return FALSE;
  out->centre_x = src->centre_x;
  out->centre_y = src->centre_y;
  memcpy (out->map, src->map, sizeof (gfloat) * src->width * src->height);
  return TRUE;
}

const GstMetaInfo *
gst_mcvt_response_meta_get_info (void)
{
  static const GstMetaInfo *info = NULL;

  if (g_once_init_enter ((GstMetaInfo **) & info)) {
    const GstMetaInfo *i = gst_meta_register (GST_MCVT_RESPONSE_META_API_TYPE,
        "GstMcvtResponseMeta", sizeof (GstMcvtResponseMeta), gst_mcvt_response_meta_init,
        gst_mcvt_response_meta_free, gst_mcvt_response_meta_transform);
    g_once_init_leave ((GstMetaInfo **) & info, (GstMetaInfo *) i);
  }
  return info;
}

GstMcvtResponseMeta *
gst_buffer_add_mcvt_response_meta (GstBuffer *buffer, guint track_id, guint width,
    guint height)
{
  ResponseParams params = { track_id, width, height };

  g_return_val_if_fail (GST_IS_BUFFER (buffer), NULL);
  g_return_val_if_fail (width >= 1 && width <= GST_MCVT_RESPONSE_MAX_SIDE, NULL);
  g_return_val_if_fail (height >= 1 && height <= GST_MCVT_RESPONSE_MAX_SIDE, NULL);
  return (GstMcvtResponseMeta *) gst_buffer_add_meta (buffer, GST_MCVT_RESPONSE_META_INFO,
      &params);
}

/* ------------------------------------------------------------ ROI mirror */

GstVideoRegionOfInterestMeta *
gst_mcvt_meta_add_roi (GstBuffer *buffer, const GstMcvtMeta *meta, gint width,
    gint height)
{
  const GstMcvtBox *b = &meta->box;
  gdouble x0, y0, x1, y1;
  GstVideoRegionOfInterestMeta *roi;

  if (!isfinite (b->x) || !isfinite (b->y) || !isfinite (b->width) || !isfinite (b->height))
    return NULL;
  /* ROI coordinates are unsigned: clip to the frame, round the corners. */
  x0 = CLAMP (round (b->x), 0, width);
  y0 = CLAMP (round (b->y), 0, height);
  x1 = CLAMP (round (b->x + b->width), 0, width);
  y1 = CLAMP (round (b->y + b->height), 0, height);
  if (x1 <= x0 || y1 <= y0)
    return NULL;
  roi = gst_buffer_add_video_region_of_interest_meta (buffer, GST_MCVT_ROI_TYPE,
      (guint) x0, (guint) y0, (guint) (x1 - x0), (guint) (y1 - y0));
  roi->id = (gint) meta->track_id;
  /* A consumer that reads only the ROI meta (a gimbal follower) must tell a
   * held box of a lost target from a tracked one. */
  gst_video_region_of_interest_meta_add_param (roi, gst_structure_new (GST_MCVT_ROI_PARAMS,
          "state", G_TYPE_STRING, gst_mcvt_state_get_name (meta->state),
          "confidence", G_TYPE_DOUBLE, meta->confidence,
          "lost", G_TYPE_BOOLEAN, meta->state == GST_MCVT_STATE_LOST, NULL));
  return roi;
}

gboolean
gst_mcvt_meta_roi_is_mirror (GstBuffer *buffer,
    const GstVideoRegionOfInterestMeta *roi)
{
  gpointer state = NULL;
  GstMeta *m;

  if (roi->roi_type != g_quark_from_static_string (GST_MCVT_ROI_TYPE))
    return FALSE;
  while ((m = gst_buffer_iterate_meta_filtered (buffer, &state, GST_MCVT_META_API_TYPE)))
    if ((gint) ((GstMcvtMeta *) m)->track_id == roi->id)
      return TRUE;
  return FALSE;
}
