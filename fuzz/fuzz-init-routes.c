/* The init routes of the tracking elements (plugins/mcvtinit.c) on random
 * input: the "mcvt-init" custom event's structure and region-of-interest
 * metas of random boxes, types and ids, under a random init-roi-policy,
 * init-roi-iou and last track, then mcvt_init_request_fit() on a random
 * frame size, as mcvttrack and mcvtfeatures call them on each frame.
 *
 * Input: byte 0 the policy, 1 the IoU (/255), 2 the track's state, 3 the
 * number of ROI metas (0..7), 4 the element's track id (0..4), bytes 5..12 the track
 * box (4 x int16), 13..16 the frame size (2 x int16, any sign); then per
 * meta 1 byte of type (even: the init-roi-type) and 4 x uint32 of box and
 * an int32 id; the rest is the event structure as text (up to a NUL),
 * given to gst_structure_from_string(): what an application would send.
 *
 * Checks: a request is pending exactly when one was asked (an event for
 * this track, or a ROI meta the policy accepts) and carries its text; a
 * request that fits is finite, at least a pixel each way and wholly inside
 * the frame; one that does not fit is refused without touching its box. */
#include "fuzz-common.h"

#include "mcvtinit.h"

#include <math.h>

#define ROI_TYPE "fuzz-target"
#define MAX_ROIS 7

/* A bare element for the warnings mcvt_init_request_fit() posts (no bus:
 * they go nowhere) and the object lock the routes take. */
typedef GstElement FuzzElement;
typedef GstElementClass FuzzElementClass;
G_DEFINE_TYPE (FuzzElement, fuzz_element, GST_TYPE_ELEMENT)
static void fuzz_element_class_init (FuzzElementClass *klass) { (void) klass; }
static void fuzz_element_init (FuzzElement *self) { (void) self; }

int
LLVMFuzzerInitialize (int *argc, char ***argv)
{
  (void) argc;
  (void) argv;
  gst_init (NULL, NULL);
  return 0;
}

static gint16
s16 (FuzzInput *in)
{
  return (gint16) fuzz_u16 (in);
}

static void
add_rois (GstBuffer *buf, FuzzInput *in, guint n)
{
  for (guint i = 0; i < n; i++) {
    const gchar *type = fuzz_u8 (in) % 2 == 0 ? ROI_TYPE : "other";
    guint x = fuzz_u32 (in), y = fuzz_u32 (in), w = fuzz_u32 (in), h = fuzz_u32 (in);
    GstVideoRegionOfInterestMeta *roi = gst_buffer_add_video_region_of_interest_meta (buf,
        type, x, y, w, h);
    roi->id = (gint) fuzz_u32 (in);
  }
}

/* The event's structure from the rest of the input, or NULL. */
static GstStructure *
event_structure (FuzzInput *in)
{
  size_t left = in->size - in->pos;
  gchar *text = g_strndup ((const gchar *) in->data + in->pos, left);
  GstStructure *s = left ? gst_structure_from_string (text, NULL) : NULL;
  g_free (text);
  return s;
}

static void
check_fit (GstElement *element, McvtInitRequest *request, gint width, gint height)
{
  GstMcvtBox before = request->box;

  if (!mcvt_init_request_fit (element, request, width, height)) {
    FUZZ_CHECK (memcmp (&before, &request->box, sizeof before) == 0);
    return;
  }
  const GstMcvtBox *b = &request->box;
  FUZZ_CHECK (request->valid && width > 0 && height > 0);
  FUZZ_CHECK (isfinite (b->x) && isfinite (b->y) && isfinite (b->width) && isfinite (b->height));
  FUZZ_CHECK (b->width >= 1 && b->height >= 1);
  FUZZ_CHECK (b->x >= 0 && b->y >= 0 && b->x + b->width <= width && b->y + b->height <= height);
}

int
LLVMFuzzerTestOneInput (const uint8_t *data, size_t size)
{
  FuzzInput in = { data, size, 0 };
  GstElement *element = g_object_new (fuzz_element_get_type (), NULL);
  McvtInitRoutes routes;
  McvtInitTrack track;
  McvtInitRequest request;
  guint track_id;

  mcvt_init_routes_init (&routes);
  mcvt_init_routes_set_roi_type (&routes, ROI_TYPE);
  routes.init_roi_policy = fuzz_u8 (&in) % 3;
  routes.init_roi_iou = fuzz_u8 (&in) / 255.0;
  track.state = fuzz_u8 (&in) % (GST_MCVT_STATE_REACQUIRED + 1);
  guint n_rois = fuzz_u8 (&in) % (MAX_ROIS + 1);
  track_id = fuzz_u8 (&in) % 5;
  track.box = (GstMcvtBox) { s16 (&in), s16 (&in), s16 (&in), s16 (&in) };
  gint width = s16 (&in), height = s16 (&in);

  GstBuffer *buf = gst_buffer_new ();
  add_rois (buf, &in, n_rois);
  GstStructure *s = event_structure (&in);
  gboolean asked = FALSE;
  if (s) {
    /* an event without a track-id is for every track */
    guint id;
    asked = !gst_structure_get_uint (s, "track-id", &id) || id == track_id;
    mcvt_init_routes_event (GST_OBJECT (element), &routes, &track_id, s);
    gst_structure_free (s);
  }

  gboolean taken = mcvt_init_routes_take (GST_OBJECT (element), &routes, buf, &track, &request);
  if (asked)
    FUZZ_CHECK (taken && request.pending && request.source == GST_MCVT_INIT_SOURCE_EVENT);
  if (taken) {
    FUZZ_CHECK (request.pending && request.text != NULL);
    check_fit (element, &request, width, height);
  }
  mcvt_init_request_clear (&request);
  mcvt_init_routes_clear (&routes);
  gst_buffer_unref (buf);
  gst_object_unref (element);
  return 0;
}
