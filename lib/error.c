#include "error.h"

#include <stdarg.h>
#include <stdio.h>

McvtStatus
mcvt_set_error (McvtError *error, McvtStatus code, const char *format, ...)
{
  if (error) {
    va_list args;
    va_start (args, format);
    error->code = code;
    vsnprintf (error->message, sizeof error->message, format, args);
    va_end (args);
  }
  return code;
}
