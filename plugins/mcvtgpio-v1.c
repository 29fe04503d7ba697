/* mcvtgpio-lines.h over libgpiod 1.x (1.5 on: the bias flags), one
 * gpiod_line per requested line. The v1 API has no debounce setting (the
 * kernel's debouncer came with uAPI v2, which libgpiod 1.x does not use),
 * so the element debounces the input in software. */
#include "mcvtgpio-lines.h"

#include <errno.h>
#include <time.h>

#include <gpiod.h>

G_DEFINE_QUARK (mcvt-gpio-lines-error-quark, mcvt_gpio_lines_error)

struct _McvtGpioLines {
  struct gpiod_chip *chip;
  gchar *chip_text;
  struct gpiod_line *outputs[MCVT_GPIO_N_OUTPUTS];
  struct gpiod_line *input;
};

const gchar *
mcvt_gpio_lines_backend (void)
{
  static gsize text;

  if (g_once_init_enter (&text))
    g_once_init_leave (&text, (gsize) g_strdup_printf ("libgpiod %s (v1 API)",
            gpiod_version_string ()));
  return (const gchar *) text;
}

/* The line at @offset, checked free; @what names it ("tracking-line") in
 * the messages. */
static struct gpiod_line *
get_free_line (McvtGpioLines *lines, gint offset, const gchar *what, GError **error)
{
  struct gpiod_line *line;

  if ((guint) offset >= gpiod_chip_num_lines (lines->chip)) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_NO_LINE,
        "%s %d: %s has no such line (it has lines 0 to %u)", what, offset, lines->chip_text,
        gpiod_chip_num_lines (lines->chip) - 1);
    return NULL;
  }
  line = gpiod_chip_get_line (lines->chip, offset);
  if (!line) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_FAILED,
        "%s %d of %s: cannot read the line: %s", what, offset, lines->chip_text,
        g_strerror (errno));
    return NULL;
  }
  if (gpiod_line_is_used (line)) {
    const gchar *consumer = gpiod_line_consumer (line);
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_BUSY,
        "%s %d of %s is busy: used by %s", what, offset, lines->chip_text,
        consumer ? consumer : "the kernel or another process (no consumer name)");
    return NULL;
  }
  return line;
}

/* A failed request: EBUSY when another user took the line since the check. */
static void
set_request_error (McvtGpioLines *lines, gint offset, const gchar *what, GError **error)
{
  int err = errno;

  g_set_error (error, MCVT_GPIO_LINES_ERROR,
      err == EBUSY ? MCVT_GPIO_LINES_ERROR_BUSY : MCVT_GPIO_LINES_ERROR_FAILED,
      "%s %d of %s: the request was refused: %s", what, offset, lines->chip_text,
      g_strerror (err));
}

static int
bias_flags (McvtGpioBias bias)
{
  switch (bias) {
    case MCVT_GPIO_BIAS_AS_IS:
      return 0;
    case MCVT_GPIO_BIAS_PULL_UP:
      return GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_UP;
    case MCVT_GPIO_BIAS_PULL_DOWN:
      return GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_DOWN;
    case MCVT_GPIO_BIAS_DISABLED:
      return GPIOD_LINE_REQUEST_FLAG_BIAS_DISABLE;
  }
  g_return_val_if_reached (0);
}

