#include "test-plugins-common.h"

#include <gst/app/gstappsink.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

gchar *
tp_shared_path (const gchar *relative)
{
  const gchar *dir = g_getenv ("MCVT_SHARED_DIR");
  return g_build_filename (dir ? dir : "../shared", relative, NULL);
}

/* The frame files of the shared sequences are numbered from 1 with as many
 * digits as the first one has: work the multifilesrc pattern out of it. */
static gchar *
frame_pattern (const gchar *img_dir)
{
  GDir *dir = g_dir_open (img_dir, 0, NULL);
  const gchar *name;
  gchar *first = NULL, *pattern;
  gsize digits, prefix;

  fail_unless (dir != NULL, "no folder %s", img_dir);
  while ((name = g_dir_read_name (dir)))
    if (g_str_has_suffix (name, ".jpg") && (!first || g_strcmp0 (name, first) < 0)) {
      g_free (first);
      first = g_strdup (name);
    }
  g_dir_close (dir);
  fail_unless (first != NULL, "no frames in %s", img_dir);
  digits = strlen (first) - 4;
  for (prefix = digits; prefix > 0 && g_ascii_isdigit (first[prefix - 1]); prefix--);
  pattern = g_strdup_printf ("%s/%.*s%%0%" G_GSIZE_FORMAT "d.jpg", img_dir, (int) prefix,
      first, digits - prefix);
  g_free (first);
  return pattern;
}

