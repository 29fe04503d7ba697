/* The two small dense factorisations fDSST needs: the eigenvectors of a
 * feature covariance (the PCA of the translation filter) and an orthonormal
 * basis of a sample matrix (the QR of the scale filter). */
#ifndef MCVT_LINALG_H
#define MCVT_LINALG_H

/* Eigen-decomposition of the symmetric n x n row-major matrix @a by cyclic
 * Jacobi rotations (deterministic; eigenvalues to about 1e-10 relative for the n <= 31
 * used here). @a is overwritten. @values receives the eigenvalues in
 * descending order, @vectors (n x n, row-major) the matching unit
 * eigenvectors as columns. */
void mcvt_symmetric_eigen (double *a, int n, double *values, double *vectors);

/* Orthonormalises the @count vectors of @length floats stored one after
 * the other in @a, in place, by modified Gram-Schmidt (the Q of a thin QR of
 * the matrix whose columns they are). A vector that is (numerically) in the
 * span of the ones before it becomes zero. */
void mcvt_orthonormalise (float *a, int count, int length);

#endif
