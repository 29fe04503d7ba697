/* Shared by the plugin tests: real frames decoded by GStreamer (multifilesrc
 * ! jpegdec, independent of libmcvt), ground truth, and box text written by
 * the tests' own code. */
#ifndef TEST_PLUGINS_COMMON_H
#define TEST_PLUGINS_COMMON_H

#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>
#include <gst/video/video.h>

#include "mcvt.h"

G_BEGIN_DECLS

/* The sequence the tests run on, under $MCVT_SHARED_DIR. */
#define TP_SEQUENCE "data/UAV123_10fps/boat5"

/* $MCVT_SHARED_DIR/@relative; free with g_free(). */
gchar *tp_shared_path (const gchar *relative);

/* Decodes frames 1..@n of @sequence (relative to the shared folder) with
 * jpegdec, converted to @format when it is not NULL (else jpegdec's own
 * format) and scaled to @width x @height when they are not 0. Returns the
 * buffers (free with g_ptr_array_unref) and their caps in @caps. */
GPtrArray *tp_decode (const gchar *sequence, guint n, const gchar *format,
    gint width, gint height, GstCaps **caps);

/* Line @index (1-based) of @sequence/groundtruth_rect.txt. */
void tp_groundtruth (const gchar *sequence, guint index, gdouble box[4]);

/* "x,y,w,h" as mcvt-bench writes it: %.10g in the C locale, NaN when not
 * finite. Free with g_free(). */
gchar *tp_box_text (gdouble x, gdouble y, gdouble w, gdouble h);

/* Intersection over union of two x,y,w,h boxes. */
gdouble tp_iou (const gdouble a[4], const gdouble b[4]);

/* A bus on @element, for the messages of a harnessed element. */
GstBus *tp_watch (GstElement *element);

/* The next message of @type on @bus, or NULL; unref it. */
GstMessage *tp_pop (GstBus *bus, GstMessageType type);

/* All the element messages waiting on @bus, in order (the others are
 * dropped); free with g_ptr_array_unref. */
GPtrArray *tp_pop_element_messages (GstBus *bus);

/* Those of @messages whose structure is named @name, in order (references
 * into @messages; free the array with g_ptr_array_unref). */
GPtrArray *tp_named (GPtrArray *messages, const gchar *name);

/* Checks an "mcvt-init" or "mcvt-cancel" message: posted by @src, for
 * @track_id, on @frame, from @source (the nick: "property", "signal",
 * "event", "roi-meta", "resize"), with a pts; its box into @box. */
void tp_check_control_message (GstMessage *message, GstObject *src, guint track_id,
    guint64 frame, const gchar *source, gdouble box[4]);

/* A detector upstream of the element under test: a probe on @element's
 * source pad gives its i-th buffer (i < @n; from 0, counted from the
 * probe's start) a GstVideoRegionOfInterestMeta of @roi_type on @boxes[i]
 * (x, y, w, h, rounded), the later ones none. @boxes must outlive the
 * probe. */
void tp_attach_detector (GstElement *element, const gchar *roi_type,
    const gdouble (*boxes)[4], guint n);

/* The text of an error or warning message: its GError message and debug
 * string joined. Free with g_free(). */
gchar *tp_message_text (GstMessage *message);

/* @frame's own planes and strides as an McvtImage (RGB and I420, the
 * formats the tests compare with the library in; the test's own code, not
 * the plugin's). */
void tp_frame_image (GstVideoFrame *frame, McvtImage *image);

/* Runs the pipeline @desc and checks that it ends in an error whose text
 * holds @expected: at once when @at_start (the change to PLAYING fails), else
 * while it plays (within a minute, before EOS). */
void tp_expect_error (const gchar *desc, gboolean at_start, const gchar *expected);

G_END_DECLS

#endif