GPtrArray *
tp_decode (const gchar *sequence, guint n, const gchar *format, gint width,
    gint height, GstCaps **caps)
{
  gchar *seq = tp_shared_path (sequence);
  gchar *img = g_build_filename (seq, "img", NULL);
  gchar *pattern = frame_pattern (img);
  GString *desc = g_string_new (NULL);
  GPtrArray *frames = g_ptr_array_new_with_free_func ((GDestroyNotify) gst_buffer_unref);
  GstElement *pipeline, *sink;
  GstSample *sample;

  g_string_printf (desc, "multifilesrc location=\"%s\" index=1 stop-index=%u "
      "caps=image/jpeg,framerate=10/1 ! jpegdec", pattern, n);
  if (width > 0)
    g_string_append_printf (desc, " ! videoscale ! video/x-raw,width=%d,height=%d", width, height);
  if (format)
    g_string_append_printf (desc, " ! videoconvert ! video/x-raw,format=%s", format);
  g_string_append (desc, " ! appsink name=sink sync=false");
  pipeline = gst_parse_launch (desc->str, NULL);
  fail_unless (pipeline != NULL, "cannot build %s", desc->str);
  sink = gst_bin_get_by_name (GST_BIN (pipeline), "sink");
  fail_unless (gst_element_set_state (pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
  *caps = NULL;
  while ((sample = gst_app_sink_pull_sample (GST_APP_SINK (sink)))) {
    g_ptr_array_add (frames, gst_buffer_ref (gst_sample_get_buffer (sample)));
    if (!*caps)
      *caps = gst_caps_ref (gst_sample_get_caps (sample));
    gst_sample_unref (sample);
  }
  gst_element_set_state (pipeline, GST_STATE_NULL);
  fail_unless_equals_int (frames->len, n);
  gst_object_unref (sink);
  gst_object_unref (pipeline);
  g_string_free (desc, TRUE);
  g_free (pattern);
  g_free (img);
  g_free (seq);
  return frames;
}

void
tp_groundtruth (const gchar *sequence, guint index, gdouble box[4])
{
  gchar *seq = tp_shared_path (sequence);
  gchar *path = g_build_filename (seq, "groundtruth_rect.txt", NULL);
  gchar *text, **lines;

  fail_unless (g_file_get_contents (path, &text, NULL, NULL), "cannot read %s", path);
  lines = g_strsplit (text, "\n", -1);
  fail_unless (index >= 1 && index <= g_strv_length (lines));
  fail_unless_equals_int (sscanf (lines[index - 1], "%lf,%lf,%lf,%lf", &box[0], &box[1],
          &box[2], &box[3]), 4);
  g_strfreev (lines);
  g_free (text);
  g_free (path);
  g_free (seq);
}

static void
put (GString *s, gdouble v, const gchar *after)
{
  gchar buf[G_ASCII_DTOSTR_BUF_SIZE];
  g_string_append (s, isfinite (v) ? g_ascii_formatd (buf, sizeof buf, "%.10g", v) : "NaN");
  g_string_append (s, after);
}

gchar *
tp_box_text (gdouble x, gdouble y, gdouble w, gdouble h)
{
  GString *s = g_string_new (NULL);
  put (s, x, ",");
  put (s, y, ",");
  put (s, w, ",");
  put (s, h, "");
  return g_string_free (s, FALSE);
}

gdouble
tp_iou (const gdouble a[4], const gdouble b[4])
{
  gdouble ix = fmin (a[0] + a[2], b[0] + b[2]) - fmax (a[0], b[0]);
  gdouble iy = fmin (a[1] + a[3], b[1] + b[3]) - fmax (a[1], b[1]);
  gdouble inter = ix > 0 && iy > 0 ? ix * iy : 0;
  return inter / (a[2] * a[3] + b[2] * b[3] - inter);
}

GstBus *
tp_watch (GstElement *element)
{
  GstBus *bus = gst_bus_new ();
  gst_element_set_bus (element, bus);
  return bus;
}

GstMessage *
tp_pop (GstBus *bus, GstMessageType type)
{
  return gst_bus_pop_filtered (bus, type);
}

GPtrArray *
tp_pop_element_messages (GstBus *bus)
{
  GPtrArray *messages = g_ptr_array_new_with_free_func ((GDestroyNotify) gst_message_unref);
  GstMessage *msg;

  while ((msg = gst_bus_pop_filtered (bus, GST_MESSAGE_ELEMENT)))
    g_ptr_array_add (messages, msg);
  return messages;
}

GPtrArray *
tp_named (GPtrArray *messages, const gchar *name)
{
  GPtrArray *named = g_ptr_array_new ();

  for (guint i = 0; i < messages->len; i++)
    if (gst_structure_has_name (gst_message_get_structure (messages->pdata[i]), name))
      g_ptr_array_add (named, messages->pdata[i]);
  return named;
}

void
tp_check_control_message (GstMessage *message, GstObject *src, guint track_id,
    guint64 frame, const gchar *source, gdouble box[4])
{
  const GstStructure *s = gst_message_get_structure (message);
  GType source_type = g_type_from_name ("GstMcvtInitSource");
  const GValue *array;
  GEnumClass *klass;
  GEnumValue *value;
  guint64 f, pts;
  guint id;
  gint v;

  fail_unless (source_type != 0, "GstMcvtInitSource is not registered");
  fail_unless (GST_MESSAGE_SRC (message) == src, "%s posted by %s, not %s",
      gst_structure_get_name (s), GST_MESSAGE_SRC_NAME (message), GST_OBJECT_NAME (src));
  fail_unless (gst_structure_get_uint (s, "track-id", &id));
  fail_unless_equals_int (id, track_id);
  fail_unless (gst_structure_get_uint64 (s, "frame", &f));
  fail_unless_equals_uint64 (f, frame);
  fail_unless (gst_structure_get_uint64 (s, "pts", &pts));
  fail_unless (gst_structure_get_enum (s, "source", source_type, &v));
  klass = g_type_class_ref (source_type);
  value = g_enum_get_value (klass, v);
  fail_unless (value != NULL);
  fail_unless_equals_string (value->value_nick, source);
  g_type_class_unref (klass);
  array = gst_structure_get_value (s, "box");
  fail_unless (array != NULL && GST_VALUE_HOLDS_ARRAY (array)
      && gst_value_array_get_size (array) == 4);
  for (guint i = 0; i < 4; i++)
    box[i] = g_value_get_double (gst_value_array_get_value (array, i));
}

typedef struct {
  GQuark roi_type;
  const gdouble (*boxes)[4];
  guint n, next;
} Detector;

static GstPadProbeReturn
detect (GstPad *pad, GstPadProbeInfo *info, gpointer data)
{
  Detector *d = data;
  GstBuffer *buf;
  guint i = d->next++;

  if (i >= d->n)
    return GST_PAD_PROBE_OK;
  buf = gst_buffer_make_writable (GST_PAD_PROBE_INFO_BUFFER (info));
  gst_buffer_add_video_region_of_interest_meta_id (buf, d->roi_type,
      (guint) lround (d->boxes[i][0]), (guint) lround (d->boxes[i][1]),
      (guint) lround (d->boxes[i][2]), (guint) lround (d->boxes[i][3]));
  GST_PAD_PROBE_INFO_DATA (info) = buf;
  return GST_PAD_PROBE_OK;
}

void
tp_attach_detector (GstElement *element, const gchar *roi_type, const gdouble (*boxes)[4],
    guint n)
{
  GstPad *pad = gst_element_get_static_pad (element, "src");
  Detector *d = g_new0 (Detector, 1);

  fail_unless (pad != NULL);
  *d = (Detector) { g_quark_from_string (roi_type), boxes, n, 0 };
  gst_pad_add_probe (pad, GST_PAD_PROBE_TYPE_BUFFER, detect, d, g_free);
  gst_object_unref (pad);
}

gchar *
tp_message_text (GstMessage *message)
{
  GError *error = NULL;
  gchar *debug = NULL, *text;

  if (GST_MESSAGE_TYPE (message) == GST_MESSAGE_ERROR)
    gst_message_parse_error (message, &error, &debug);
  else
    gst_message_parse_warning (message, &error, &debug);
  text = g_strdup_printf ("%s | %s", error->message, debug ? debug : "");
  g_error_free (error);
  g_free (debug);
  return text;
}

void
tp_expect_error (const gchar *desc, gboolean at_start, const gchar *expected)
{
  GstElement *pipeline = gst_parse_launch (desc, NULL);
  GstBus *bus;
  GstMessage *msg;
  GstStateChangeReturn ret;
  gchar *text = NULL;

  fail_unless (pipeline != NULL, "cannot build %s", desc);
  bus = gst_element_get_bus (pipeline);
  ret = gst_element_set_state (pipeline, GST_STATE_PLAYING);
  if (at_start)
    msg = gst_bus_pop_filtered (bus, GST_MESSAGE_ERROR);
  else
    msg = gst_bus_timed_pop_filtered (bus, 60 * GST_SECOND, GST_MESSAGE_EOS | GST_MESSAGE_ERROR);
  if (msg && GST_MESSAGE_TYPE (msg) == GST_MESSAGE_ERROR)
    text = tp_message_text (msg);
  /* Stopped before any check: under CK_FORK=no (the TSan setup) a failed
   * check leaves the test function at once, and a pipeline left playing
   * would hang the next test's teardown instead of failing this one. */
  gst_element_set_state (pipeline, GST_STATE_NULL);
  gst_object_unref (bus);
  gst_object_unref (pipeline);
  if (msg)
    gst_message_unref (msg);
  if (at_start) {
    fail_unless_equals_int (ret, GST_STATE_CHANGE_FAILURE);
  } else {
    fail_unless (ret != GST_STATE_CHANGE_FAILURE, "%s did not start", desc);
  }
  fail_unless (text != NULL, "no error from %s", desc);
  fail_unless (strstr (text, expected) != NULL, "the error does not say \"%s\": %s", expected,
      text);
  g_free (text);
}

void
tp_frame_image (GstVideoFrame *frame, McvtImage *image)
{
  static const struct { GstVideoFormat gst; McvtFormat mcvt; } formats[] = {
    {GST_VIDEO_FORMAT_RGB, MCVT_FORMAT_RGB}, {GST_VIDEO_FORMAT_I420, MCVT_FORMAT_I420},
  };

  memset (image, 0, sizeof *image);
  for (guint i = 0; i < G_N_ELEMENTS (formats); i++)
    if (formats[i].gst == GST_VIDEO_FRAME_FORMAT (frame))
      image->format = formats[i].mcvt;
  image->width = GST_VIDEO_FRAME_WIDTH (frame);
  image->height = GST_VIDEO_FRAME_HEIGHT (frame);
  for (guint p = 0; p < GST_VIDEO_FRAME_N_PLANES (frame); p++) {
    image->plane[p] = GST_VIDEO_FRAME_PLANE_DATA (frame, p);
    image->stride[p] = GST_VIDEO_FRAME_PLANE_STRIDE (frame, p);
  }
}
