/* Warnings a stream can repeat on every buffer (a bad KLV packet, a bad
 * datagram): the first ones go to the bus, where the application sees
 * them, the rest to the debug log only, so that a broken sender cannot
 * flood the bus. */
#ifndef MCVT_WARNINGS_H
#define MCVT_WARNINGS_H

#include <glib.h>

/* How many of one kind go to the bus. */
#define MCVT_POSTED_WARNINGS 10

typedef enum {
  MCVT_WARNING_POST,       /* post it on the bus */
  MCVT_WARNING_POST_LAST,  /* post it, saying that the next ones are only logged */
  MCVT_WARNING_LOG,        /* log it only */
} McvtWarningFate;

/* Counts one more warning in @count, under @lock (the element's lock that
 * guards @count), and says what becomes of it. */
McvtWarningFate mcvt_warning_count (guint *count, GMutex *lock);

#endif