McvtGpioLines *
mcvt_gpio_lines_open (const gchar *chip, const McvtGpioLinesConfig *config, GError **error)
{
  McvtGpioLines *lines = g_new0 (McvtGpioLines, 1);
  int out_flags = config->active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;

  /* A path, a name, a number or a label: libgpiod 1.x guesses which. */
  lines->chip = gpiod_chip_open_lookup (chip);
  if (!lines->chip) {
    int err = errno;
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_NO_CHIP,
        "No GPIO chip \"%s\": %s", chip, err == ENOENT ? "no chip of that path, name, "
        "number or label on this machine" : g_strerror (err));
    g_free (lines);
    return NULL;
  }
  lines->chip_text = g_strdup_printf ("%s (%s)", gpiod_chip_name (lines->chip),
      gpiod_chip_label (lines->chip));

  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++) {
    const gchar *what = mcvt_gpio_output_name (i);
    struct gpiod_line *line;

    if (config->outputs[i] < 0)
      continue;
    if (!(line = get_free_line (lines, config->outputs[i], what, error)))
      goto fail;
    /* Logical 0: inactive until the first frame says otherwise. */
    if (gpiod_line_request_output_flags (line, config->consumer, out_flags, 0) < 0) {
      set_request_error (lines, config->outputs[i], what, error);
      goto fail;
    }
    lines->outputs[i] = line;
  }
  if (config->input >= 0) {
    struct gpiod_line *line = get_free_line (lines, config->input, "trigger-line", error);

    if (!line)
      goto fail;
    if (gpiod_line_request_both_edges_events_flags (line, config->consumer,
            bias_flags (config->bias)) < 0) {
      set_request_error (lines, config->input, "trigger-line", error);
      goto fail;
    }
    lines->input = line;
  }
  return lines;

fail:
  mcvt_gpio_lines_close (lines);
  return NULL;
}

const gchar *
mcvt_gpio_lines_chip_text (McvtGpioLines *lines)
{
  return lines->chip_text;
}

gboolean
mcvt_gpio_lines_kernel_debounces (McvtGpioLines *lines)
{
  return FALSE;
}

gboolean
mcvt_gpio_lines_set (McvtGpioLines *lines, McvtGpioOutput output, gboolean active,
    GError **error)
{
  g_return_val_if_fail (lines->outputs[output] != NULL, FALSE);
  if (gpiod_line_set_value (lines->outputs[output], active ? 1 : 0) < 0) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_FAILED,
        "%s %u of %s: cannot set it: %s", mcvt_gpio_output_name (output),
        gpiod_line_offset (lines->outputs[output]), lines->chip_text, g_strerror (errno));
    return FALSE;
  }
  return TRUE;
}

gboolean
mcvt_gpio_lines_input_level (McvtGpioLines *lines, gboolean *high, GError **error)
{
  int value;

  g_return_val_if_fail (lines->input != NULL, FALSE);
  if ((value = gpiod_line_get_value (lines->input)) < 0) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_FAILED,
        "trigger-line %u of %s: cannot read it: %s", gpiod_line_offset (lines->input),
        lines->chip_text, g_strerror (errno));
    return FALSE;
  }
  *high = value == 1;
  return TRUE;
}

gint
mcvt_gpio_lines_input_fd (McvtGpioLines *lines)
{
  return lines->input ? gpiod_line_event_get_fd (lines->input) : -1;
}

gint
mcvt_gpio_lines_read_edges (McvtGpioLines *lines, McvtGpioRawEdge *edges, guint max,
    GError **error)
{
  struct gpiod_line_event events[16];
  int n;

  g_return_val_if_fail (lines->input != NULL, -1);
  n = gpiod_line_event_read_multiple (lines->input, events, MIN (max, G_N_ELEMENTS (events)));
  if (n < 0) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_FAILED,
        "trigger-line %u of %s: cannot read its events: %s", gpiod_line_offset (lines->input),
        lines->chip_text, g_strerror (errno));
    return -1;
  }
  /* The v1 uAPI stamps events with CLOCK_MONOTONIC since Linux 5.7 (with
   * CLOCK_REALTIME before: Debian 12 has 6.1). */
  for (int i = 0; i < n; i++) {
    edges[i].timestamp_ns = (guint64) events[i].ts.tv_sec * G_GUINT64_CONSTANT (1000000000)
        + (guint64) events[i].ts.tv_nsec;
    edges[i].rising = events[i].event_type == GPIOD_LINE_EVENT_RISING_EDGE;
  }
  return n;
}

void
mcvt_gpio_lines_close (McvtGpioLines *lines)
{
  if (!lines)
    return;
  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++)
    if (lines->outputs[i])
      gpiod_line_release (lines->outputs[i]);
  if (lines->input)
    gpiod_line_release (lines->input);
  /* Closing the chip releases whatever is still requested, too. */
  gpiod_chip_close (lines->chip);
  g_free (lines->chip_text);
  g_free (lines);
}
