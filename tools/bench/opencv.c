/* Finding and loading mcvt-bench-opencv.so (see opencv.h). */
#include "opencv.h"

#include "error.h"

#include <dlfcn.h>

#ifndef BENCH_OPENCV_MODULE_PATH
#error "BENCH_OPENCV_MODULE_PATH (the installed module) must be defined by the build"
#endif

static const BenchOpencvModule *loaded;

const char *
bench_opencv_installed_path (void)
{
  return BENCH_OPENCV_MODULE_PATH;
}

/* The module next to the running executable, or NULL when /proc/self/exe
 * cannot be read. */
static char *
beside_executable (void)
{
  char *exe = g_file_read_link ("/proc/self/exe", NULL);
  if (!exe)
    return NULL;
  char *dir = g_path_get_dirname (exe);
  char *path = g_build_filename (dir, BENCH_OPENCV_MODULE_NAME, NULL);
  g_free (dir);
  g_free (exe);
  return path;
}

/* dlopen()s @path and looks up the table. Appends to @tried "@path@where:
 * what went wrong", and returns NULL, when either fails or the table is of
 * another size. */
static const BenchOpencvModule *
open_module (const char *path, const char *where, GString *tried)
{
  void *handle = dlopen (path, RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    g_string_append_printf (tried, "\n  %s%s: %s", path, where, dlerror ());
    return NULL;
  }
  dlerror ();
  const BenchOpencvModule *table = dlsym (handle, BENCH_OPENCV_SYMBOL);
  if (!table) {
    const char *why = dlerror ();
    g_string_append_printf (tried, "\n  %s%s: not a module of this mcvt-bench (no %s): %s",
        path, where, BENCH_OPENCV_SYMBOL, why ? why : "the symbol is NULL");
    dlclose (handle);
    return NULL;
  }
  if (table->size != sizeof (BenchOpencvModule)) {
    g_string_append_printf (tried,
        "\n  %s%s: its %s table has %zu bytes, this mcvt-bench expects %zu: rebuild the module",
        path, where, BENCH_OPENCV_SYMBOL, table->size, sizeof (BenchOpencvModule));
    dlclose (handle);
    return NULL;
  }
  /* Never closed: OpenCV keeps threads and thread-local state that must
   * not outlive its code. */
  return table;
}

const BenchOpencvModule *
bench_opencv_load (GError **error)
{
  if (loaded)
    return loaded;

  GString *tried = g_string_new (NULL);
  const char *from_env = g_getenv (BENCH_OPENCV_MODULE_ENV);

  if (from_env && *from_env) {
    /* An explicit choice: no falling back to another module. */
    loaded = open_module (from_env, " ($" BENCH_OPENCV_MODULE_ENV ")", tried);
  } else {
    char *candidates[] = { beside_executable (), g_strdup (BENCH_OPENCV_MODULE_PATH) };
    bool opened_one = false;
    for (size_t i = 0; i < G_N_ELEMENTS (candidates) && !opened_one; i++) {
      if (!candidates[i])
        continue;
      /* A module that is there but will not load is reported, not passed
       * over for an older one further down the list. */
      if (!g_file_test (candidates[i], G_FILE_TEST_EXISTS)) {
        g_string_append_printf (tried, "\n  %s: no such file", candidates[i]);
        continue;
      }
      opened_one = true;
      loaded = open_module (candidates[i], "", tried);
    }
    for (size_t i = 0; i < G_N_ELEMENTS (candidates); i++)
      g_free (candidates[i]);
  }

  if (!loaded)
    g_set_error (error, BENCH_ERROR, BENCH_ERROR_TRACKER,
        "cannot load %s, which OpenCV's trackers and --plots need (set %s to its path); tried:%s",
        BENCH_OPENCV_MODULE_NAME, BENCH_OPENCV_MODULE_ENV, tried->str);
  g_string_free (tried, TRUE);
  return loaded;
}
