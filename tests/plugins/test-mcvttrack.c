/* mcvttrack on real frames of boat5 (decoded by jpegdec): caps, metas,
 * the same boxes as libmcvt run directly, the four re-initialisation
 * routes, flush, a size change, and clean failures. */
#include "test-plugins-common.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <glib/gstdio.h>

#include "gstmcvtmeta.h"
#include "mcvt.h"

#define N_FRAMES 30

/* A box away from the boat, on open water, for the re-init tests. */
static const gdouble new_box[4] = { 100, 500, 150, 100 };

static GstHarness *
harness (const gchar *properties, GstCaps *caps)
{
  gchar *desc = g_strdup_printf ("mcvttrack name=t %s", properties);
  GstHarness *h = gst_harness_new_parse (desc);

  g_free (desc);
  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  return h;
}

static GstElement *
tracker_of (GstHarness *h)
{
  GstElement *t = gst_bin_get_by_name (GST_BIN (h->element), "t");
  gst_object_unref (t);         /* the bin keeps it */
  return t;
}

static gchar *
gt_text (guint index)
{
  gdouble gt[4];
  tp_groundtruth (TP_SEQUENCE, index, gt);
  return tp_box_text (gt[0], gt[1], gt[2], gt[3]);
}

static GstBuffer *
push_pull (GstHarness *h, GstBuffer *in)
{
  fail_unless_equals_int (gst_harness_push (h, gst_buffer_ref (in)), GST_FLOW_OK);
  return gst_harness_pull (h);
}

static void
box_of (const GstMcvtMeta *m, gdouble b[4])
{
  b[0] = m->box.x;
  b[1] = m->box.y;
  b[2] = m->box.width;
  b[3] = m->box.height;
}

/* ----------------------------------------------------------- caps, metas */

/* The boxes mcvttrack gives on the first @n frames of boat5 converted by
 * videoconvert to @format, which must be what the element negotiated. */
static void
track_in_format (const gchar *format, guint n, gdouble (*boxes)[4])
{
  GstCaps *caps, *negotiated;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, n, format, 0, 0, &caps);
  gchar *init = gt_text (1), *props = g_strdup_printf ("init-box=%s", init);
  GstHarness *h = harness (props, caps);

  for (guint i = 0; i < frames->len; i++) {
    GstBuffer *out = push_pull (h, frames->pdata[i]);
    GstMcvtMeta *m = gst_buffer_get_mcvt_meta (out);

    fail_unless (m != NULL, "%s frame %u: no GstMcvtMeta", format, i);
    box_of (m, boxes[i]);
    gst_buffer_unref (out);
  }
  negotiated = gst_pad_get_current_caps (h->sinkpad);
  fail_unless_equals_string (gst_structure_get_string (gst_caps_get_structure (negotiated,
              0), "format"), format);
  gst_caps_unref (negotiated);
  gst_harness_teardown (h);
  g_free (props);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}

/* Every format the element takes, on the same boat5 frames converted by
 * videoconvert from jpegdec's I420: boxes near the ground truth and near
 * I420's, as near as the conversion leaves the pixels. NV12, YUY2 and UYVY
 * carry I420's luma and chroma bytes (on 1.22 videoconvert repeats each
 * chroma row for 4:2:2, and the boxes came out those of I420: 0.00 px,
 * equal widths); RGB gets the colour videoconvert computes, chroma
 * upsampled by its own filter and rounded to bytes (3.83 px, widths 1.0612
 * apart: three of the scale filter's 2 % steps); GRAY8 keeps the luma
 * alone, Colour-Names sees shades of grey (6.44 px, 1.0404, on a boat of
 * 188 x 130 px). The bounds leave room for about a step more. */
GST_START_TEST (test_caps_all_formats)
{
  static const struct {
    const gchar *format;
    gdouble centre, size;   /* px from I420's centre; ratio of widths */
  } formats[] = {
    { "NV12", 2, 1.0405 }, { "YUY2", 2, 1.0405 }, { "UYVY", 2, 1.0405 },
    { "RGB", 6, 1.0825 }, { "BGR", 6, 1.0825 }, { "RGBx", 6, 1.0825 }, { "BGRx", 6, 1.0825 },
    { "GRAY8", 10, 1.0613 },
  };
  gdouble i420[N_FRAMES][4], other[N_FRAMES][4];

  track_in_format ("I420", N_FRAMES, i420);
  for (guint f = 0; f < G_N_ELEMENTS (formats); f++) {
    gdouble centre = 0, size = 1;

    track_in_format (formats[f].format, N_FRAMES, other);
    for (guint i = 0; i < N_FRAMES; i++) {
      const gdouble *a = i420[i], *b = other[i];
      gdouble gt[4];

      centre = MAX (centre, hypot (a[0] + a[2] / 2 - b[0] - b[2] / 2,
              a[1] + a[3] / 2 - b[1] - b[3] / 2));
      size = MAX (size, MAX (a[2] / b[2], b[2] / a[2]));
      tp_groundtruth (TP_SEQUENCE, i + 1, gt);
      fail_unless (tp_iou (b, gt) > 0.6, "%s frame %u: IoU %g", formats[f].format, i,
          tp_iou (b, gt));
    }
    printf ("boat5 frames 1-%d in %s: centres at most %.2f px from I420's, widths within "
        "%.4f\n", N_FRAMES, formats[f].format, centre, size);
    fail_unless (centre <= formats[f].centre && size <= formats[f].size,
        "%s: %.2f px, widths %.4f from I420's", formats[f].format, centre, size);
  }
}
GST_END_TEST;

/* Every tracked frame: GstMcvtMeta and its ROI mirror, near the ground
 * truth, one mcvt-init message on the frame the track starts on and one
 * state message per state change. */
