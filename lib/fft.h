/* 2-D discrete Fourier transforms of real maps, through FFTW (single
 * precision; docs/design.md has the measurement against OpenCV's cv::dft
 * that chose it). Spectra are full rows x cols arrays of complex values
 * stored as interleaved (re, im) floats, the layout of C99 float complex.
 * Safe to call from several threads at once. */
#ifndef MCVT_FFT_H
#define MCVT_FFT_H

/* Forward transform of a real rows x cols map (row-major) into its full
 * complex spectrum @out (rows x cols complex, 2 * rows * cols floats). */
void mcvt_fft2_forward (const float *in, int rows, int cols, float *out);

/* Inverse transform of a conjugate-symmetric full spectrum into a real map,
 * scaled by 1 / (rows * cols) so that inverse(forward(x)) == x. Only the
 * columns 0 .. cols / 2 of @in are read (the others are their mirror), and
 * @in is used as work space: its content is lost. */
void mcvt_fft2_inverse (float *in, int rows, int cols, float *out);

/* The smallest n' >= n whose only prime factors are 2, 3 and 5, where the
 * transform is fastest. */
int mcvt_fft_good_size (int n);

#endif
