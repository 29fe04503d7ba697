/* tsan-glib.c: makes GLib's GMutex, GCond and g_once visible to
 * ThreadSanitizer, for tools/sanitize/run.sh tsan (LD_PRELOADed by the
 * meson test setup 'tsan', tools/sanitize/meson.build).
 *
 * Why: on Linux, GLib (2.74 in Debian 12) implements GMutex and GCond on raw
 * futexes, not on pthread_mutex_t/pthread_cond_t, and the system libglib is
 * not instrumented. TSan learns about synchronisation only through its
 * pthread interceptors and instrumented atomics, so it sees no
 * happens-before edge across g_mutex_unlock() -> g_mutex_lock(): every
 * buffer handed from one streaming thread to another through a queue, and
 * every property read under GST_OBJECT_LOCK, would be reported as a race.
 * (GRecMutex and GRWLock are pthread objects in GLib, and GThread is a
 * pthread: TSan already sees those.)
 *
 * How: the usual choices are (1) a GLib built with TSan (not what the
 * project runs on), (2) suppressing every report that has GLib or
 * GStreamer on its stack (which also hides races in our code, since our
 * callbacks run under those frames), or (3) telling TSan about the edges.
 * This file does (3): it interposes the GLib entry points that other
 * libraries (libgstreamer, the GStreamer plugins, ours) call, forwards each
 * to the real GLib function (dlsym RTLD_NEXT, so GLib's futex state is
 * untouched and GLib-internal calls keep working), and around it publishes
 * the edge with __tsan_release(addr) before a release and
 * __tsan_acquire(addr) after an acquire, keyed on the GMutex/GCond/once
 * location. That is exactly the ordering a mutex gives and no more, so it
 * hides no race on data that is not protected by the lock. Calls that GLib
 * makes to itself are bound inside libglib and are not seen; they only
 * protect GLib's own (uninstrumented) data.
 */
#include "tsan-real.h"

#include <glib.h>
#include <stdlib.h>

/* REAL (g_mutex_lock, void, (GMutex *)) is the real g_mutex_lock. */
#define REAL(name, ret, args) TSAN_REAL ("libglib-2.0.so.0", name, ret, args)

void
g_mutex_lock (GMutex *mutex)
{
  REAL (g_mutex_lock, void, (GMutex *)) (mutex);
  __tsan_acquire (mutex);
}

gboolean
g_mutex_trylock (GMutex *mutex)
{
  gboolean locked = REAL (g_mutex_trylock, gboolean, (GMutex *)) (mutex);
  if (locked)
    __tsan_acquire (mutex);
  return locked;
}

void
g_mutex_unlock (GMutex *mutex)
{
  __tsan_release (mutex);
  REAL (g_mutex_unlock, void, (GMutex *)) (mutex);
}

/* A wait releases the mutex and takes it back; a waiter woken by a signal
 * also comes after the signaller. */
void
g_cond_wait (GCond *cond, GMutex *mutex)
{
  __tsan_release (mutex);
  REAL (g_cond_wait, void, (GCond *, GMutex *)) (cond, mutex);
  __tsan_acquire (mutex);
  __tsan_acquire (cond);
}

gboolean
g_cond_wait_until (GCond *cond, GMutex *mutex, gint64 end_time)
{
  gboolean signalled;
  __tsan_release (mutex);
  signalled = REAL (g_cond_wait_until, gboolean, (GCond *, GMutex *, gint64)) (cond, mutex, end_time);
  __tsan_acquire (mutex);
  __tsan_acquire (cond);
  return signalled;
}

void
g_cond_signal (GCond *cond)
{
  __tsan_release (cond);
  REAL (g_cond_signal, void, (GCond *)) (cond);
}

void
g_cond_broadcast (GCond *cond)
{
  __tsan_release (cond);
  REAL (g_cond_broadcast, void, (GCond *)) (cond);
}

/* g_once_init_enter()'s fast path is an atomic load in the caller (seen by
 * TSan when the caller is instrumented); the store that publishes the value
 * is in GLib. Release before it, acquire after the slow path. */
gboolean
(g_once_init_enter) (volatile void *location)
{
  gboolean first = REAL (g_once_init_enter, gboolean, (volatile void *)) (location);
  __tsan_acquire ((void *) location);
  return first;
}

void
(g_once_init_leave) (volatile void *location, gsize result)
{
  __tsan_release ((void *) location);
  REAL (g_once_init_leave, void, (volatile void *, gsize)) (location, result);
}

/* GThreadPool hands each pushed item to a worker through a GAsyncQueue,
 * whose GMutex/GCond GLib locks internally (invisible even with the
 * wrappers above). GstTask runs every streaming thread through a pool, so
 * without this edge all that a thread does before gst_task_start() (the
 * pad's stream lock, the element's state) is "raced" by the streaming
 * thread. The pushed item is the key: release in g_thread_pool_push(),
 * acquire in the worker before the pool's function sees it. */
typedef struct {
  GFunc func;
  gpointer user_data;
} PoolFunc;

static void
pool_trampoline (gpointer data, gpointer user_data)
{
  PoolFunc *f = user_data;
  __tsan_acquire (data);
  f->func (data, f->user_data);
}

/* The PoolFunc lives as long as the process: a pool does not say when it
 * calls its function for the last time, and TSan runs check no leaks. */
static PoolFunc *
pool_func_new (GFunc func, gpointer user_data)
{
  PoolFunc *f = malloc (sizeof *f);
  if (f == NULL)
    abort ();
  f->func = func;
  f->user_data = user_data;
  return f;
}

GThreadPool *
g_thread_pool_new (GFunc func, gpointer user_data, gint max_threads, gboolean exclusive,
    GError **error)
{
  return REAL (g_thread_pool_new, GThreadPool *, (GFunc, gpointer, gint, gboolean, GError **))
      (pool_trampoline, pool_func_new (func, user_data), max_threads, exclusive, error);
}

GThreadPool *
g_thread_pool_new_full (GFunc func, gpointer user_data, GDestroyNotify item_free_func,
    gint max_threads, gboolean exclusive, GError **error)
{
  return REAL (g_thread_pool_new_full, GThreadPool *,
      (GFunc, gpointer, GDestroyNotify, gint, gboolean, GError **))
      (pool_trampoline, pool_func_new (func, user_data), item_free_func, max_threads, exclusive,
       error);
}

gboolean
g_thread_pool_push (GThreadPool *pool, gpointer data, GError **error)
{
  __tsan_release (data);
  return REAL (g_thread_pool_push, gboolean, (GThreadPool *, gpointer, GError **))
      (pool, data, error);
}

/* The free of a block that reference counting decided to free: the
 * wrappers of tsan-gst.c release each unref on the object's address, and
 * GStreamer frees its mini objects (buffers, events, messages), their
 * structures and meta items with g_slice_free1 (a malloc'd block under the
 * test setup's G_SLICE=always-malloc) on the same address. Acquiring there
 * orders the free after every visible unref, which unrefs made inside
 * libgstreamer (bound there, not wrapped) would otherwise not do. */
void
g_slice_free1 (gsize block_size, gpointer mem_block)
{
  if (mem_block)
    __tsan_acquire (mem_block);
  REAL (g_slice_free1, void, (gsize, gpointer)) (block_size, mem_block);
}

void
g_free (gpointer mem)
{
  if (mem)
    __tsan_acquire (mem);
  REAL (g_free, void, (gpointer)) (mem);
}