GST_START_TEST (test_metas_on_real_sequence)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, N_FRAMES, NULL, 0, 0, &caps);
  gchar *init = gt_text (1), *props = g_strdup_printf ("init-box=%s track-id=7", init);
  GstHarness *h = harness (props, caps);
  GstBus *bus = tp_watch (h->element);
  GstMcvtState states[N_FRAMES];
  guint changes = 0;
  GPtrArray *messages;
  gdouble b0[4];

  for (guint i = 0; i < N_FRAMES; i++) {
    GstBuffer *out = push_pull (h, frames->pdata[i]);
    GstMcvtMeta *m = gst_buffer_get_mcvt_meta (out);
    GstVideoRegionOfInterestMeta *roi = gst_buffer_get_video_region_of_interest_meta (out);
    gdouble gt[4], b[4];

    fail_unless (m != NULL && roi != NULL, "frame %u: metas missing", i);
    fail_unless_equals_int (m->track_id, 7);
    fail_unless_equals_uint64 (m->frame, i);
    fail_unless_equals_int (m->initialised, i == 0);
    fail_unless_equals_string (g_quark_to_string (roi->roi_type), "mcvt");
    fail_unless_equals_int (roi->id, 7);
    fail_unless (fabs (roi->x - m->box.x) <= 0.5 && fabs (roi->w - m->box.width) <= 1.0);
    tp_groundtruth (TP_SEQUENCE, i + 1, gt);
    box_of (m, b);
    fail_unless (tp_iou (b, gt) > 0.6, "frame %u: IoU %g with the ground truth", i,
        tp_iou (b, gt));
    fail_unless (m->confidence >= 0 && m->confidence <= 1);
    if (i > 0) {
      fail_unless_equals_int (m->confidence >= 0.5, m->gate_passed);
      fail_unless (m->state == (m->gate_passed ? GST_MCVT_STATE_TRACKING
              : GST_MCVT_STATE_DOUBTFUL) || m->state == GST_MCVT_STATE_LOST
          || (m->state == GST_MCVT_STATE_REACQUIRED && states[i - 1] == GST_MCVT_STATE_LOST));
      fail_unless (isfinite (m->islr[0]) && isfinite (m->islr[1]) && isfinite (m->islr[2]));
    }
    fail_if (m->verified);      /* the verifier is off */
    states[i] = m->state;
    changes += i == 0 || states[i] != states[i - 1];
    gst_buffer_unref (out);
  }

  /* The messages: the start's mcvt-init first, then exactly one
   * mcvt-state per change, carrying that frame's state. */
  messages = tp_pop_element_messages (bus);
  fail_unless_equals_int (messages->len, 1 + changes);
  tp_check_control_message (messages->pdata[0], GST_OBJECT (tracker_of (h)), 7, 0, "property",
      b0);
  for (guint n = 0; n < changes; n++) {
    const GstStructure *s = gst_message_get_structure (messages->pdata[1 + n]);
    GstMcvtState state;
    guint64 frame;
    guint id;

    fail_unless (gst_structure_has_name (s, "mcvt-state"));
    fail_unless (gst_structure_get_enum (s, "state", GST_TYPE_MCVT_STATE, (gint *) & state));
    fail_unless (gst_structure_get_uint64 (s, "frame", &frame));
    fail_unless (gst_structure_get_uint (s, "track-id", &id));
    fail_unless_equals_int (id, 7);
    fail_unless (frame < N_FRAMES && states[frame] == state);
    fail_unless (frame == 0 || states[frame - 1] != state);
    fail_unless (gst_structure_has_field (s, "pts") && gst_structure_has_field (s, "box")
        && gst_structure_has_field (s, "confidence"));
  }
  g_ptr_array_unref (messages);

  gst_object_unref (bus);
  gst_harness_teardown (h);
  g_free (props);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* ------------------------------------------------- same as the library */

/* A tightly packed copy of @frame's planes (the test's own layout, not
 * the element's), seen as an McvtImage. */
static guint8 *
packed_copy (GstVideoFrame *frame, McvtImage *image)
{
  GstVideoFormat format = GST_VIDEO_FRAME_FORMAT (frame);
  gint w = GST_VIDEO_FRAME_WIDTH (frame), h = GST_VIDEO_FRAME_HEIGHT (frame);
  gsize size = 0, offset = 0;
  guint8 *data;

  for (guint p = 0; p < GST_VIDEO_FRAME_N_PLANES (frame); p++)
    size += (gsize) GST_VIDEO_FRAME_COMP_WIDTH (frame, p) * GST_VIDEO_FRAME_COMP_PSTRIDE (frame,
        p) * GST_VIDEO_FRAME_COMP_HEIGHT (frame, p);
  data = g_malloc (size);
  for (guint p = 0; p < GST_VIDEO_FRAME_N_PLANES (frame); p++) {
    gsize row = (gsize) GST_VIDEO_FRAME_COMP_WIDTH (frame, p) * GST_VIDEO_FRAME_COMP_PSTRIDE (frame, p);
    for (gint y = 0; y < GST_VIDEO_FRAME_COMP_HEIGHT (frame, p); y++, offset += row)
      memcpy (data + offset, (guint8 *) GST_VIDEO_FRAME_PLANE_DATA (frame, p)
          + (gsize) y * GST_VIDEO_FRAME_PLANE_STRIDE (frame, p), row);
  }
  if (format == GST_VIDEO_FORMAT_I420)
    fail_unless (mcvt_image_init_planar (image, MCVT_FORMAT_I420, w, h, data) == MCVT_OK);
  else if (format == GST_VIDEO_FORMAT_RGB)
    fail_unless (mcvt_image_init_packed (image, MCVT_FORMAT_RGB, w, h, data, 3 * w) == MCVT_OK);
  else
    fail ("no packed copy for this format");
  return data;
}

/* The boxes libmcvt gives run directly on @frames, one line each: on the
 * frames' own memory, or on tightly packed copies (@copy). */
static GString *
library_boxes (GPtrArray *frames, GstCaps *caps, const gdouble init[4], gboolean copy)
{
  GString *lines = g_string_new (NULL);
  McvtParams params;
  McvtError error = { 0 };
  McvtTracker *t;
  GstVideoInfo info;

  mcvt_params_init (&params);
  t = mcvt_tracker_new (&params, &error);
  fail_unless (t != NULL, "%s", error.message);
  fail_unless (gst_video_info_from_caps (&info, caps));
  for (guint i = 0; i < frames->len; i++) {
    GstVideoFrame frame;
    McvtImage image;
    McvtResult r;
    McvtBox box = { init[0], init[1], init[2], init[3] };
    guint8 *data = NULL;
    gchar *text;

    fail_unless (gst_video_frame_map (&frame, &info, frames->pdata[i], GST_MAP_READ));
    if (copy)
      data = packed_copy (&frame, &image);
    else
      tp_frame_image (&frame, &image);
    if (i == 0) {
      fail_unless (mcvt_tracker_init (t, &image, &box, &error) == MCVT_OK, "%s", error.message);
      r.box = box;
    } else {
      fail_unless (mcvt_tracker_track (t, &image, &r, &error) == MCVT_OK, "%s", error.message);
    }
    text = tp_box_text (r.box.x, r.box.y, r.box.width, r.box.height);
    g_string_append_printf (lines, "%s\n", text);
    g_free (text);
    g_free (data);
    gst_video_frame_unmap (&frame);
  }
  mcvt_tracker_free (t);
  return lines;
}

static GString *
element_boxes (GPtrArray *frames, GstCaps *caps, const gdouble init[4])
{
  GString *lines = g_string_new (NULL);
  gchar *box = tp_box_text (init[0], init[1], init[2], init[3]);
  gchar *props = g_strdup_printf ("init-box=%s", box);
  GstHarness *h = harness (props, caps);

  for (guint i = 0; i < frames->len; i++) {
    GstBuffer *out = push_pull (h, frames->pdata[i]);
    GstMcvtMeta *m = gst_buffer_get_mcvt_meta (out);
    gchar *text;

    fail_unless (m != NULL);
    text = tp_box_text (m->box.x, m->box.y, m->box.width, m->box.height);
    g_string_append_printf (lines, "%s\n", text);
    g_free (text);
    gst_buffer_unref (out);
  }
  gst_harness_teardown (h);
  g_free (props);
  g_free (box);
  return lines;
}

