/**
 * SECTION:element-mcvtresults
 * @title: mcvtresults
 *
 * Writes the box of every frame that passes to an OTB results file: one
 * "x,y,w,h" line per frame, numbers as mcvt-bench writes them ("%.10g" in the
 * C locale), "NaN,NaN,NaN,NaN" for a frame without a box. The box is that of
 * the buffer's #GstMcvtMeta, else of its first region-of-interest meta (so
 * the boxes of other trackers, e.g. cvtracker, are written too). With
 * trackers in series (each adds its own #GstMcvtMeta), track-id picks the
 * one of that track; by default the first is written. Optionally
 * writes a JSON-lines file beside it with the state of each frame.
 *
 * Line n is frame n of the stream, counted by PTS at the caps' frame rate
 * from the first buffer: a frame that never arrives (an element upstream
 * dropped it, e.g. jpegdec on a corrupt JPEG) gets a NaN,NaN,NaN,NaN line
 * and a JSON object with "state": "missing" when a later frame shows the
 * gap; frames missing at the end cannot be seen and have no line. Without
 * a frame rate (0/1) or PTS, each buffer is the next frame. The JSON's
 * "frame" is that frame number and "pts" the buffer's.
 *
 * Each line is flushed to the file as its frame passes, so the lines of the
 * frames already through are on disk whatever happens next; the files are
 * closed at EOS. Buffers pass unchanged. The element refuses to start when
 * json-location names the file of location (the two would interleave) and
 * when a location is a FIFO that no process reads yet (it would otherwise
 * wait for a reader).
 *
 * ## Example launch line
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvttrack init-box=135,95,50,50 ! mcvtresults location=ball.txt json-location=ball.jsonl ! fakesink
 * ]|
 * Writes 60 lines to ball.txt and 60 JSON objects to ball.jsonl.
 * |[
 * gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! video/x-raw,width=320,height=240,framerate=120/1 ! mcvttrack init-box=135,95,50,50 track-id=1 ! mcvttrack init-box=10,10,40,40 track-id=2 ! mcvtresults track-id=2 location=corner.txt ! fakesink
 * ]|
 * Two tracks on one stream: corner.txt gets the second one's boxes.
 */
/* open(), fcntl(), fdopen(), fileno() under -std=c11 */
#define _XOPEN_SOURCE 700

#include "gstmcvtresults.h"

#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <glib/gstdio.h>

#include "mcvtresultsline.h"
#include "mcvtprops.h"

GST_DEBUG_CATEGORY_STATIC (gst_mcvt_results_debug);
#define GST_CAT_DEFAULT gst_mcvt_results_debug

#define DEFAULT_PROP_LOCATION NULL
#define DEFAULT_PROP_JSON_LOCATION NULL
#define DEFAULT_PROP_TRACK_ID MCVT_RESULTS_ANY_TRACK

enum {
  PROP_0,
  PROP_LOCATION,
  PROP_JSON_LOCATION,
  PROP_TRACK_ID,
};

/* Any video: only the metas are read. */
#define CAPS "video/x-raw(ANY)"

static GstStaticPadTemplate sink_template = GST_STATIC_PAD_TEMPLATE ("sink",
    GST_PAD_SINK, GST_PAD_ALWAYS, GST_STATIC_CAPS (CAPS));
static GstStaticPadTemplate src_template = GST_STATIC_PAD_TEMPLATE ("src",
    GST_PAD_SRC, GST_PAD_ALWAYS, GST_STATIC_CAPS (CAPS));

G_DEFINE_TYPE (GstMcvtResults, gst_mcvt_results, GST_TYPE_BASE_TRANSFORM);
GST_ELEMENT_REGISTER_DEFINE (mcvtresults, "mcvtresults", GST_RANK_NONE,
    GST_TYPE_MCVT_RESULTS);

/* ---------------------------------------------------------------- files */

/* A FIFO is opened without waiting for a reader: a plain open would block
 * start() (and the state change) until one comes, for ever if none does. */
