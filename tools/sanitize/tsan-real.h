/* tsan-real.h: finding the real function behind an interposed one, for the
 * wrappers of tsan-glib.so (tsan-glib.c, tsan-gst.c), and TSan's
 * annotation entry points. */
#ifndef MCVT_TSAN_REAL_H
#define MCVT_TSAN_REAL_H

#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

void __tsan_acquire (void *addr);
void __tsan_release (void *addr);

/* The real @name, looked up on first use (libraries' constructors may call
 * it before this library's own would have run) and kept in @slot. The
 * lookup gives the same pointer on every thread; the relaxed atomics only
 * keep TSan from reporting the store of it. */
static inline void *
tsan_real (void **slot, const char *name, const char *soname)
{
  void *f = __atomic_load_n (slot, __ATOMIC_RELAXED);
  if (f == NULL) {
    f = dlsym (RTLD_NEXT, name);
    /* A library that python3 dlopen()ed for gi is not in the global scope
     * RTLD_NEXT searches: ask it directly (it is loaded: its caller is). */
    if (f == NULL) {
      void *lib = dlopen (soname, RTLD_NOW);
      f = lib ? dlsym (lib, name) : NULL;
    }
    if (f == NULL) {
      fprintf (stderr, "tsan-glib: %s not found after this library: %s\n", name, dlerror ());
      abort ();
    }
    __atomic_store_n (slot, f, __ATOMIC_RELAXED);
  }
  return f;
}

/* TSAN_REAL ("libglib-2.0.so.0", g_mutex_lock, void, (GMutex *)) is the real
 * g_mutex_lock. */
#define TSAN_REAL(soname, name, ret, args) \
  ({ static void *slot_; (ret (*) args) tsan_real (&slot_, #name, soname); })

#endif
