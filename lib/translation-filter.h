/* One fDSST translation filter (Danelljan et al., "Discriminative Scale Space
 * Tracking", PAMI 2017): a multi-channel correlation filter learnt in the
 * Fourier domain on PCA-compressed features. MCVT runs one per cue. */
#ifndef MCVT_TRANSLATION_FILTER_H
#define MCVT_TRANSLATION_FILTER_H

#include <complex.h>

#include "mcvt.h"

typedef struct {
  int rows, cols;              /* feature grid (cells) */
  int dims;                    /* feature channels */
  int compressed;              /* channels after PCA; == dims: no compression */
  int trained;

  float *appearance;           /* dims x rows x cols: running mean of the training samples */
  float *projection;           /* dims x compressed, row-major: the PCA basis */
  float complex *numerator;    /* compressed x rows x cols */
  float *denominator;          /* rows x cols */

  /* work buffers, sized once */
  float *projected;            /* compressed x rows x cols */
  float complex *spectrum;     /* compressed x rows x cols */
  double *covariance, *eigenvalues;                 /* dims x dims, dims */
  double *basis;                                    /* dims x dims: last frame's eigenvectors */
  double *rotation, *product;                       /* dims x dims work space */
} McvtTranslationFilter;

/* Allocates the filter's buffers for @dims-channel features on a @rows x
 * @cols grid compressed to @compressed channels (1 <= compressed <= dims). */
McvtStatus mcvt_translation_filter_init (McvtTranslationFilter *filter,
    int rows, int cols, int dims, int compressed, McvtError *error);

/* Frees the buffers (the struct itself is the caller's). */
void mcvt_translation_filter_clear (McvtTranslationFilter *filter);

/* Learns from @features (dims planes) with the desired response spectrum
 * @label_spectrum and the cosine @window (rows x cols); the first call
 * learns with rate 1, later ones blend with @learning_rate. The PCA basis is
 * recomputed from the running appearance each time, as in fDSST. */
void mcvt_translation_filter_train (McvtTranslationFilter *filter,
    const float *features, const float *window,
    const float complex *label_spectrum, double learning_rate);

/* The response spectrum (rows x cols complex) of @features:
 * sum_c numerator_c * X_c / (denominator + lambda). */
void mcvt_translation_filter_respond (McvtTranslationFilter *filter,
    const float *features, const float *window, double lambda,
    float complex *response);

#endif
