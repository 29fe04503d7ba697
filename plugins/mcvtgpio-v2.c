/* mcvtgpio-lines.h over libgpiod 2.x: all the lines in one request (line
 * settings per kind of line, a line config mapping the offsets to them, a
 * request config naming the consumer). The kernel debounces the input
 * (uAPI v2: in the chip's hardware where it can, else in its own software
 * debouncer), so the element does not debounce it again. Only the 2.0 API
 * is used (no 2.1 additions such as gpiod_line_request_get_chip_name). */
#include "mcvtgpio-lines.h"

#include <errno.h>
#include <string.h>

#include <gpiod.h>

G_DEFINE_QUARK (mcvt-gpio-lines-error-quark, mcvt_gpio_lines_error)

struct _McvtGpioLines {
  struct gpiod_chip *chip;
  gchar *chip_text;
  struct gpiod_line_request *request;
  struct gpiod_edge_event_buffer *events;
  gint outputs[MCVT_GPIO_N_OUTPUTS];
  gint input;
  gboolean kernel_debounces;
};

const gchar *
mcvt_gpio_lines_backend (void)
{
  static gsize text;

  if (g_once_init_enter (&text))
    g_once_init_leave (&text, (gsize) g_strdup_printf ("libgpiod %s (v2 API)",
            gpiod_api_version ()));
  return (const gchar *) text;
}

/* The chip whose label is @label among /dev's GPIO chips, or NULL
 * (errno ENOENT when none has it). */
static struct gpiod_chip *
open_by_label (const gchar *label)
{
  GDir *dir = g_dir_open ("/dev", 0, NULL);
  const gchar *name;
  struct gpiod_chip *found = NULL;

  while (dir && !found && (name = g_dir_read_name (dir))) {
    gchar *path = g_build_filename ("/dev", name, NULL);
    struct gpiod_chip *chip;
    struct gpiod_chip_info *info;

    if (gpiod_is_gpiochip_device (path) && (chip = gpiod_chip_open (path))) {
      if ((info = gpiod_chip_get_info (chip))) {
        if (g_strcmp0 (gpiod_chip_info_get_label (info), label) == 0)
          found = chip;
        gpiod_chip_info_free (info);
      }
      if (!found)
        gpiod_chip_close (chip);
    }
    g_free (path);
  }
  if (dir)
    g_dir_close (dir);
  if (!found)
    errno = ENOENT;
  return found;
}

/* What libgpiod 1.x's gpiod_chip_open_lookup() accepted, so that both
 * backends take the same chip property: a path, a name under /dev, a
 * number, a label. */
static struct gpiod_chip *
open_chip (const gchar *chip)
{
  struct gpiod_chip *opened;
  gchar *path;

  if (strchr (chip, '/'))
    return gpiod_chip_open (chip);
  if (*chip && strspn (chip, "0123456789") == strlen (chip))
    path = g_strconcat ("/dev/gpiochip", chip, NULL);
  else
    path = g_build_filename ("/dev", chip, NULL);
  if (gpiod_is_gpiochip_device (path)) {
    opened = gpiod_chip_open (path);
    g_free (path);
    return opened;
  }
  g_free (path);
  return open_by_label (chip);
}

/* Checks that @offset is a line of the chip and is free; @what names it. */
static gboolean
check_line (McvtGpioLines *lines, gsize num_lines, gint offset, const gchar *what,
    GError **error)
{
  struct gpiod_line_info *info;

  if ((gsize) offset >= num_lines) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_NO_LINE,
        "%s %d: %s has no such line (it has lines 0 to %" G_GSIZE_FORMAT ")", what, offset,
        lines->chip_text, num_lines - 1);
    return FALSE;
  }
  if (!(info = gpiod_chip_get_line_info (lines->chip, offset))) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_FAILED,
        "%s %d of %s: cannot read the line: %s", what, offset, lines->chip_text,
        g_strerror (errno));
    return FALSE;
  }
  if (gpiod_line_info_is_used (info)) {
    const char *consumer = gpiod_line_info_get_consumer (info);
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_BUSY,
        "%s %d of %s is busy: used by %s", what, offset, lines->chip_text,
        consumer ? consumer : "the kernel or another process (no consumer name)");
    gpiod_line_info_free (info);
    return FALSE;
  }
  gpiod_line_info_free (info);
  return TRUE;
}

