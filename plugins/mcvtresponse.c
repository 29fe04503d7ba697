/* The fused map, centred, reduced and normalised for display. */
#include "mcvtresponse.h"

/* The centred position of periodic index @i on an axis of @n: the inverse
 * of the wrapped offset of mcvt.h, shifted by (n - 1) / 2 (fftshift in the
 * library's convention). */
static gint
centred (gint i, gint n)
{
  return (i + (n - 1) / 2) % n;
}

/* Each output pixel the maximum of the @f x @f block of centred input
 * pixels it covers. */
static void
pool_centred (const float *map, gint w, gint h, gint f, GstMcvtResponseMeta *m)
{
  for (guint i = 0; i < m->width * m->height; i++)
    m->map[i] = -G_MAXFLOAT;
  for (gint r = 0; r < h; r++) {
    gfloat *row = m->map + (gsize) (centred (r, h) / f) * m->width;
    const float *src = map + (gsize) r * w;

    for (gint c = 0; c < w; c++) {
      gfloat *out = row + centred (c, w) / f;
      if (src[c] > *out)
        *out = src[c];
    }
  }
}

/* To 0..1 from the map's own minimum and peak: the fused values are
 * products of softmaxes, tiny and of no absolute meaning. A flat map is 0. */
static void
normalise (gfloat *map, gsize n)
{
  gfloat lo = map[0], hi = map[0];

  for (gsize i = 1; i < n; i++) {
    lo = MIN (lo, map[i]);
    hi = MAX (hi, map[i]);
  }
  for (gsize i = 0; i < n; i++)
    map[i] = hi > lo ? (map[i] - lo) / (hi - lo) : 0.f;
}

GstMcvtResponseMeta *
mcvt_response_attach (GstBuffer *buffer, guint track_id, const McvtTracker *tracker)
{
  gint w, h, f;
  const float *map = mcvt_tracker_fused_map (tracker, &w, &h);
  GstMcvtResponseMeta *m;

  if (!map)
    return NULL;
  f = (MAX (w, h) + GST_MCVT_RESPONSE_MAX_SIDE - 1) / GST_MCVT_RESPONSE_MAX_SIDE;
  m = gst_buffer_add_mcvt_response_meta (buffer, track_id, (w + f - 1) / f, (h + f - 1) / f);
  if (!m)
    return NULL;
  m->centre_x = (guint) (centred (0, w) / f);
  m->centre_y = (guint) (centred (0, h) / f);
  pool_centred (map, w, h, f, m);
  normalise (m->map, (gsize) m->width * m->height);
  return m;
}

GParamSpec *
mcvt_response_param_response_map (void)
{
  return g_param_spec_boolean ("response-map", "Response map",
      "Attach to every tracked frame (after the first of a track) a GstMcvtResponseMeta: "
      "the fused response map, centred, at most 64 x 64, 0..1 (for mcvtoverlay "
      "show-response)", MCVT_RESPONSE_MAP_DEFAULT,
      G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
}
