/* mcvtgpio: the track's state on GPIO output lines, a GPIO input that
 * starts or cancels the track (docs/plugins.md). */
#ifndef GST_MCVT_GPIO_H
#define GST_MCVT_GPIO_H

#include <gst/base/gstbasetransform.h>
#include <gst/video/video.h>

#include "mcvtgpio-lines.h"
#include "mcvtgpiologic.h"

G_BEGIN_DECLS

/* What the trigger does (trigger-action). */
typedef enum {
  GST_MCVT_GPIO_ACTION_INIT_POINT,     /* start the track on a box of trigger-box-size at trigger-point */
  GST_MCVT_GPIO_ACTION_INIT_LAST_BOX,  /* start it again on the last confirmed box */
  GST_MCVT_GPIO_ACTION_CANCEL,         /* cancel it */
} GstMcvtGpioAction;

/* What a chip or line that cannot be had does (on-missing). */
typedef enum {
  GST_MCVT_GPIO_ON_MISSING_ERROR,      /* an element error: the pipeline does not start */
  GST_MCVT_GPIO_ON_MISSING_WARN,       /* an element warning; frames pass without GPIO */
} GstMcvtGpioOnMissing;

#define GST_TYPE_MCVT_GPIO (gst_mcvt_gpio_get_type ())
G_DECLARE_FINAL_TYPE (GstMcvtGpio, gst_mcvt_gpio, GST, MCVT_GPIO, GstBaseTransform)

struct _GstMcvtGpio {
  GstBaseTransform parent;

  /* Properties: under the object lock. */
  gchar *chip;
  gint outputs[MCVT_GPIO_N_OUTPUTS];   /* tracking-line, doubtful-line, lost-line */
  gboolean active_low;
  gint trigger_line;
  McvtGpioTriggerEdge trigger_edge;
  McvtGpioBias trigger_bias;
  guint debounce_ms;
  GstMcvtGpioAction trigger_action;
  gchar *trigger_point;                /* "x,y", NULL: the frame's centre */
  gdouble point[2];                    /* trigger_point parsed */
  gchar *trigger_box_size;             /* "w,h" */
  gdouble box_size[2];                 /* trigger_box_size parsed */
  gchar *tracker;
  GstMcvtGpioOnMissing on_missing;
  /* Set by the watcher thread, taken by the next frame. */
  guint pending_triggers;

  /* Between start and stop. NULL lines: passing frames without GPIO
   * (on-missing=warn, or the lines failed while playing). */
  McvtGpioLines *lines;
  GstElement *tracker_element;         /* a reference, when trigger-line is set */
  gboolean outputs_failed;             /* streaming thread: stop driving after a failure (warn) */
  gboolean levels[MCVT_GPIO_N_OUTPUTS];
  GstVideoInfo info;
  gboolean have_info;
  GstMcvtBox last_box;                 /* the last box in a confirmed state, since start or flush */
  gboolean have_last_box;
  guint64 frame;

  /* The watcher thread of the input and what only it touches. */
  GThread *watcher;
  gint stop_pipe[2];                   /* a byte written to [1] stops the watcher */
  McvtDebounce debounce;
  McvtGpioTriggerEdge watch_edge;
  gint watch_line;
  GstMcvtGpioOnMissing watch_on_missing;
};

GST_ELEMENT_REGISTER_DECLARE (mcvtgpio);

G_END_DECLS

#endif
