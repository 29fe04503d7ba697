/* mcvtgpio's decisions as pure functions (mcvtgpiologic.h). */
#include "mcvtgpiologic.h"

#include <math.h>

const gchar *
mcvt_gpio_output_name (McvtGpioOutput output)
{
  static const gchar *const names[MCVT_GPIO_N_OUTPUTS] = {
    [MCVT_GPIO_OUT_TRACKING] = "tracking-line",
    [MCVT_GPIO_OUT_DOUBTFUL] = "doubtful-line",
    [MCVT_GPIO_OUT_LOST] = "lost-line",
  };

  g_return_val_if_fail (output < MCVT_GPIO_N_OUTPUTS, NULL);
  return names[output];
}

gboolean
mcvt_gpio_state_is_confirmed (GstMcvtState state)
{
  switch (state) {
    case GST_MCVT_STATE_TRACKING:
    case GST_MCVT_STATE_VERIFIED:
    case GST_MCVT_STATE_CORRECTED:
    case GST_MCVT_STATE_REACQUIRED:
      return TRUE;
    case GST_MCVT_STATE_NOT_INITIALISED:
    case GST_MCVT_STATE_DOUBTFUL:
    case GST_MCVT_STATE_LOST:
      break;
  }
  return FALSE;
}

void
mcvt_gpio_levels_for_meta (const GstMcvtMeta *meta, gboolean levels[MCVT_GPIO_N_OUTPUTS])
{
  for (guint i = 0; i < MCVT_GPIO_N_OUTPUTS; i++)
    levels[i] = FALSE;
  if (!meta)
    return;
  levels[MCVT_GPIO_OUT_TRACKING] = mcvt_gpio_state_is_confirmed (meta->state);
  levels[MCVT_GPIO_OUT_DOUBTFUL] = meta->state == GST_MCVT_STATE_DOUBTFUL;
  levels[MCVT_GPIO_OUT_LOST] = meta->state == GST_MCVT_STATE_LOST;
}

/* ------------------------------------------------------------- debounce */

void
mcvt_debounce_init (McvtDebounce *d, guint64 period_ns, gboolean level)
{
  *d = (McvtDebounce) { .period_ns = period_ns, .level = !!level };
}

void
mcvt_debounce_edge (McvtDebounce *d, guint64 t_ns, gboolean level)
{
  /* Back at the debounced level before settling: a bounce, nothing
   * changed. Otherwise the period starts again from this edge. */
  d->pending = !!level != d->level;
  d->pending_since = t_ns;
}

McvtGpioEdge
mcvt_debounce_settle (McvtDebounce *d, guint64 now_ns)
{
  /* now_ns < pending_since: the edges of a batch are settled at the next
   * one's timestamp; a clock read before the last edge has not settled it. */
  if (!d->pending || now_ns < d->pending_since || now_ns - d->pending_since < d->period_ns)
    return MCVT_GPIO_EDGE_NONE;
  d->pending = FALSE;
  d->level = !d->level;
  return d->level ? MCVT_GPIO_EDGE_RISING : MCVT_GPIO_EDGE_FALLING;
}

McvtGpioEdge
mcvt_debounce_feed (McvtDebounce *d, guint64 t_ns, gboolean level)
{
  McvtGpioEdge settled = mcvt_debounce_settle (d, t_ns);

  mcvt_debounce_edge (d, t_ns, level);
  return settled;
}

gint64
mcvt_debounce_wait_ns (const McvtDebounce *d, guint64 now_ns)
{
  guint64 due;

  if (!d->pending)
    return -1;
  due = d->pending_since + d->period_ns;
  return now_ns >= due ? 0 : (gint64) (due - now_ns);
}

/* --------------------------------------------------------- the trigger */

gboolean
mcvt_gpio_edge_triggers (McvtGpioTriggerEdge which, McvtGpioEdge edge)
{
  switch (which) {
    case MCVT_GPIO_TRIGGER_RISING:
      return edge == MCVT_GPIO_EDGE_RISING;
    case MCVT_GPIO_TRIGGER_FALLING:
      return edge == MCVT_GPIO_EDGE_FALLING;
    case MCVT_GPIO_TRIGGER_BOTH:
      return edge != MCVT_GPIO_EDGE_NONE;
  }
  return FALSE;
}