static void
check_same_as_library (const gchar *format, gint width)
{
  GstCaps *caps;
  GPtrArray *frames;
  GString *lib, *packed, *elem;
  gdouble gt[4];
  gchar *text;

  /* A @width that is not a multiple of 4 gives RGB rows padded past 3 x
   * width: the element must read GStreamer's strides. 0: 1280x720. */
  frames = tp_decode (TP_SEQUENCE, N_FRAMES, format, width, width ? 719 : 0, &caps);
  tp_groundtruth (TP_SEQUENCE, 1, gt);
  if (width) {
    GstVideoInfo info;
    fail_unless (gst_video_info_from_caps (&info, caps));
    fail_unless (GST_VIDEO_INFO_PLANE_STRIDE (&info, 0) != 3 * width,
        "the test needs padded rows");
    gt[0] *= width / 1280.0;
    gt[2] *= width / 1280.0;
    gt[1] *= 719 / 720.0;
    gt[3] *= 719 / 720.0;
  }
  /* The init box as the element reads it: through its text. */
  text = tp_box_text (gt[0], gt[1], gt[2], gt[3]);
  fail_unless_equals_int (sscanf (text, "%lf,%lf,%lf,%lf", &gt[0], &gt[1], &gt[2], &gt[3]), 4);
  /* The same frames: the same text, byte for byte, whether libmcvt reads
   * the frames' own memory or tightly packed copies (an element that
   * ignored the strides would be off by whole pixels). */
  lib = library_boxes (frames, caps, gt, FALSE);
  packed = library_boxes (frames, caps, gt, TRUE);
  elem = element_boxes (frames, caps, gt);
  fail_unless_equals_string (elem->str, lib->str);
  fail_unless_equals_string (elem->str, packed->str);
  g_string_free (lib, TRUE);
  g_string_free (packed, TRUE);
  g_string_free (elem, TRUE);
  g_free (text);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}

GST_START_TEST (test_same_boxes_as_library_i420)
{
  check_same_as_library (NULL, 0);      /* jpegdec's own I420 */
}
GST_END_TEST;

GST_START_TEST (test_same_boxes_as_library_rgb_padded)
{
  check_same_as_library ("RGB", 1277);
}
GST_END_TEST;

/* --------------------------------------------------- boxes at the edge */

/* The text of the next warning on @bus holds @expected. */
static void
expect_warning (GstBus *bus, const gchar *expected)
{
  GstMessage *msg = tp_pop (bus, GST_MESSAGE_WARNING);
  gchar *text;

  fail_unless (msg != NULL, "no warning (expected \"%s\")", expected);
  text = tp_message_text (msg);
  fail_unless (strstr (text, expected) != NULL, "warning \"%s\" lacks \"%s\"", text, expected);
  g_free (text);
  gst_message_unref (msg);
}

/* Issue 15: a start box partly outside the frame was taken as it was (a
 * box 8 % inside shrank to 4.5 px, one 25 % inside stayed frozen off the
 * frame) and the init signal returned TRUE for it. Now a box at least half
 * inside is cut to the frame, with a warning, and the track starts on the
 * part inside; one mostly outside is refused: the signal returns FALSE
 * (the caps known) and the track goes on; set as init-box it is warned
 * about, naming the box, and the frame passes untracked, as with any box
 * that cannot start a track. boat5 is 1280 x 720. */
GST_START_TEST (test_init_box_at_frame_edge)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 5, NULL, 0, 0, &caps);
  gchar *init = gt_text (1);
  gchar *props = g_strdup_printf ("init-box=%s", init);
  GstHarness *h = harness (props, caps);
  GstBus *bus = tp_watch (h->element);
  GstBuffer *out;
  GstMcvtMeta *m;
  gboolean ok = TRUE;

  gst_buffer_unref (push_pull (h, frames->pdata[0]));
  g_signal_emit_by_name (tracker_of (h), "init", 1250.0, 700.0, 100.0, 100.0, &ok);
  fail_unless (!ok, "a box 6 %% inside the frame was taken");
  out = push_pull (h, frames->pdata[1]);
  m = gst_buffer_get_mcvt_meta (out);
  fail_unless (m != NULL && !m->initialised, "the refused box restarted the track");
  gst_buffer_unref (out);

  g_signal_emit_by_name (tracker_of (h), "init", 1200.0, 670.0, 100.0, 60.0, &ok);
  fail_unless (ok, "a box two thirds inside the frame was refused");
  out = push_pull (h, frames->pdata[2]);
  m = gst_buffer_get_mcvt_meta (out);
  fail_unless (m != NULL && m->initialised);
  fail_unless (m->box.x == 1200 && m->box.y == 670 && m->box.width == 80 && m->box.height == 50,
      "start box %g,%g,%g,%g, expected the part inside: 1200,670,80,50", m->box.x, m->box.y,
      m->box.width, m->box.height);
  gst_buffer_unref (out);
  expect_warning (bus, "cut to the frame");

  g_object_set (tracker_of (h), "init-box", "-90,-90,100,100", NULL);
  out = push_pull (h, frames->pdata[3]);
  m = gst_buffer_get_mcvt_meta (out);
  /* as for any box that cannot start a track: the frame passes untracked */
  fail_unless (m == NULL, "a box 1 %% inside started a track");
  gst_buffer_unref (out);
  expect_warning (bus, "is mostly outside the 1280x720 image (1 % of it inside");

  gst_object_unref (bus);
  gst_harness_teardown (h);
  g_free (props);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* Issue 15: colornames-location set while PLAYING was taken and never used
 * (the table is read at start). It is refused now, with a warning naming
 * it, and the value stays. The same check guards every property read at
 * start (GST_PARAM_MUTABLE_READY) in every element. */
GST_START_TEST (test_start_property_while_playing)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 1, NULL, 0, 0, &caps);
  gchar *init = gt_text (1);
  gchar *props = g_strdup_printf ("init-box=%s", init);
  GstHarness *h = harness (props, caps);
  GstBus *bus = tp_watch (h->element);
  gchar *location = NULL;

  gst_buffer_unref (push_pull (h, frames->pdata[0]));
  g_object_set (tracker_of (h), "colornames-location", "/elsewhere/w2crs.f32", NULL);
  expect_warning (bus, "colornames-location is read when the element starts");
  g_object_get (tracker_of (h), "colornames-location", &location, NULL);
  fail_unless (location == NULL, "the value was taken: %s", location);
  /* a property the element reads on every frame is still taken */
  g_object_set (tracker_of (h), "track-id", 9, NULL);
  fail_unless (tp_pop (bus, GST_MESSAGE_WARNING) == NULL);

  gst_object_unref (bus);
  gst_harness_teardown (h);
  g_free (props);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* ------------------------------------------------------------- re-init */

