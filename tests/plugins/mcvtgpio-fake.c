/* The fake chip of mcvtgpio-fake.h. The input's queued edges go through a
 * pipe, so the element's watcher polls a real file descriptor as it does
 * the kernel's. */
#include "mcvtgpio-fake.h"

#include <string.h>
#include <unistd.h>

#include <glib-unix.h>

G_DEFINE_QUARK (mcvt-gpio-lines-error-quark, mcvt_gpio_lines_error)

struct _McvtGpioLines {
  gint unused;
};

/* Under the lock: the element's streaming and watcher threads and the test. */
static GMutex lock;
static gboolean busy[FAKE_GPIO_N_LINES];
static gint levels[FAKE_GPIO_N_LINES];   /* physical; -1: not an output */
static gboolean input_level, kernel_debounces, fail_sets, opened;
static guint sets;
static McvtGpioLinesConfig config;
static gint edge_pipe[2] = { -1, -1 };
static McvtGpioLines the_lines;

void
fake_gpio_reset (void)
{
  g_mutex_lock (&lock);
  memset (busy, 0, sizeof busy);
  for (guint i = 0; i < FAKE_GPIO_N_LINES; i++)
    levels[i] = -1;
  input_level = kernel_debounces = fail_sets = opened = FALSE;
  sets = 0;
  g_mutex_unlock (&lock);
}

void
fake_gpio_set_busy (guint offset)
{
  g_mutex_lock (&lock);
  busy[offset] = TRUE;
  g_mutex_unlock (&lock);
}

void
fake_gpio_set_input_level (gboolean high)
{
  g_mutex_lock (&lock);
  input_level = high;
  g_mutex_unlock (&lock);
}

void
fake_gpio_set_kernel_debounces (gboolean debounces)
{
  g_mutex_lock (&lock);
  kernel_debounces = debounces;
  g_mutex_unlock (&lock);
}

void
fake_gpio_fail_sets (gboolean fail)
{
  g_mutex_lock (&lock);
  fail_sets = fail;
  g_mutex_unlock (&lock);
}

gint
fake_gpio_level (guint offset)
{
  gint level;

  g_mutex_lock (&lock);
  level = levels[offset];
  g_mutex_unlock (&lock);
  return level;
}

guint
fake_gpio_sets (void)
{
  guint n;

  g_mutex_lock (&lock);
  n = sets;
  g_mutex_unlock (&lock);
  return n;
}

gboolean
fake_gpio_open (void)
{
  gboolean o;

  g_mutex_lock (&lock);
  o = opened;
  g_mutex_unlock (&lock);
  return o;
}

McvtGpioLinesConfig
fake_gpio_config (void)
{
  McvtGpioLinesConfig c;

  g_mutex_lock (&lock);
  c = config;
  g_mutex_unlock (&lock);
  return c;
}

void
fake_gpio_edge (guint64 timestamp_ns, gboolean high)
{
  McvtGpioRawEdge edge = { timestamp_ns, high };

  g_assert (edge_pipe[1] >= 0);
  g_assert (write (edge_pipe[1], &edge, sizeof edge) == sizeof edge);
}

/* ------------------------------------------------------ the interface */

const gchar *
mcvt_gpio_lines_backend (void)
{
  return "fake";
}

static gboolean
check (gint offset, const gchar *what, GError **error)
{
  if (offset >= FAKE_GPIO_N_LINES) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_NO_LINE,
        "%s %d: fakechip (fake-label) has no such line", what, offset);
    return FALSE;
  }
  if (busy[offset]) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_BUSY,
        "%s %d of fakechip (fake-label) is busy: used by someone", what, offset);
    return FALSE;
  }
  return TRUE;
}

McvtGpioLines *
mcvt_gpio_lines_open (const gchar *chip, const McvtGpioLinesConfig *c, GError **error)
{
  g_mutex_lock (&lock);
  g_assert (!opened);
  if (strcmp (chip, "fakechip") != 0 && strcmp (chip, "fake-label") != 0) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_NO_CHIP,
        "No GPIO chip \"%s\": no chip of that path, name, number or label on this machine",
        chip);
    goto fail;
  }
  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++)
    if (c->outputs[i] >= 0 && !check (c->outputs[i], mcvt_gpio_output_name (i), error))
      goto fail;
  if (c->input >= 0 && !check (c->input, "trigger-line", error))
    goto fail;
  config = *c;
  config.consumer = NULL;     /* the element's string, not ours to keep */
  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++)
    if (c->outputs[i] >= 0)
      levels[c->outputs[i]] = c->active_low ? 1 : 0;   /* requested inactive */
  if (c->input >= 0)
    g_assert (g_unix_open_pipe (edge_pipe, FD_CLOEXEC, NULL));
  sets = 0;
  opened = TRUE;
  g_mutex_unlock (&lock);
  return &the_lines;

fail:
  g_mutex_unlock (&lock);
  return NULL;
}

const gchar *
mcvt_gpio_lines_chip_text (McvtGpioLines *lines)
{
  return "fakechip (fake-label)";
}

gboolean
mcvt_gpio_lines_kernel_debounces (McvtGpioLines *lines)
{
  gboolean d;

  g_mutex_lock (&lock);
  d = kernel_debounces;
  g_mutex_unlock (&lock);
  return d;
}

gboolean
mcvt_gpio_lines_set (McvtGpioLines *lines, McvtGpioOutput output, gboolean active,
    GError **error)
{
  gboolean ok = TRUE;

  g_mutex_lock (&lock);
  g_assert (opened && config.outputs[output] >= 0);
  if (fail_sets) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_FAILED,
        "%s %d of fakechip (fake-label): cannot set it: No such device",
        mcvt_gpio_output_name (output), config.outputs[output]);
    ok = FALSE;
  } else {
    levels[config.outputs[output]] = config.active_low ? !active : !!active;
    sets++;
  }
  g_mutex_unlock (&lock);
  return ok;
}

gboolean
mcvt_gpio_lines_input_level (McvtGpioLines *lines, gboolean *high, GError **error)
{
  g_mutex_lock (&lock);
  *high = input_level;
  g_mutex_unlock (&lock);
  return TRUE;
}

gint
mcvt_gpio_lines_input_fd (McvtGpioLines *lines)
{
  return edge_pipe[0];
}

gint
mcvt_gpio_lines_read_edges (McvtGpioLines *lines, McvtGpioRawEdge *edges, guint max,
    GError **error)
{
  gssize n = read (edge_pipe[0], edges, max * sizeof *edges);

  g_assert (n > 0 && n % sizeof *edges == 0);
  return n / sizeof *edges;
}

void
mcvt_gpio_lines_close (McvtGpioLines *lines)
{
  if (!lines)
    return;
  g_mutex_lock (&lock);
  g_assert (opened);
  opened = FALSE;
  for (guint i = 0; i < 2; i++)
    if (edge_pipe[i] >= 0) {
      close (edge_pipe[i]);
      edge_pipe[i] = -1;
    }
  g_mutex_unlock (&lock);
}