static enum gpiod_line_bias
line_bias (McvtGpioBias bias)
{
  switch (bias) {
    case MCVT_GPIO_BIAS_AS_IS:
      return GPIOD_LINE_BIAS_AS_IS;
    case MCVT_GPIO_BIAS_PULL_UP:
      return GPIOD_LINE_BIAS_PULL_UP;
    case MCVT_GPIO_BIAS_PULL_DOWN:
      return GPIOD_LINE_BIAS_PULL_DOWN;
    case MCVT_GPIO_BIAS_DISABLED:
      return GPIOD_LINE_BIAS_DISABLED;
  }
  g_return_val_if_reached (GPIOD_LINE_BIAS_AS_IS);
}

/* The request: outputs inactive, the input with both edges, its bias, its
 * debounce and monotonic timestamps. NULL with errno on failure. */
static struct gpiod_line_request *
request_lines (McvtGpioLines *lines, const McvtGpioLinesConfig *config)
{
  struct gpiod_line_settings *out = gpiod_line_settings_new ();
  struct gpiod_line_settings *in = gpiod_line_settings_new ();
  struct gpiod_line_config *line_cfg = gpiod_line_config_new ();
  struct gpiod_request_config *req_cfg = gpiod_request_config_new ();
  struct gpiod_line_request *request = NULL;
  unsigned int offsets[MCVT_GPIO_N_OUTPUTS];
  size_t n = 0;
  int err;

  if (!out || !in || !line_cfg || !req_cfg)
    goto done;
  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++)
    if (config->outputs[i] >= 0)
      offsets[n++] = config->outputs[i];
  if (n > 0) {
    if (gpiod_line_settings_set_direction (out, GPIOD_LINE_DIRECTION_OUTPUT) < 0
        || gpiod_line_settings_set_output_value (out, GPIOD_LINE_VALUE_INACTIVE) < 0)
      goto done;
    gpiod_line_settings_set_active_low (out, config->active_low);
    if (gpiod_line_config_add_line_settings (line_cfg, offsets, n, out) < 0)
      goto done;
  }
  if (config->input >= 0) {
    unsigned int offset = config->input;

    if (gpiod_line_settings_set_direction (in, GPIOD_LINE_DIRECTION_INPUT) < 0
        || gpiod_line_settings_set_edge_detection (in, GPIOD_LINE_EDGE_BOTH) < 0
        || gpiod_line_settings_set_bias (in, line_bias (config->bias)) < 0
        || gpiod_line_settings_set_event_clock (in, GPIOD_LINE_CLOCK_MONOTONIC) < 0)
      goto done;
    gpiod_line_settings_set_debounce_period_us (in, config->debounce_us);
    if (gpiod_line_config_add_line_settings (line_cfg, &offset, 1, in) < 0)
      goto done;
  }
  gpiod_request_config_set_consumer (req_cfg, config->consumer);
  request = gpiod_chip_request_lines (lines->chip, req_cfg, line_cfg);

done:
  err = errno;
  if (req_cfg)
    gpiod_request_config_free (req_cfg);
  if (line_cfg)
    gpiod_line_config_free (line_cfg);
  if (in)
    gpiod_line_settings_free (in);
  if (out)
    gpiod_line_settings_free (out);
  errno = err;
  return request;
}