typedef enum { ROUTE_PROPERTY, ROUTE_ROI_META, ROUTE_EVENT, ROUTE_SIGNAL } Route;

/* Tracks the boat for 5 frames, asks for @new_box by @route before frame
 * 5, and checks frame 5 starts there and frame 6 follows it. */
static void
check_reinit (Route route)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 7, NULL, 0, 0, &caps);
  gchar *init = gt_text (1);
  gchar *props = g_strdup_printf ("init-box=%s track-id=3 init-roi-type=detector", init);
  GstHarness *h = harness (props, caps);
  gchar *text = tp_box_text (new_box[0], new_box[1], new_box[2], new_box[3]);
  GstBuffer *in5 = gst_buffer_copy (frames->pdata[5]), *out;
  GstMcvtMeta *m;
  gdouble b[4], gt[4];
  gboolean ok = FALSE;

  for (guint i = 0; i < 5; i++)
    gst_buffer_unref (push_pull (h, frames->pdata[i]));

  switch (route) {
    case ROUTE_PROPERTY:
      g_object_set (tracker_of (h), "init-box", text, NULL);
      break;
    case ROUTE_ROI_META:
      /* A region of another type first: only the chosen type counts. */
      gst_buffer_add_video_region_of_interest_meta (in5, "face", 600, 100, 50, 50);
      gst_buffer_add_video_region_of_interest_meta (in5, "detector", new_box[0], new_box[1],
          new_box[2], new_box[3]);
      break;
    case ROUTE_EVENT:
      fail_unless (gst_harness_push_event (h, gst_event_new_custom (GST_EVENT_CUSTOM_DOWNSTREAM,
                  gst_structure_new ("mcvt-init", "x", G_TYPE_DOUBLE, new_box[0],
                      "y", G_TYPE_DOUBLE, new_box[1], "w", G_TYPE_DOUBLE, new_box[2],
                      "h", G_TYPE_DOUBLE, new_box[3], NULL))));
      break;
    case ROUTE_SIGNAL:
      g_signal_emit_by_name (tracker_of (h), "init", new_box[0], new_box[1], new_box[2],
          new_box[3], &ok);
      fail_unless (ok);
      break;
  }

  out = push_pull (h, in5);
  m = gst_buffer_get_mcvt_meta (out);
  fail_unless (m != NULL && m->initialised);
  box_of (m, b);
  fail_unless (b[0] == new_box[0] && b[1] == new_box[1] && b[2] == new_box[2]
      && b[3] == new_box[3], "frame 5 box %g,%g,%g,%g", b[0], b[1], b[2], b[3]);
  gst_buffer_unref (out);

  out = push_pull (h, frames->pdata[6]);
  m = gst_buffer_get_mcvt_meta (out);
  fail_unless (m != NULL && !m->initialised);
  box_of (m, b);
  tp_groundtruth (TP_SEQUENCE, 7, gt);
  fail_unless (tp_iou (b, new_box) > 0.7, "frame 6: IoU %g with the new box", tp_iou (b, new_box));
  fail_unless (tp_iou (b, gt) == 0, "frame 6 still on the boat");
  gst_buffer_unref (out);

  gst_harness_teardown (h);
  g_free (text);
  g_free (props);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}

GST_START_TEST (test_reinit_property)
{
  check_reinit (ROUTE_PROPERTY);
}
GST_END_TEST;

GST_START_TEST (test_reinit_roi_meta)
{
  check_reinit (ROUTE_ROI_META);
}
GST_END_TEST;

GST_START_TEST (test_reinit_event)
{
  check_reinit (ROUTE_EVENT);
}
GST_END_TEST;

GST_START_TEST (test_reinit_signal)
{
  check_reinit (ROUTE_SIGNAL);
}
GST_END_TEST;

/* An mcvt-init event naming another track id changes nothing. */
GST_START_TEST (test_event_for_other_track)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 3, NULL, 0, 0, &caps);
  gchar *init = gt_text (1), *props = g_strdup_printf ("init-box=%s track-id=3", init);
  GstHarness *h = harness (props, caps);
  GstBuffer *out;

  gst_buffer_unref (push_pull (h, frames->pdata[0]));
  fail_unless (gst_harness_push_event (h, gst_event_new_custom (GST_EVENT_CUSTOM_DOWNSTREAM,
              gst_structure_new ("mcvt-init", "track-id", G_TYPE_UINT, 4, "x", G_TYPE_DOUBLE,
                  new_box[0], "y", G_TYPE_DOUBLE, new_box[1], "w", G_TYPE_DOUBLE,
                  new_box[2], "h", G_TYPE_DOUBLE, new_box[3], NULL))));
  out = push_pull (h, frames->pdata[1]);
  fail_if (gst_buffer_get_mcvt_meta (out)->initialised);
  gst_buffer_unref (out);
  gst_harness_teardown (h);
  g_free (props);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* ------------------------------------------------------------- cancel */

typedef enum { CANCEL_SIGNAL, CANCEL_NULL, CANCEL_EMPTY } CancelRoute;

static gboolean
same_box (const gdouble a[4], const gdouble b[4])
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2] && a[3] == b[3];
}

/* Tracks the boat on frames 0..2, cancels by @route before frame 3 (and
 * once more, with no track, before frame 4), starts again by the signal
 * before frame 6: frames 3..5 leave without metas, one mcvt-cancel on
 * frame 3 with the last box, an mcvt-state not-initialised there, and one
 * mcvt-init per start. */
