/* The fDSST scale filter: a 1-D correlation filter over a pyramid of fHOG
 * samples of the target at n_scales sizes, compressed by QR, its response
 * interpolated to n_interp_scales (spec step 8). */
#ifndef MCVT_SCALE_FILTER_H
#define MCVT_SCALE_FILTER_H

#include <complex.h>

#include "mcvt.h"

typedef struct {
  int n_scales, n_interp;
  int cell;
  int model_width, model_height;   /* pixels every scale sample is resized to */
  int dims;                        /* fHOG values of one sample */
  int trained;
  double lambda;

  double *size_factors;            /* n_scales: step^(-k..k * n_interp / n_scales) */
  double *interp_factors;          /* n_interp: step^(wrapped index) */
  double *window;                  /* n_scales: Hann */
  double complex *label_spectrum;  /* n_scales */
  double complex *dft;             /* n_scales x n_scales: exp(-2 pi i u k / n_scales) */
  double complex *idft;            /* n_interp x n_interp: exp(2 pi i u j / n_interp) */

  /* n_scales vectors of dims values each, one after the other */
  float *appearance;               /* running mean of the samples */
  float *basis;                    /* orthonormal basis of the appearance */
  float *sample;                   /* the last pyramid sampled ... */
  double sample_key[4];            /* ... at this centre and size */
  float *basis_den;                /* orthonormal basis of the sample */
  double *projected;               /* n_scales x n_scales */
  double complex *spectrum;        /* n_scales x n_scales */
  double complex *interp;          /* n_interp */
  double complex *numerator;       /* n_scales x n_scales */
  double *denominator;             /* n_scales */

  float *patch;                    /* model_height x model_width x 3 */
  void *patch_scratch, *fhog_scratch;
} McvtScaleFilter;

/* Sizes the filter for a target of @target_width x @target_height frame
 * pixels, following @params (scale fields and lambda). */
McvtStatus mcvt_scale_filter_init (McvtScaleFilter *filter,
    const McvtParams *params, double target_width, double target_height,
    McvtError *error);

void mcvt_scale_filter_clear (McvtScaleFilter *filter);

/* Learns the scale pyramid of @image around (@cx, @cy) for a target of
 * @width x @height frame pixels (rate 1 the first time). Called on the frame
 * of the last mcvt_scale_filter_detect() with the same centre and size (the
 * scale did not change), it reuses the pyramid detect sampled. */
void mcvt_scale_filter_train (McvtScaleFilter *filter, const McvtImage *image,
    double cx, double cy, double width, double height, double learning_rate);

/* The factor by which the target of @width x @height at (@cx, @cy) changed
 * size: one of the interpolated scale factors. */
double mcvt_scale_filter_detect (McvtScaleFilter *filter,
    const McvtImage *image, double cx, double cy, double width, double height);

#endif
