/* The processor of the run (cpu.h). */
#include "cpu.h"

#include <glib.h>
#include <string.h>

/* The value of "KEY<tabs>: value" in the first processor's block (the
 * lines up to the first empty one). */
static char *
cpuinfo_field (const char *cpuinfo, const char *key)
{
  char **lines = g_strsplit (cpuinfo, "\n", -1);
  char *value = NULL;

  for (char **line = lines; *line && **line && !value; line++) {
    const char *colon = strchr (*line, ':');
    if (colon && g_str_has_prefix (*line, key))
      value = g_strstrip (g_strdup (colon + 1));
  }
  g_strfreev (lines);
  return value;
}

static bool
has_flag (const char *flags, const char *flag)
{
  char **names = g_strsplit (flags ? flags : "", " ", -1);
  bool found = g_strv_contains ((const char *const *) names, flag);
  g_strfreev (names);
  return found;
}

void
bench_cpu_read (BenchCpu *cpu)
{
  char *cpuinfo = NULL;

  memset (cpu, 0, sizeof *cpu);
  cpu->opencv_cpu_disable = g_getenv ("OPENCV_CPU_DISABLE");
  if (!g_file_get_contents ("/proc/cpuinfo", &cpuinfo, NULL, NULL))
    return;
  cpu->model = cpuinfo_field (cpuinfo, "model name");
  char *flags = cpuinfo_field (cpuinfo, "flags");
  cpu->avx512 = has_flag (flags, "avx512f");
  g_free (flags);
  g_free (cpuinfo);
}

bool
bench_cpu_opencv_avx512 (const BenchCpu *cpu)
{
  const char *disabled = cpu->opencv_cpu_disable ? cpu->opencv_cpu_disable : "";
  return cpu->avx512 && !strstr (disabled, "AVX512-SKX");
}

void
bench_cpu_clear (BenchCpu *cpu)
{
  g_free (cpu->model);
  cpu->model = NULL;
}
