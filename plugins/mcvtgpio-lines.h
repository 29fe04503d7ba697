/* mcvtgpio's GPIO lines: one chip, up to MCVT_GPIO_N_OUTPUTS output lines
 * and one input line watched for edges. One interface, two backends chosen
 * at configure time: mcvtgpio-v1.c over libgpiod 1.x (Debian 12, Raspberry
 * Pi OS bookworm), mcvtgpio-v2.c over libgpiod 2.x (Debian 13), whose API
 * is not the v1 one (requests go through line settings, line config and
 * request config). Neither is thread-safe: the element calls the outputs
 * from its streaming thread and the input from its watcher thread only
 * between open and close, which it makes on neither. */
#ifndef MCVT_GPIO_LINES_H
#define MCVT_GPIO_LINES_H

#include <glib.h>

#include "mcvtgpiologic.h"

G_BEGIN_DECLS

/* Why mcvt_gpio_lines_open() failed: the first three are what the
 * element's on-missing property lets it pass over. */
typedef enum {
  MCVT_GPIO_LINES_ERROR_NO_CHIP,     /* no chip by that path, name, number or label; or it cannot be opened */
  MCVT_GPIO_LINES_ERROR_NO_LINE,     /* the chip has no line at that offset */
  MCVT_GPIO_LINES_ERROR_BUSY,        /* the line is used by the kernel or another process */
  MCVT_GPIO_LINES_ERROR_FAILED,      /* any other failure (the request refused, an I/O error) */
} McvtGpioLinesError;

#define MCVT_GPIO_LINES_ERROR (mcvt_gpio_lines_error_quark ())
GQuark mcvt_gpio_lines_error_quark (void);

/* The input's bias (the trigger-bias property). */
typedef enum {
  MCVT_GPIO_BIAS_AS_IS,
  MCVT_GPIO_BIAS_PULL_UP,
  MCVT_GPIO_BIAS_PULL_DOWN,
  MCVT_GPIO_BIAS_DISABLED,
} McvtGpioBias;

/* What to request. */
typedef struct {
  const gchar *consumer;                   /* the name the kernel shows as the lines' user */
  gint outputs[MCVT_GPIO_N_OUTPUTS];       /* offsets, -1: not requested */
  gboolean active_low;                     /* of the outputs: active drives the line low */
  gint input;                              /* offset, -1: none */
  McvtGpioBias bias;
  guint debounce_us;                       /* asked of the kernel where the API can (v2) */
} McvtGpioLinesConfig;

/* One raw edge of the input, as the kernel timestamped it (CLOCK_MONOTONIC). */
typedef struct {
  guint64 timestamp_ns;
  gboolean rising;
} McvtGpioRawEdge;

typedef struct _McvtGpioLines McvtGpioLines;

/* The backend's name and libgpiod's version, e.g. "libgpiod 1.6.3 (v1 API)". */
const gchar *mcvt_gpio_lines_backend (void);

/* Opens @chip (a path such as /dev/gpiochip4, a name gpiochip4, a number 4,
 * or a chip label such as pinctrl-rp1) and requests @config's lines: the
 * outputs as outputs, logically inactive, the input as an input with both
 * edges detected (the debouncer follows the level, whatever edge
 * triggers). NULL with @error set (McvtGpioLinesError, a message naming
 * the chip and the line) on failure, nothing left requested. */
McvtGpioLines *mcvt_gpio_lines_open (const gchar *chip, const McvtGpioLinesConfig *config,
    GError **error);

/* The chip's name and label, e.g. "gpiochip0 (pinctrl-bcm2711)", for
 * messages; owned by @lines. */
const gchar *mcvt_gpio_lines_chip_text (McvtGpioLines *lines);

/* Whether the kernel debounces the input itself (v2 with debounce_us > 0:
 * in the chip's hardware where it has it, else in the kernel's software
 * debouncer); the element then does not debounce it a second time. */
gboolean mcvt_gpio_lines_kernel_debounces (McvtGpioLines *lines);

/* Sets output @output (requested: its offset was not -1) to the logical
 * @active; FALSE with @error on failure. */
gboolean mcvt_gpio_lines_set (McvtGpioLines *lines, McvtGpioOutput output, gboolean active,
    GError **error);

/* The input's level now (TRUE: high), for the debouncer's start; FALSE with
 * @error on failure. */
gboolean mcvt_gpio_lines_input_level (McvtGpioLines *lines, gboolean *high, GError **error);

/* The file descriptor that becomes readable when input edges are queued,
 * to poll; -1 without an input. Owned by @lines. */
gint mcvt_gpio_lines_input_fd (McvtGpioLines *lines);

/* Reads the queued input edges into @edges (at most @max; call when the fd
 * is readable, it blocks otherwise): their number, or -1 with @error. */
gint mcvt_gpio_lines_read_edges (McvtGpioLines *lines, McvtGpioRawEdge *edges, guint max,
    GError **error);

/* Releases the lines (the outputs stay as last set until the kernel or
 * the next user changes them: set them inactive first) and closes the chip. */
void mcvt_gpio_lines_close (McvtGpioLines *lines);

G_END_DECLS

#endif