static void
check_cancel (CancelRoute route)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 8, NULL, 0, 0, &caps);
  gchar *init = gt_text (1), *props = g_strdup_printf ("init-box=%s track-id=3", init);
  GstHarness *h = harness (props, caps);
  GstBus *bus = tp_watch (h->element);
  GstElement *t = tracker_of (h);
  GPtrArray *messages, *inits, *cancels, *states;
  gdouble last[4] = { 0 }, b[4], gt[4];
  gboolean ok = FALSE, not_initialised_on_3 = FALSE;
  gchar *box_now = NULL;

  for (guint i = 0; i < frames->len; i++) {
    GstBuffer *out;
    GstMcvtMeta *m;

    if (i == 3) {
      if (route == CANCEL_SIGNAL)
        g_signal_emit_by_name (t, "cancel");
      else
        g_object_set (t, "init-box", route == CANCEL_NULL ? NULL : "", NULL);
    }
    if (i == 4)
      g_signal_emit_by_name (t, "cancel");
    if (i == 6) {
      g_signal_emit_by_name (t, "init", new_box[0], new_box[1], new_box[2], new_box[3], &ok);
      fail_unless (ok);
    }
    out = push_pull (h, frames->pdata[i]);
    m = gst_buffer_get_mcvt_meta (out);
    if (i >= 3 && i < 6) {
      fail_unless (m == NULL && gst_buffer_get_video_region_of_interest_meta (out) == NULL,
          "frame %u tracked after the cancel", i);
    } else {
      fail_unless (m != NULL && gst_buffer_get_video_region_of_interest_meta (out) != NULL,
          "frame %u not tracked", i);
      fail_unless_equals_int (m->initialised, i == 0 || i == 6);
      if (i == 2)
        box_of (m, last);
    }
    gst_buffer_unref (out);
  }

  messages = tp_pop_element_messages (bus);
  inits = tp_named (messages, "mcvt-init");
  cancels = tp_named (messages, "mcvt-cancel");
  states = tp_named (messages, "mcvt-state");
  fail_unless_equals_int (inits->len, 2);
  tp_check_control_message (inits->pdata[0], GST_OBJECT (t), 3, 0, "property", b);
  tp_groundtruth (TP_SEQUENCE, 1, gt);
  fail_unless (same_box (b, gt), "mcvt-init on frame 0: not the init box");
  tp_check_control_message (inits->pdata[1], GST_OBJECT (t), 3, 6, "signal", b);
  fail_unless (same_box (b, new_box), "mcvt-init on frame 6: not the signal's box");
  fail_unless_equals_int (cancels->len, 1);
  tp_check_control_message (cancels->pdata[0], GST_OBJECT (t), 3, 3,
      route == CANCEL_SIGNAL ? "signal" : "property", b);
  fail_unless (same_box (b, last), "mcvt-cancel: not the last box");
  for (guint i = 0; i < states->len; i++) {
    const GstStructure *st = gst_message_get_structure (states->pdata[i]);
    gint state;
    guint64 frame;

    fail_unless (gst_structure_get_enum (st, "state", GST_TYPE_MCVT_STATE, &state)
        && gst_structure_get_uint64 (st, "frame", &frame));
    not_initialised_on_3 |= state == GST_MCVT_STATE_NOT_INITIALISED && frame == 3;
  }
  fail_unless (not_initialised_on_3, "no mcvt-state not-initialised on frame 3");
  g_object_get (t, "init-box", &box_now, NULL);
  /* The signal leaves init-box as it was; the property now holds no box. */
  fail_unless_equals_string (box_now, route == CANCEL_SIGNAL ? init : NULL);

  g_free (box_now);
  g_ptr_array_unref (states);
  g_ptr_array_unref (cancels);
  g_ptr_array_unref (inits);
  g_ptr_array_unref (messages);
  gst_object_unref (bus);
  gst_harness_teardown (h);
  g_free (props);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}

GST_START_TEST (test_cancel_signal)
{
  check_cancel (CANCEL_SIGNAL);
}
GST_END_TEST;

GST_START_TEST (test_cancel_init_box_null)
{
  check_cancel (CANCEL_NULL);
}
GST_END_TEST;

GST_START_TEST (test_cancel_init_box_empty)
{
  check_cancel (CANCEL_EMPTY);
}
GST_END_TEST;

/* ------------------------------------------------- init-roi-policy */

#define POLICY_FRAMES 12
#define POLICY_MOVE 6

/* A detector that sees the boat (its ground truth) on every frame but
 * frame 6, where it reports a box on open water (new_box) instead. */
static void
detections (gdouble boxes[POLICY_FRAMES][4])
{
  for (guint i = 0; i < POLICY_FRAMES; i++) {
    if (i == POLICY_MOVE)
      memcpy (boxes[i], new_box, sizeof new_box);
    else
      tp_groundtruth (TP_SEQUENCE, i + 1, boxes[i]);
  }
}

/* identity with the detector's probe ! mcvttrack init-roi-type=detector
 * @props: the frames the track (re)started on, as "0 6 " (checked against
 * the mcvt-init messages, each from roi-meta on the detection); in
 * @doubtful the frames reported doubtful or lost, as "3 4 ". */
static gchar *
policy_inits (const gchar *props, gchar **doubtful)
{
  static gdouble boxes[POLICY_FRAMES][4];
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, POLICY_FRAMES, NULL, 0, 0, &caps);
  gchar *desc = g_strdup_printf ("identity name=det ! mcvttrack name=t track-id=2 "
      "init-roi-type=detector %s", props);
  GstHarness *h = gst_harness_new_parse (desc);
  GstBus *bus = tp_watch (h->element);
  GString *inits = g_string_new (NULL), *bad = g_string_new (NULL);
  GPtrArray *messages, *posted;
  GstElement *det = gst_bin_get_by_name (GST_BIN (h->element), "det");

  detections (boxes);
  tp_attach_detector (det, "detector", (const gdouble (*)[4]) boxes, POLICY_FRAMES);
  gst_harness_set_src_caps (h, gst_caps_ref (caps));
  for (guint i = 0; i < POLICY_FRAMES; i++) {
    GstBuffer *out = push_pull (h, frames->pdata[i]);
    GstMcvtMeta *m = gst_buffer_get_mcvt_meta (out);
    gdouble b[4];

    fail_unless (m != NULL, "frame %u untracked", i);
    if (m->initialised) {
      box_of (m, b);
      fail_unless (same_box (b, boxes[i]), "frame %u starts off the detection", i);
      g_string_append_printf (inits, "%u ", i);
    }
    if (m->state == GST_MCVT_STATE_DOUBTFUL || m->state == GST_MCVT_STATE_LOST)
      g_string_append_printf (bad, "%u ", i);
    gst_buffer_unref (out);
  }
  messages = tp_pop_element_messages (bus);
  posted = tp_named (messages, "mcvt-init");
  {
    GString *frames_posted = g_string_new (NULL);
    for (guint i = 0; i < posted->len; i++) {
      const GstStructure *st = gst_message_get_structure (posted->pdata[i]);
      guint64 frame;
      gdouble b[4];

      fail_unless (gst_structure_get_uint64 (st, "frame", &frame) && frame < POLICY_FRAMES);
      tp_check_control_message (posted->pdata[i], GST_OBJECT (tracker_of (h)), 2, frame,
          "roi-meta", b);
      fail_unless (same_box (b, boxes[frame]), "mcvt-init on frame %" G_GUINT64_FORMAT
          ": not the detection's box", frame);
      g_string_append_printf (frames_posted, "%" G_GUINT64_FORMAT " ", frame);
    }
    fail_unless_equals_string (frames_posted->str, inits->str);
    g_string_free (frames_posted, TRUE);
  }
  GST_INFO ("%s: started on frames %s; doubtful or lost: %s", props, inits->str, bad->str);

  g_ptr_array_unref (posted);
  g_ptr_array_unref (messages);
  gst_object_unref (det);
  gst_object_unref (bus);
  gst_harness_teardown (h);
  g_free (desc);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
  *doubtful = g_string_free (bad, FALSE);
  return g_string_free (inits, FALSE);
}

/* always (the old behaviour): every frame's detection starts the track. */
GST_START_TEST (test_roi_policy_always)
{
  gchar *doubtful, *inits = policy_inits ("init-roi-policy=always", &doubtful);

  fail_unless_equals_string (inits, "0 1 2 3 4 5 6 7 8 9 10 11 ");
  g_free (doubtful);
  g_free (inits);
}
GST_END_TEST;

