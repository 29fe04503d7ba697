/* Filling an McvtError: every library function that can fail reports through
 * this one helper, so messages are formatted the same way everywhere. */
#ifndef MCVT_ERROR_H
#define MCVT_ERROR_H

#include "mcvt.h"

/* Sets @error (when not NULL) to @code and the printf-style message, and
 * returns @code so callers can write `return mcvt_set_error (...)`. */
McvtStatus mcvt_set_error (McvtError *error, McvtStatus code, const char *format, ...)
    __attribute__ ((format (printf, 3, 4)));

#endif
