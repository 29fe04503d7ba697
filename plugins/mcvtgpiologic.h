/* What mcvtgpio decides, as pure functions with no GPIO and no element:
 * which output lines a track's state drives, the software debouncer of the
 * trigger input, and the box a trigger starts a track on. The element
 * (gstmcvtgpio.c) and the tests call them alike. */
#ifndef MCVT_GPIO_LOGIC_H
#define MCVT_GPIO_LOGIC_H

#include <glib.h>

#include "gstmcvtmeta.h"

G_BEGIN_DECLS

/* The output lines, in the order of McvtGpioLevels' array. */
typedef enum {
  MCVT_GPIO_OUT_TRACKING,
  MCVT_GPIO_OUT_DOUBTFUL,
  MCVT_GPIO_OUT_LOST,
  MCVT_GPIO_N_OUTPUTS,
} McvtGpioOutput;

/* The property name of each output ("tracking-line", ...), for messages. */
const gchar *mcvt_gpio_output_name (McvtGpioOutput output);

/* Whether @state counts as a confirmed track: tracking, verified,
 * corrected, re-acquired (the states tracking-line is active in, and those a
 * box must have been seen in to be the trigger's "last box"). */
gboolean mcvt_gpio_state_is_confirmed (GstMcvtState state);

/* The logical level (TRUE: active) of each output for a frame whose first
 * GstMcvtMeta is @meta (NULL: the frame has none, as frames before a track
 * and after a cancel): tracking while confirmed, doubtful while doubtful,
 * lost while lost; all inactive without a meta or when not-initialised. */
void mcvt_gpio_levels_for_meta (const GstMcvtMeta *meta, gboolean levels[MCVT_GPIO_N_OUTPUTS]);

/* ------------------------------------------------------------- debounce */

/* A raw or debounced edge of the input line. */
typedef enum {
  MCVT_GPIO_EDGE_NONE,
  MCVT_GPIO_EDGE_RISING,
  MCVT_GPIO_EDGE_FALLING,
} McvtGpioEdge;

/* The debouncer of one input line: a level change counts once the line
 * has stayed at the new level for the period, measured on the edges' own
 * timestamps (the kernel's). A bounce back before that cancels it, so a
 * switch that chatters on press and on release gives one edge each way,
 * the period after the last bounce. Period 0: every change counts at once. */
typedef struct {
  guint64 period_ns;
  gboolean level;           /* the debounced level */
  gboolean pending;         /* the raw level differs from it since pending_since */
  guint64 pending_since;    /* the timestamp of the last raw edge */
} McvtDebounce;

/* Starts @d with @period_ns and the line's @level when it was requested. */
void mcvt_debounce_init (McvtDebounce *d, guint64 period_ns, gboolean level);

/* The line changed to @level (TRUE: high) at @t_ns. Call
 * mcvt_debounce_settle (d, t_ns) first, so that a change that had settled
 * before this edge is counted. */
void mcvt_debounce_edge (McvtDebounce *d, guint64 t_ns, gboolean level);

/* The debounced edge the line made by @now_ns, if its pending change has
 * lasted the period by then (once: the change is then the debounced
 * level); MCVT_GPIO_EDGE_NONE otherwise. */
McvtGpioEdge mcvt_debounce_settle (McvtDebounce *d, guint64 now_ns);

/* One raw edge as the watcher meets it, in the order they came: settles
 * what was pending at @t_ns (mcvt_debounce_settle), then records the edge
 * (mcvt_debounce_edge). Returns the edge that settled, if any. After a
 * batch of edges, mcvt_debounce_settle (d, now) settles the last one once
 * its period has passed. */
McvtGpioEdge mcvt_debounce_feed (McvtDebounce *d, guint64 t_ns, gboolean level);

/* Nanoseconds from @now_ns until the pending change settles (0 when it
 * already has), or -1 when nothing is pending: how long the watcher may
 * sleep when no edge comes. */
gint64 mcvt_debounce_wait_ns (const McvtDebounce *d, guint64 now_ns);

/* --------------------------------------------------------- the trigger */

/* Which debounced edges trigger (the trigger-edge property). */
typedef enum {
  MCVT_GPIO_TRIGGER_RISING,
  MCVT_GPIO_TRIGGER_FALLING,
  MCVT_GPIO_TRIGGER_BOTH,
} McvtGpioTriggerEdge;

/* Whether @edge is one @which triggers on. */
gboolean mcvt_gpio_edge_triggers (McvtGpioTriggerEdge which, McvtGpioEdge edge);


G_END_DECLS

#endif