/* when-lost: the first detection starts the track, and no other does, not
 * even the one away from the boat: the track is never doubtful here. */
GST_START_TEST (test_roi_policy_when_lost)
{
  gchar *doubtful, *inits = policy_inits ("init-roi-policy=when-lost", &doubtful);

  fail_unless_equals_string (doubtful, "");
  fail_unless_equals_string (inits, "0 ");
  g_free (doubtful);
  g_free (inits);
}
GST_END_TEST;

/* on-disagreement, the default: the detections that agree with the track
 * (IoU >= 0.5) leave it alone; the one away from the boat on frame 6
 * restarts it there, and the boat's on frame 7 disagrees with that track
 * and brings it back. */
GST_START_TEST (test_roi_policy_on_disagreement)
{
  gchar *doubtful, *inits = policy_inits ("", &doubtful);

  fail_unless_equals_string (doubtful, "");
  fail_unless_equals_string (inits, "0 6 7 ");
  g_free (doubtful);
  g_free (inits);
  /* init-roi-iou=0: no detection disagrees, as with when-lost. */
  inits = policy_inits ("init-roi-policy=on-disagreement init-roi-iou=0", &doubtful);
  fail_unless_equals_string (inits, "0 ");
  g_free (doubtful);
  g_free (inits);
}
GST_END_TEST;

/* Two detections of the type: on-disagreement judges (and would take) the
 * one that overlaps the track, so a second object listed first does not
 * steal it. */
GST_START_TEST (test_roi_policy_picks_the_overlapping_detection)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 4, NULL, 0, 0, &caps);
  gchar *init = gt_text (1), *props = g_strdup_printf ("init-box=%s init-roi-type=detector",
      init);
  GstHarness *h = harness (props, caps);

  for (guint i = 0; i < frames->len; i++) {
    GstBuffer *in = gst_buffer_copy (frames->pdata[i]), *out;
    gdouble gt[4];

    tp_groundtruth (TP_SEQUENCE, i + 1, gt);
    gst_buffer_add_video_region_of_interest_meta (in, "detector", new_box[0], new_box[1],
        new_box[2], new_box[3]);
    gst_buffer_add_video_region_of_interest_meta (in, "detector", gt[0], gt[1], gt[2], gt[3]);
    fail_unless_equals_int (gst_harness_push (h, in), GST_FLOW_OK);
    out = gst_harness_pull (h);
    fail_unless_equals_int (gst_buffer_get_mcvt_meta (out)->initialised, i == 0);
    gst_buffer_unref (out);
  }
  gst_harness_teardown (h);
  g_free (props);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* ------------------------------------------------------ flush, resize */

static void
flush (GstHarness *h)
{
  GstSegment segment;

  fail_unless (gst_harness_push_event (h, gst_event_new_flush_start ()));
  fail_unless (gst_harness_push_event (h, gst_event_new_flush_stop (TRUE)));
  gst_segment_init (&segment, GST_FORMAT_TIME);
  fail_unless (gst_harness_push_event (h, gst_event_new_segment (&segment)));
}

GST_START_TEST (test_flush_resets)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 5, NULL, 0, 0, &caps);
  gchar *init = gt_text (1), *props = g_strdup_printf ("init-box=%s", init);
  GstHarness *h = harness (props, caps);
  GstBuffer *out;
  GstMcvtMeta *m;
  gdouble gt[4];
  gboolean ok;

  for (guint i = 0; i < 5; i++)
    gst_buffer_unref (push_pull (h, frames->pdata[i]));

  /* init-box is set: the track starts over on it. */
  flush (h);
  out = push_pull (h, frames->pdata[0]);
  m = gst_buffer_get_mcvt_meta (out);
  tp_groundtruth (TP_SEQUENCE, 1, gt);
  fail_unless (m != NULL && m->initialised);
  fail_unless_equals_uint64 (m->frame, 0);
  fail_unless (m->box.x == gt[0] && m->box.y == gt[1] && m->box.width == gt[2]);
  gst_buffer_unref (out);

  /* A track started by the signal is gone after a flush. */
  g_object_set (tracker_of (h), "init-box", NULL, NULL);
  g_signal_emit_by_name (tracker_of (h), "init", new_box[0], new_box[1], new_box[2],
      new_box[3], &ok);
  out = push_pull (h, frames->pdata[1]);
  fail_unless (gst_buffer_get_mcvt_meta (out)->initialised);
  gst_buffer_unref (out);
  flush (h);
  out = push_pull (h, frames->pdata[2]);
  fail_unless (gst_buffer_get_mcvt_meta (out) == NULL);
  fail_unless (gst_buffer_get_video_region_of_interest_meta (out) == NULL);
  gst_buffer_unref (out);

  gst_harness_teardown (h);
  g_free (props);
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

GST_START_TEST (test_resolution_change)
{
  GstCaps *caps, *small_caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 6, NULL, 0, 0, &caps);
  GPtrArray *small = tp_decode (TP_SEQUENCE, 6, NULL, 640, 360, &small_caps);
  gchar *init = gt_text (1), *props = g_strdup_printf ("init-box=%s", init);
  GstHarness *h = harness (props, caps);
  GstBus *bus = tp_watch (h->element);
  GstMcvtMeta *m;
  GstMessage *msg;
  GstBuffer *out;
  gdouble last[4], b[4], gt[4];
  gchar *text;

  for (guint i = 0; i < 3; i++) {
    out = push_pull (h, frames->pdata[i]);
    box_of (gst_buffer_get_mcvt_meta (out), last);
    gst_buffer_unref (out);
  }
  gst_harness_set_src_caps (h, gst_caps_ref (small_caps));
  out = push_pull (h, small->pdata[3]);
  m = gst_buffer_get_mcvt_meta (out);
  fail_unless (m != NULL && m->initialised, "no restart at the new size");
  box_of (m, b);
  for (int k = 0; k < 4; k++)
    fail_unless (fabs (b[k] - last[k] / 2) < 1e-9, "box not scaled: %g vs %g", b[k], last[k] / 2);
  gst_buffer_unref (out);
  msg = tp_pop (bus, GST_MESSAGE_WARNING);
  fail_unless (msg != NULL, "no warning about the new size");
  text = tp_message_text (msg);
  fail_unless (strstr (text, "1280x720") && strstr (text, "640x360"), "%s", text);
  g_free (text);
  gst_message_unref (msg);

  for (guint i = 4; i < 6; i++) {
    out = push_pull (h, small->pdata[i]);
    m = gst_buffer_get_mcvt_meta (out);
    fail_unless (m != NULL && !m->initialised);
    box_of (m, b);
    tp_groundtruth (TP_SEQUENCE, i + 1, gt);
    for (int k = 0; k < 4; k++)
      gt[k] /= 2;
    fail_unless (tp_iou (b, gt) > 0.6, "frame %u at 640x360: IoU %g", i, tp_iou (b, gt));
    gst_buffer_unref (out);
  }
  gst_object_unref (bus);
  gst_harness_teardown (h);
  g_free (props);
  g_free (init);
  gst_caps_unref (caps);
  gst_caps_unref (small_caps);
  g_ptr_array_unref (frames);
  g_ptr_array_unref (small);
}
GST_END_TEST;

