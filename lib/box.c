/* A start box against the frame it is given on. */
#include "mcvt.h"

#include "error.h"

#include <math.h>

/* At least this share of a start box must lie in the frame: a filter
 * trained on a patch that is mostly border padding learns the border, and
 * the Siamese template embeds it (a box half out of view is still a target
 * half seen). */
#define MIN_INSIDE 0.5

/* One axis of a box at @pos, @size long, cut to 0..@frame: *@start and
 * *@len. A side inside the frame keeps its value: (pos + size) - pos need
 * not be size in doubles (7 + 7.8 - 7 is 7.800000000000001), and a box
 * wholly inside must come back as it is, or mcvt_init_request_fit() warns
 * that it was cut. */
static void
clip_axis (double pos, double size, int frame, double *start, double *len)
{
  double end = pos + size;

  if (pos >= 0 && end <= frame) {
    *start = pos;
    *len = size;
  } else {
    *start = fmax (pos, 0);
    *len = fmin (end, frame) - *start;
  }
}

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

  double x0, cw, y0, ch;
  clip_axis (box->x, box->width, width, &x0, &cw);
  clip_axis (box->y, box->height, height, &y0, &ch);
  double inside = cw > 0 && ch > 0 ? cw * ch / (box->width * box->height) : 0;
  if (inside < MIN_INSIDE || cw < 1 || ch < 1)
    return mcvt_set_error (error, MCVT_ERROR_INVALID_ARGUMENT,
        "box (%g, %g, %g, %g) is %s the %dx%d image (%.0f %% of it inside, at least "
        "%.0f %% must be)", box->x, box->y, box->width, box->height,
        inside > 0 ? "mostly outside" : "outside", width, height, 100 * inside,
        100 * MIN_INSIDE);
  *clipped = (McvtBox) { x0, y0, cw, ch };
  return MCVT_OK;
}
