/* A start box against the frame it is given on. */
#include "mcvt.h"

#include "error.h"

#include <math.h>

/* At least this share of a start box must lie in the frame: a filter
 * trained on a patch that is mostly border padding learns the border, and
 * the Siamese template embeds it (a box half out of view is still a target
 * half seen). */
#define MIN_INSIDE 0.5

McvtStatus
mcvt_box_clip (const McvtBox *box, int width, int height, McvtBox *clipped, McvtError *error)
{
  if (!box || !clipped)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "no box given");
  if (!isfinite (box->x) || !isfinite (box->y) || !isfinite (box->width)
      || !isfinite (box->height))
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT, "box has a non-finite coordinate");
  if (box->width < 1 || box->height < 1)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "box %gx%g is smaller than one pixel", box->width, box->height);

  double x0 = fmax (box->x, 0), y0 = fmax (box->y, 0);
  double x1 = fmin (box->x + box->width, width), y1 = fmin (box->y + box->height, height);
  double inside = x1 > x0 && y1 > y0 ? (x1 - x0) * (y1 - y0) / (box->width * box->height) : 0;
  if (inside < MIN_INSIDE || x1 - x0 < 1 || y1 - y0 < 1)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "box (%g, %g, %g, %g) is %s the %dx%d image (%.0f %% of it inside, at least "
        "%.0f %% must be)", box->x, box->y, box->width, box->height,
        inside > 0 ? "mostly outside" : "outside", width, height, 100 * inside,
        100 * MIN_INSIDE);
  *clipped = (McvtBox) { x0, y0, x1 - x0, y1 - y0 };
  return MCVT_OK;
}