/* ------------------------------------------------------------- errors */

/* The pipeline does not start, and the error names the table. */
static void
check_start_fails (const gchar *table)
{
  gchar *desc = g_strdup_printf ("videotestsrc num-buffers=3 ! mcvttrack init-box=10,10,20,20 "
      "colornames-location=\"%s\" ! fakesink", table);

  tp_expect_error (desc, TRUE, table);
  g_free (desc);
}

GST_START_TEST (test_missing_colornames)
{
  check_start_fails ("/nonexistent/colornames/w2crs.f32");
}
GST_END_TEST;

GST_START_TEST (test_truncated_colornames)
{
  /* the process's own name: another run of the suite may be running */
  gchar *file = g_strdup_printf ("mcvt-test-short-w2crs-%d.f32", (int) getpid ());
  gchar *path = g_build_filename (g_get_tmp_dir (), file, NULL);

  g_free (file);

  fail_unless (g_file_set_contents (path, "0123456789abcdef", 16, NULL));
  check_start_fails (path);
  g_unlink (path);
  g_free (path);
}
GST_END_TEST;

/* Without the cn cue no table is read: a missing one is no error. */
GST_START_TEST (test_no_table_needed_without_cn)
{
  GstElement *pipeline = gst_parse_launch ("videotestsrc num-buffers=3 ! mcvttrack "
      "cues=hog+gray colornames-location=/nonexistent/w2crs.f32 init-box=10,10,20,20 ! fakesink",
      NULL);
  GstBus *bus = gst_element_get_bus (pipeline);
  GstMessage *msg;

  fail_unless (gst_element_set_state (pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
  msg = gst_bus_timed_pop_filtered (bus, GST_CLOCK_TIME_NONE, GST_MESSAGE_EOS | GST_MESSAGE_ERROR);
  fail_unless_equals_int (GST_MESSAGE_TYPE (msg), GST_MESSAGE_EOS);
  gst_message_unref (msg);
  gst_element_set_state (pipeline, GST_STATE_NULL);
  gst_object_unref (bus);
  gst_object_unref (pipeline);
}
GST_END_TEST;

static void
check_rejected_init (const gchar *box, const gchar *expected)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, 3, NULL, 0, 0, &caps);
  gchar *props = g_strdup_printf ("init-box=\"%s\"", box);
  GstHarness *h = harness (props, caps);
  GstBus *bus = tp_watch (h->element);
  GstMessage *msg;
  GstBuffer *out;
  gboolean ok;
  gchar *text;

  for (guint i = 0; i < 2; i++) {
    out = push_pull (h, frames->pdata[i]);
    fail_unless (gst_buffer_get_mcvt_meta (out) == NULL);
    fail_unless (gst_buffer_get_video_region_of_interest_meta (out) == NULL);
    gst_buffer_unref (out);
  }
  msg = tp_pop (bus, GST_MESSAGE_WARNING);
  fail_unless (msg != NULL, "no warning");
  text = tp_message_text (msg);
  fail_unless (strstr (text, expected) != NULL, "warning \"%s\" lacks \"%s\"", text, expected);
  g_free (text);
  gst_message_unref (msg);
  fail_unless (tp_pop (bus, GST_MESSAGE_WARNING) == NULL, "warned again without a new request");

  /* A good box afterwards starts the track. */
  g_signal_emit_by_name (tracker_of (h), "init", new_box[0], new_box[1], new_box[2],
      new_box[3], &ok);
  out = push_pull (h, frames->pdata[2]);
  fail_unless (gst_buffer_get_mcvt_meta (out) != NULL);
  gst_buffer_unref (out);

  gst_object_unref (bus);
  gst_harness_teardown (h);
  g_free (props);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}

GST_START_TEST (test_init_box_outside_frame)
{
  check_rejected_init ("5000,5000,50,50", "outside");
}
GST_END_TEST;

GST_START_TEST (test_init_box_not_a_box)
{
  check_rejected_init ("12,abc", "is not a box");
}
GST_END_TEST;

/* ------------------------------------------------------------ lost-after */

/* With lost-after=1 every frame the gate fails on is lost, and the first
 * frame it passes on after that is re-acquired; with 0 none is lost. The
 * gate is raised (g1 = -1 dB: the cues' ISLRs on boat5 go below that
 * together now and then) so that it fails on some of these frames. */
