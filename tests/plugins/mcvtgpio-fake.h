/* An in-process fake of plugins/mcvtgpio-lines.h for test-mcvtgpio-fake.c:
 * one chip, "fakechip" labelled "fake-label", of FAKE_GPIO_N_LINES lines,
 * whose output levels the test reads and whose input edges it writes, so
 * that the element's own code (outputs, watcher thread, debounce, trigger)
 * runs without GPIO hardware. */
#ifndef MCVT_GPIO_FAKE_H
#define MCVT_GPIO_FAKE_H

#include "mcvtgpio-lines.h"

G_BEGIN_DECLS

#define FAKE_GPIO_N_LINES 8

/* Back to a chip with no line requested or busy, the input low, software
 * debouncing, no failure. */
void fake_gpio_reset (void);

/* Line @offset is used by another consumer. */
void fake_gpio_set_busy (guint offset);

/* The input's level when it is requested. */
void fake_gpio_set_input_level (gboolean high);

/* Whether the chip debounces the input itself (libgpiod 2.x's kernel). */
void fake_gpio_set_kernel_debounces (gboolean debounces);

/* Setting an output fails from now on. */
void fake_gpio_fail_sets (gboolean fail);

/* The physical level of line @offset (active-low applied), -1 when it is
 * not requested as an output. */
gint fake_gpio_level (guint offset);

/* How many times an output was set since the lines were requested. */
guint fake_gpio_sets (void);

/* Whether the lines are requested now (between open and close). */
gboolean fake_gpio_open (void);

/* The configuration of the last open. */
McvtGpioLinesConfig fake_gpio_config (void);

/* The input makes a raw edge to @high, stamped @timestamp_ns
 * (CLOCK_MONOTONIC), as the kernel would queue it. */
void fake_gpio_edge (guint64 timestamp_ns, gboolean high);

G_END_DECLS

#endif
