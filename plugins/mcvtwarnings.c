#include "mcvtwarnings.h"

McvtWarningFate
mcvt_warning_count (guint *count, GMutex *lock)
{
  guint n;

  g_mutex_lock (lock);
  n = ++*count;
  g_mutex_unlock (lock);
  if (n > MCVT_POSTED_WARNINGS)
    return MCVT_WARNING_LOG;
  return n == MCVT_POSTED_WARNINGS ? MCVT_WARNING_POST_LAST : MCVT_WARNING_POST;
}