GST_START_TEST (test_lost_after)
{
  GstCaps *caps;
  GPtrArray *frames = tp_decode (TP_SEQUENCE, N_FRAMES, NULL, 0, 0, &caps);
  gchar *init = gt_text (1);

  for (guint lost_after = 0; lost_after <= 1; lost_after++) {
    gchar *props = g_strdup_printf ("init-box=%s lost-after=%u gate-g1=-1", init, lost_after);
    GstHarness *h = harness (props, caps);
    GstMcvtState previous = GST_MCVT_STATE_NOT_INITIALISED;
    guint failed = 0, reacquired = 0;

    for (guint i = 0; i < N_FRAMES; i++) {
      GstBuffer *out = push_pull (h, frames->pdata[i]);
      GstMcvtMeta *m = gst_buffer_get_mcvt_meta (out);

      if (!m->gate_passed) {
        failed++;
        fail_unless_equals_int (m->state, lost_after ? GST_MCVT_STATE_LOST
            : GST_MCVT_STATE_DOUBTFUL);
      } else if (previous == GST_MCVT_STATE_LOST) {
        fail_unless_equals_int (m->state, GST_MCVT_STATE_REACQUIRED);
        reacquired++;
      } else {
        fail_unless_equals_int (m->state, GST_MCVT_STATE_TRACKING);
      }
      previous = m->state;
      gst_buffer_unref (out);
    }
    fail_unless (failed > 0, "the gate never failed: the test checks nothing");
    fail_unless (lost_after == 0 || reacquired > 0, "never re-acquired: the test checks nothing");
    gst_harness_teardown (h);
    g_free (props);
  }
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* ------------------------------------------------------- response map */

/* The first maximum of @m's map, as (x, y). */
static void
map_peak (const GstMcvtResponseMeta *m, guint *x, guint *y)
{
  guint best = 0;

  for (guint i = 1; i < m->width * m->height; i++)
    if (m->map[i] > m->map[best])
      best = i;
  *x = best % m->width;
  *y = best / m->width;
}

static gdouble
centre_shift (const GstMcvtMeta *m, const gdouble previous[4], gboolean horizontal)
{
  return horizontal ? (m->predicted.x + m->predicted.width / 2) - (previous[0] + previous[2] / 2)
      : (m->predicted.y + m->predicted.height / 2) - (previous[1] + previous[3] / 2);
}

/* response-map=true: every frame after the first of the track carries the
 * fused map, at most 64 x 64, 0..1, its peak near the centre and never on
 * the side opposite to the box's move. Without it, no frame carries one.
 * On Deer, whose head moves several patch pixels a frame: boat5 and car14
 * move one at most, and a reduction by 2 puts an offset of -1 in the centre
 * pixel. */
GST_START_TEST (test_response_map_on_real_sequence)
{
  const gchar *sequence = "data/OTB100/Deer";
  GstCaps *caps;
  GPtrArray *frames = tp_decode (sequence, 15, NULL, 0, 0, &caps);
  gdouble gt[4];
  gchar *init;
  guint off_centre = 0;

  tp_groundtruth (sequence, 1, gt);
  init = tp_box_text (gt[0], gt[1], gt[2], gt[3]);

  for (gint on = 0; on <= 1; on++) {
    gchar *props = g_strdup_printf ("init-box=%s track-id=7%s", init,
        on ? " response-map=true" : "");
    GstHarness *h = harness (props, caps);
    gdouble previous[4] = { 0 };

    for (guint i = 0; i < frames->len; i++) {
      GstBuffer *out = push_pull (h, frames->pdata[i]);
      GstMcvtMeta *m = gst_buffer_get_mcvt_meta (out);
      GstMcvtResponseMeta *r = gst_buffer_get_mcvt_response_meta (out);
      gfloat lo = G_MAXFLOAT, hi = -G_MAXFLOAT;
      guint px, py;

      fail_unless (m != NULL);
      if (!on || i == 0) {  /* off, or the init frame: nothing fused */
        fail_unless (r == NULL, "frame %u: a response meta (response-map=%d)", i, on);
        box_of (m, previous);
        gst_buffer_unref (out);
        continue;
      }
      fail_unless (r != NULL, "frame %u: no response meta", i);
      fail_unless_equals_int (r->track_id, 7);
      fail_unless (r->width >= 8 && r->width <= GST_MCVT_RESPONSE_MAX_SIDE);
      fail_unless (r->height >= 8 && r->height <= GST_MCVT_RESPONSE_MAX_SIDE);
      fail_unless (MAX (r->width, r->height) > GST_MCVT_RESPONSE_MAX_SIDE / 2);
      fail_unless_equals_int (r->centre_x, (r->width - 1) / 2);
      fail_unless_equals_int (r->centre_y, (r->height - 1) / 2);
      for (guint k = 0; k < r->width * r->height; k++) {
        lo = MIN (lo, r->map[k]);
        hi = MAX (hi, r->map[k]);
      }
      fail_unless (lo == 0.f && hi == 1.f, "frame %u: map in %g..%g", i, lo, hi);
      map_peak (r, &px, &py);
      GST_INFO ("frame %u: %ux%u map, peak (%u, %u), centre (%u, %u), box moved (%.1f, %.1f)",
          i, r->width, r->height, px, py, r->centre_x, r->centre_y,
          centre_shift (m, previous, TRUE), centre_shift (m, previous, FALSE));
      /* The search patch is three targets wide; the head moves less than
       * half its size from frame to frame. */
      fail_unless (ABS ((gint) px - (gint) r->centre_x) <= (gint) r->width / 4
          && ABS ((gint) py - (gint) r->centre_y) <= (gint) r->height / 4, "frame %u: peak (%u, %u) far from "
          "the centre (%u, %u)", i, px, py, r->centre_x, r->centre_y);
      fail_unless (((gint) px - (gint) r->centre_x) * centre_shift (m, previous, TRUE) >= 0);
      fail_unless (((gint) py - (gint) r->centre_y) * centre_shift (m, previous, FALSE) >= 0);
      off_centre += px != r->centre_x || py != r->centre_y;
      box_of (m, previous);
      gst_buffer_unref (out);
    }
    gst_harness_teardown (h);
    g_free (props);
  }
  GST_INFO ("peak off the centre on %u of %u frames", off_centre, frames->len - 1);
  fail_unless (off_centre > 0, "the peak never left the centre: the direction is not checked");
  g_free (init);
  gst_caps_unref (caps);
  g_ptr_array_unref (frames);
}
GST_END_TEST;

/* What gst-inspect shows. */
GST_START_TEST (test_response_map_property)
{
  GstElement *e = gst_element_factory_make ("mcvttrack", NULL);
  GParamSpec *spec = g_object_class_find_property (G_OBJECT_GET_CLASS (e), "response-map");
  gboolean on = TRUE;

  fail_unless (spec != NULL && G_IS_PARAM_SPEC_BOOLEAN (spec));
  fail_unless_equals_int (G_PARAM_SPEC_BOOLEAN (spec)->default_value, FALSE);
  fail_unless (spec->flags & GST_PARAM_MUTABLE_PLAYING);
  g_object_get (e, "response-map", &on, NULL);
  fail_unless_equals_int (on, FALSE);
  gst_object_unref (e);
}
GST_END_TEST;

static Suite *
mcvttrack_suite (void)
{
  Suite *s = suite_create ("mcvttrack");
  TCase *tc = tcase_create ("general");

  tcase_set_timeout (tc, 120);
  suite_add_tcase (s, tc);
  tcase_add_test (tc, test_caps_all_formats);
  tcase_add_test (tc, test_metas_on_real_sequence);
  tcase_add_test (tc, test_same_boxes_as_library_i420);
  tcase_add_test (tc, test_same_boxes_as_library_rgb_padded);
  tcase_add_test (tc, test_reinit_property);
  tcase_add_test (tc, test_reinit_roi_meta);
  tcase_add_test (tc, test_reinit_event);
  tcase_add_test (tc, test_reinit_signal);
  tcase_add_test (tc, test_event_for_other_track);
  tcase_add_test (tc, test_cancel_signal);
  tcase_add_test (tc, test_cancel_init_box_null);
  tcase_add_test (tc, test_cancel_init_box_empty);
  tcase_add_test (tc, test_roi_policy_always);
  tcase_add_test (tc, test_roi_policy_when_lost);
  tcase_add_test (tc, test_roi_policy_on_disagreement);
  tcase_add_test (tc, test_roi_policy_picks_the_overlapping_detection);
  tcase_add_test (tc, test_flush_resets);
  tcase_add_test (tc, test_resolution_change);
  tcase_add_test (tc, test_missing_colornames);
  tcase_add_test (tc, test_truncated_colornames);
  tcase_add_test (tc, test_no_table_needed_without_cn);
  tcase_add_test (tc, test_init_box_outside_frame);
  tcase_add_test (tc, test_init_box_not_a_box);
  tcase_add_test (tc, test_lost_after);
  tcase_add_test (tc, test_init_box_at_frame_edge);
  tcase_add_test (tc, test_start_property_while_playing);
  tcase_add_test (tc, test_response_map_on_real_sequence);
  tcase_add_test (tc, test_response_map_property);
  return s;
}

GST_CHECK_MAIN (mcvttrack);