static FILE *
open_fifo (const gchar *path)
{
  int fd = open (path, O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  FILE *file;

  if (fd < 0)
    return NULL;
  /* writes block again once there is a reader, as in a file */
  if (fcntl (fd, F_SETFL, fcntl (fd, F_GETFL) & ~O_NONBLOCK) < 0
      || !(file = fdopen (fd, "w"))) {
    int saved = errno;
    close (fd);
    errno = saved;
    return NULL;
  }
  return file;
}

static gboolean
open_file (GstMcvtResults *self, GstMcvtResultsFile *f, const gchar *path)
{
  GStatBuf st;

  f->path = g_strdup (path);
  if (!path)
    return TRUE;
  if (g_stat (path, &st) == 0 && S_ISFIFO (st.st_mode)) {
    if (!(f->file = open_fifo (path))) {
      GST_ELEMENT_ERROR (self, RESOURCE, OPEN_WRITE, ("Cannot open the FIFO %s for "
              "writing: %s", path, errno == ENXIO ? "no process has it open for reading"
              : g_strerror (errno)), (NULL));
      return FALSE;
    }
    return TRUE;
  }
  f->file = g_fopen (path, "w");
  if (!f->file) {
    GST_ELEMENT_ERROR (self, RESOURCE, OPEN_WRITE, ("Cannot open %s for writing: %s",
            path, g_strerror (errno)), (NULL));
    return FALSE;
  }
  return TRUE;
}

/* Whether the JSON file would be the results file (the same name, or a
 * link to it): their lines would interleave in one file. */
static gboolean
is_results_file (GstMcvtResults *self, const gchar *json_location)
{
  GStatBuf json_st, otb_st;

  if (!self->otb.file || !json_location)
    return FALSE;
  if (strcmp (json_location, self->otb.path) == 0)
    return TRUE;
  return g_stat (json_location, &json_st) == 0
      && fstat (fileno (self->otb.file), &otb_st) == 0
      && json_st.st_dev == otb_st.st_dev && json_st.st_ino == otb_st.st_ino;
}

/* Writes @s as one line and pushes it to the kernel: a crash or an
 * interrupt later loses nothing already written. */
static gboolean
write_line (GstMcvtResults *self, GstMcvtResultsFile *f, const GString *s)
{
  if (!f->file)
    return TRUE;
  if (fwrite (s->str, 1, s->len, f->file) != s->len || fflush (f->file) != 0) {
    GST_ELEMENT_ERROR (self, RESOURCE, WRITE, ("Cannot write %s: %s", f->path,
            g_strerror (errno)), (NULL));
    return FALSE;
  }
  return TRUE;
}

static gboolean
close_file (GstMcvtResults *self, GstMcvtResultsFile *f)
{
  gboolean ok = TRUE;

  if (f->file && fclose (f->file) != 0) {
    GST_ELEMENT_ERROR (self, RESOURCE, CLOSE, ("Cannot close %s: %s", f->path,
            g_strerror (errno)), (NULL));
    ok = FALSE;
  }
  f->file = NULL;
  g_clear_pointer (&f->path, g_free);
  return ok;
}

/* ---------------------------------------------------------------- frame */

/* The lines of the frames between the last written and @frame, which
 * never arrived, so that line n of the file stays frame n. */
static gboolean
write_missing (GstMcvtResults *self, guint64 frame)
{
  for (; self->frame < frame; self->frame++) {
    g_string_truncate (self->line, 0);
    mcvt_results_append_otb_missing (self->line);
    if (!write_line (self, &self->otb, self->line))
      return FALSE;
    g_string_truncate (self->line, 0);
    mcvt_results_append_json_missing (self->line, self->frame,
        mcvt_frame_clock_pts (&self->clock, self->frame));
    if (!write_line (self, &self->json, self->line))
      return FALSE;
  }
  return TRUE;
}

static GstFlowReturn
gst_mcvt_results_transform_ip (GstBaseTransform *trans, GstBuffer *buf)
{
  GstMcvtResults *self = GST_MCVT_RESULTS (trans);
  McvtResultsSource src;
  guint64 frame;

  if (!self->otb.file && !self->json.file) {
    GST_WARNING_OBJECT (self, "buffer after EOS: not written");
    return GST_FLOW_OK;
  }
  frame = mcvt_frame_clock_frame (&self->clock, GST_BUFFER_PTS (buf));
  if (frame < self->frame)
    GST_WARNING_OBJECT (self, "frame %" G_GUINT64_FORMAT " (by its PTS) after frame %"
        G_GUINT64_FORMAT ": written where it comes", frame, self->frame - 1);
  if (!write_missing (self, frame))
    return GST_FLOW_ERROR;
  /* the track's metas found once for both lines; a line only for its file */
  src = mcvt_results_source (buf, self->track);
  if (self->otb.file) {
    g_string_truncate (self->line, 0);
    mcvt_results_append_otb (self->line, &src);
    if (!write_line (self, &self->otb, self->line))
      return GST_FLOW_ERROR;
  }
  if (self->json.file) {
    g_string_truncate (self->line, 0);
    mcvt_results_append_json (self->line, buf, frame, &src);
    if (!write_line (self, &self->json, self->line))
      return GST_FLOW_ERROR;
  }
  self->frame = MAX (self->frame, frame + 1);
  return GST_FLOW_OK;
}

/* The frame rate the frames are counted at. */
static gboolean
gst_mcvt_results_set_caps (GstBaseTransform *trans, GstCaps *incaps, GstCaps *outcaps)
{
  GstMcvtResults *self = GST_MCVT_RESULTS (trans);
  gint fps_n = 0, fps_d = 1;

  gst_structure_get_fraction (gst_caps_get_structure (incaps, 0), "framerate", &fps_n, &fps_d);
  mcvt_frame_clock_set_rate (&self->clock, fps_n, fps_d);
  return TRUE;
}

/* ------------------------------------------------------ events, states */

static gboolean
gst_mcvt_results_sink_event (GstBaseTransform *trans, GstEvent *event)
{
  GstMcvtResults *self = GST_MCVT_RESULTS (trans);

  /* Closed before EOS goes on, so the files are complete when the
   * application sees EOS on the bus. */
  if (GST_EVENT_TYPE (event) == GST_EVENT_EOS) {
    gboolean ok = close_file (self, &self->otb);
    if (!close_file (self, &self->json) || !ok) {
      gst_event_unref (event);
      return FALSE;
    }
  }
  return GST_BASE_TRANSFORM_CLASS (gst_mcvt_results_parent_class)->sink_event (trans, event);
}

static gboolean
gst_mcvt_results_start (GstBaseTransform *trans)
{
  GstMcvtResults *self = GST_MCVT_RESULTS (trans);
  gchar *location, *json_location;
  gboolean ok;

  GST_OBJECT_LOCK (self);
  location = g_strdup (self->location);
  json_location = g_strdup (self->json_location);
  self->track = self->track_id;
  GST_OBJECT_UNLOCK (self);

  if (!location && !json_location) {
    GST_ELEMENT_ERROR (self, RESOURCE, NOT_FOUND, ("No file to write to"),
        ("set location and/or json-location"));
    return FALSE;
  }
  ok = open_file (self, &self->otb, location);
  if (ok && is_results_file (self, json_location)) {
    GST_ELEMENT_ERROR (self, RESOURCE, OPEN_WRITE, ("json-location %s is the file of "
            "location: the two formats would interleave in it", json_location), (NULL));
    ok = FALSE;
  }
  ok = ok && open_file (self, &self->json, json_location);
  if (!ok) {
    close_file (self, &self->otb);
    close_file (self, &self->json);
  }
  self->frame = 0;
  mcvt_frame_clock_init (&self->clock);
  g_free (location);
  g_free (json_location);
  return ok;
}

static gboolean
gst_mcvt_results_stop (GstBaseTransform *trans)
{
  GstMcvtResults *self = GST_MCVT_RESULTS (trans);
  gboolean ok = close_file (self, &self->otb);

  return close_file (self, &self->json) && ok;
}

/* ---------------------------------------------------------- properties */

static void
gst_mcvt_results_set_property (GObject *object, guint prop_id, const GValue *value,
    GParamSpec *pspec)
{
  GstMcvtResults *self = GST_MCVT_RESULTS (object);

  if (!mcvt_props_settable (GST_ELEMENT (self), pspec))
    return;
  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_LOCATION:
      g_free (self->location);
      self->location = g_value_dup_string (value);
      break;
    case PROP_JSON_LOCATION:
      g_free (self->json_location);
      self->json_location = g_value_dup_string (value);
      break;
    case PROP_TRACK_ID:
      self->track_id = g_value_get_int64 (value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_results_get_property (GObject *object, guint prop_id, GValue *value,
    GParamSpec *pspec)
{
  GstMcvtResults *self = GST_MCVT_RESULTS (object);

  GST_OBJECT_LOCK (self);
  switch (prop_id) {
    case PROP_LOCATION:
      g_value_set_string (value, self->location);
      break;
    case PROP_JSON_LOCATION:
      g_value_set_string (value, self->json_location);
      break;
    case PROP_TRACK_ID:
      g_value_set_int64 (value, self->track_id);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK (self);
}

static void
gst_mcvt_results_finalize (GObject *object)
{
  GstMcvtResults *self = GST_MCVT_RESULTS (object);

  g_free (self->location);
  g_free (self->json_location);
  g_string_free (self->line, TRUE);
  G_OBJECT_CLASS (gst_mcvt_results_parent_class)->finalize (object);
}

static void
gst_mcvt_results_class_init (GstMcvtResultsClass *klass)
{
  GObjectClass *gobject_class = G_OBJECT_CLASS (klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS (klass);
  GstBaseTransformClass *trans_class = GST_BASE_TRANSFORM_CLASS (klass);
  const GParamFlags rw = G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY;

  gobject_class->set_property = gst_mcvt_results_set_property;
  gobject_class->get_property = gst_mcvt_results_get_property;
  gobject_class->finalize = gst_mcvt_results_finalize;

  g_object_class_install_property (gobject_class, PROP_LOCATION,
      g_param_spec_string ("location", "Results file",
          "OTB results file to write (truncated when the element starts): one x,y,w,h "
          "line per frame, NaN,NaN,NaN,NaN without a box; NULL: none",
          DEFAULT_PROP_LOCATION, rw));
  g_object_class_install_property (gobject_class, PROP_JSON_LOCATION,
      g_param_spec_string ("json-location", "JSON-lines file",
          "File to write one JSON object per frame to (frame, pts, state, box, gate, "
          "ISLRs, scores); NULL: none",
          DEFAULT_PROP_JSON_LOCATION, rw));
  g_object_class_install_property (gobject_class, PROP_TRACK_ID,
      g_param_spec_int64 ("track-id", "Track",
          "The track whose boxes and states are written: the GstMcvtMeta of this "
          "track-id (mcvttrack's, mcvtbin's or mcvtfeatures' track-id), a frame without "
          "it writing no box; -1: the first GstMcvtMeta, whatever its track, else the "
          "first region-of-interest meta",
          MCVT_RESULTS_ANY_TRACK, G_MAXUINT, DEFAULT_PROP_TRACK_ID, rw));

  gst_element_class_set_static_metadata (element_class, "MCVT results writer",
      "Filter/Analyzer/Video",
      "Writes the box of each frame (GstMcvtMeta, else region-of-interest meta) to an "
      "OTB results file and the track state to a JSON-lines file; buffers pass unchanged. "
      "Example: gst-launch-1.0 videotestsrc num-buffers=60 pattern=ball ! "
      "video/x-raw,width=320,height=240,framerate=120/1 ! mcvttrack "
      "init-box=135,95,50,50 ! mcvtresults location=ball.txt "
      "json-location=ball.jsonl ! fakesink",
      "The mcvt project");
  gst_element_class_add_static_pad_template (element_class, &sink_template);
  gst_element_class_add_static_pad_template (element_class, &src_template);

  trans_class->transform_ip = GST_DEBUG_FUNCPTR (gst_mcvt_results_transform_ip);
  trans_class->set_caps = GST_DEBUG_FUNCPTR (gst_mcvt_results_set_caps);
  trans_class->sink_event = GST_DEBUG_FUNCPTR (gst_mcvt_results_sink_event);
  trans_class->start = GST_DEBUG_FUNCPTR (gst_mcvt_results_start);
  trans_class->stop = GST_DEBUG_FUNCPTR (gst_mcvt_results_stop);

  GST_DEBUG_CATEGORY_INIT (gst_mcvt_results_debug, "mcvtresults", 0,
      "MCVT results writer");
}

static void
gst_mcvt_results_init (GstMcvtResults *self)
{
  /* Never touches the data: passthrough, transform_ip reads metas only. */
  gst_base_transform_set_passthrough (GST_BASE_TRANSFORM (self), TRUE);
  gst_base_transform_set_in_place (GST_BASE_TRANSFORM (self), TRUE);
  self->line = g_string_new (NULL);
  self->track_id = DEFAULT_PROP_TRACK_ID;
}