McvtGpioLines *
mcvt_gpio_lines_open (const gchar *chip, const McvtGpioLinesConfig *config, GError **error)
{
  McvtGpioLines *lines = g_new0 (McvtGpioLines, 1);
  struct gpiod_chip_info *info;
  gsize num_lines;

  lines->input = -1;
  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++)
    lines->outputs[i] = -1;
  lines->chip = open_chip (chip);
  if (!lines->chip) {
    int err = errno;
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_NO_CHIP,
        "No GPIO chip \"%s\": %s", chip, err == ENOENT ? "no chip of that path, name, "
        "number or label on this machine" : g_strerror (err));
    g_free (lines);
    return NULL;
  }
  if (!(info = gpiod_chip_get_info (lines->chip))) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_FAILED,
        "GPIO chip \"%s\": cannot read its information: %s", chip, g_strerror (errno));
    goto fail;
  }
  lines->chip_text = g_strdup_printf ("%s (%s)", gpiod_chip_info_get_name (info),
      gpiod_chip_info_get_label (info));
  num_lines = gpiod_chip_info_get_num_lines (info);
  gpiod_chip_info_free (info);

  /* Checked one by one first: a refused request of several lines does not
   * say which one is in the way. */
  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++)
    if (config->outputs[i] >= 0
        && !check_line (lines, num_lines, config->outputs[i], mcvt_gpio_output_name (i), error))
      goto fail;
  if (config->input >= 0 && !check_line (lines, num_lines, config->input, "trigger-line", error))
    goto fail;

  if (!(lines->request = request_lines (lines, config))) {
    int err = errno;
    g_set_error (error, MCVT_GPIO_LINES_ERROR,
        err == EBUSY ? MCVT_GPIO_LINES_ERROR_BUSY : MCVT_GPIO_LINES_ERROR_FAILED,
        "%s: the request of the lines was refused: %s", lines->chip_text, g_strerror (err));
    goto fail;
  }
  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++)
    lines->outputs[i] = config->outputs[i];
  lines->input = config->input;

  if (lines->input >= 0) {
    struct gpiod_line_info *line = gpiod_chip_get_line_info (lines->chip, lines->input);

    /* What the kernel made of the debounce period, rather than what was
     * asked: the element debounces in software where it is not set. */
    lines->kernel_debounces = line && gpiod_line_info_is_debounced (line);
    if (line)
      gpiod_line_info_free (line);
    if (!(lines->events = gpiod_edge_event_buffer_new (16))) {
      g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_FAILED,
          "%s: no memory for the edge event buffer", lines->chip_text);
      goto fail;
    }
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
  return lines->kernel_debounces;
}

gboolean
mcvt_gpio_lines_set (McvtGpioLines *lines, McvtGpioOutput output, gboolean active,
    GError **error)
{
  g_return_val_if_fail (lines->outputs[output] >= 0, FALSE);
  if (gpiod_line_request_set_value (lines->request, lines->outputs[output],
          active ? GPIOD_LINE_VALUE_ACTIVE : GPIOD_LINE_VALUE_INACTIVE) < 0) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_FAILED,
        "%s %d of %s: cannot set it: %s", mcvt_gpio_output_name (output),
        lines->outputs[output], lines->chip_text, g_strerror (errno));
    return FALSE;
  }
  return TRUE;
}

gboolean
mcvt_gpio_lines_input_level (McvtGpioLines *lines, gboolean *high, GError **error)
{
  enum gpiod_line_value value;

  g_return_val_if_fail (lines->input >= 0, FALSE);
  value = gpiod_line_request_get_value (lines->request, lines->input);
  if (value == GPIOD_LINE_VALUE_ERROR) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_FAILED,
        "trigger-line %d of %s: cannot read it: %s", lines->input, lines->chip_text,
        g_strerror (errno));
    return FALSE;
  }
  /* Not active-low: the logical value is the physical level. */
  *high = value == GPIOD_LINE_VALUE_ACTIVE;
  return TRUE;
}

gint
mcvt_gpio_lines_input_fd (McvtGpioLines *lines)
{
  return lines->input >= 0 ? gpiod_line_request_get_fd (lines->request) : -1;
}

gint
mcvt_gpio_lines_read_edges (McvtGpioLines *lines, McvtGpioRawEdge *edges, guint max,
    GError **error)
{
  int n;

  g_return_val_if_fail (lines->input >= 0, -1);
  n = gpiod_line_request_read_edge_events (lines->request, lines->events,
      MIN (max, gpiod_edge_event_buffer_get_capacity (lines->events)));
  if (n < 0) {
    g_set_error (error, MCVT_GPIO_LINES_ERROR, MCVT_GPIO_LINES_ERROR_FAILED,
        "trigger-line %d of %s: cannot read its events: %s", lines->input, lines->chip_text,
        g_strerror (errno));
    return -1;
  }
  for (int i = 0; i < n; i++) {
    struct gpiod_edge_event *event = gpiod_edge_event_buffer_get_event (lines->events, i);

    edges[i].timestamp_ns = gpiod_edge_event_get_timestamp_ns (event);
    edges[i].rising = gpiod_edge_event_get_event_type (event) == GPIOD_EDGE_EVENT_RISING_EDGE;
  }
  return n;
}

void
mcvt_gpio_lines_close (McvtGpioLines *lines)
{
  if (!lines)
    return;
  if (lines->events)
    gpiod_edge_event_buffer_free (lines->events);
  if (lines->request)
    gpiod_line_request_release (lines->request);
  gpiod_chip_close (lines->chip);
  g_free (lines->chip_text);
  g_free (lines);
}
