/* tsan-gst.c: makes the reference counts of GStreamer's mini objects and of
 * GObjects, and the hand-over of bus messages, visible to ThreadSanitizer;
 * part of tsan-glib.so (tsan-glib.c says why such wrappers exist at all).
 *
 * Why: a buffer, event or message is freed by whichever thread drops its
 * last reference, and the count is an atomic operation inside the
 * uninstrumented libgstreamer/libgobject. TSan therefore sees no ordering
 * between one thread's last use of a buffer and its free on another
 * thread, and reports the free (or the next user of the recycled memory)
 * as racing with that use: most of the reports of an unwrapped run were
 * such frees. Bus messages go through GstBus's lock-free GstAtomicQueue,
 * equally invisible.
 *
 * How: an unref is an atomic decrement with acquire-release ordering (what
 * g_atomic_int_dec_and_test gives), so each wrapped unref acquires what
 * earlier unrefs of the object released and releases its own, keyed on the
 * object; posting a message releases it, popping one acquires it. This
 * adds the ordering the real operations have and no more. Unrefs that
 * libgstreamer makes to itself are bound inside it and not seen; those
 * made by the elements (libgstbase, the plugins, ours) and the tests are. */
#include "tsan-real.h"

#include <gst/gst.h>

#define GST(name, ret, args) TSAN_REAL ("libgstreamer-1.0.so.0", name, ret, args)
#define GOBJECT(name, ret, args) TSAN_REAL ("libgobject-2.0.so.0", name, ret, args)

/* What an acquire-release read-modify-write of @object's count does. */
static void
count_changed (void *object)
{
  if (object) {
    __tsan_acquire (object);
    __tsan_release (object);
  }
}

/* A buffer's memory blocks go with it: a buffer pool keeps the buffer and
 * frees its memory later (g_slice_free1 of the block, tsan-glib.c), from
 * whichever thread empties the pool. Releasing each block with the buffer
 * orders that free after the readers of the pixels. */
static void
buffer_released (GstMiniObject *object)
{
  GstBuffer *buffer = (GstBuffer *) object;
  guint n = gst_buffer_n_memory (buffer);

  for (guint i = 0; i < n; i++)
    __tsan_release (gst_buffer_peek_memory (buffer, i));
}

void
gst_mini_object_unref (GstMiniObject *object)
{
  /* the buffer's fields are read before the release, which must come
   * after this thread's last access */
  if (object && GST_IS_BUFFER (object))
    buffer_released (object);
  count_changed (object);
  GST (gst_mini_object_unref, void, (GstMiniObject *)) (object);
}

/* gst_buffer_make_writable() and the like: a copy when the object is
 * shared, whose original the real function then unrefs from inside
 * libgstreamer, unseen, so that the reads of the copy would not be released.
 * The same three steps here, the unref through the wrapper above. */
GstMiniObject *
gst_mini_object_make_writable (GstMiniObject *object)
{
  if (gst_mini_object_is_writable (object))
    return object;
  GstMiniObject *copy = gst_mini_object_copy (object);
  gst_mini_object_unref (object);
  return copy;
}

/* Changing a buffer's metas needs it writable, which the caller learnt from
 * its reference count: acquire what the unrefs of the buffer released
 * before GStreamer frees a meta (inside this call, unseen otherwise). */
gboolean
gst_buffer_foreach_meta (GstBuffer *buffer, GstBufferForeachMetaFunc func, gpointer user_data)
{
  if (buffer)
    __tsan_acquire (buffer);
  return GST (gst_buffer_foreach_meta, gboolean, (GstBuffer *, GstBufferForeachMetaFunc,
        gpointer)) (buffer, func, user_data);
}

void
g_object_unref (gpointer object)
{
  count_changed (object);
  GOBJECT (g_object_unref, void, (gpointer)) (object);
}

gboolean
gst_element_post_message (GstElement *element, GstMessage *message)
{
  if (message)
    __tsan_release (message);
  return GST (gst_element_post_message, gboolean, (GstElement *, GstMessage *))
      (element, message);
}

gboolean
gst_bus_post (GstBus *bus, GstMessage *message)
{
  if (message)
    __tsan_release (message);
  return GST (gst_bus_post, gboolean, (GstBus *, GstMessage *)) (bus, message);
}

static GstMessage *
popped (GstMessage *message)
{
  if (message)
    __tsan_acquire (message);
  return message;
}

GstMessage *
gst_bus_pop (GstBus *bus)
{
  return popped (GST (gst_bus_pop, GstMessage *, (GstBus *)) (bus));
}

GstMessage *
gst_bus_pop_filtered (GstBus *bus, GstMessageType types)
{
  return popped (GST (gst_bus_pop_filtered, GstMessage *, (GstBus *, GstMessageType))
      (bus, types));
}

GstMessage *
gst_bus_timed_pop (GstBus *bus, GstClockTime timeout)
{
  return popped (GST (gst_bus_timed_pop, GstMessage *, (GstBus *, GstClockTime)) (bus, timeout));
}

GstMessage *
gst_bus_timed_pop_filtered (GstBus *bus, GstClockTime timeout, GstMessageType types)
{
  return popped (GST (gst_bus_timed_pop_filtered, GstMessage *,
        (GstBus *, GstClockTime, GstMessageType)) (bus, timeout, types));
}
