/* The camera's motion between two frames, as one homography of the whole
 * image (the ground seen from a UAV is close to a plane, and a tilting
 * camera sees it in perspective), estimated from corners tracked by optical
 * flow on downsampled gray frames. The tracker uses it while the target is
 * lost, so that the held track stays over the same piece of ground, at the
 * size the camera's zoom gives it, when a UAV's camera pans or climbs. */
#ifndef MCVT_CAMERA_MOTION_H
#define MCVT_CAMERA_MOTION_H

#include "mcvt.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A homography in frame pixels, row-major: (x', y', w') = m (x, y, 1). */
typedef struct {
  double m[9];
} McvtHomography;

typedef struct _McvtCameraMotion McvtCameraMotion;

McvtCameraMotion *mcvt_camera_motion_new (void);
void mcvt_camera_motion_free (McvtCameraMotion *motion);

/* Keeps @image as the frame the next step measures from. */
void mcvt_camera_motion_start (McvtCameraMotion *motion, const McvtImage *image);

/* The transform that maps points of the frame kept last onto @image, which
 * is kept in its place (measured or not). Returns 1 when it could be
 * measured; 0 (and the identity) before any start, on a frame of another
 * size, when too few corners were found or agreed on one motion (a blank or
 * blurred frame, a picture without a rigid background), or when the fit is
 * not a camera's motion (not finite, mirrored, reaching a horizon inside
 * the frame, or zooming outside 0.7-1.4). */
int mcvt_camera_motion_step (McvtCameraMotion *motion, const McvtImage *image,
    McvtHomography *transform);

/* Maps the point (*@x, *@y) by @transform and returns the zoom there: the
 * factor by which the transform scales lengths around the point (the square
 * root of its Jacobian's determinant). */
double mcvt_homography_apply (const McvtHomography *transform, double *x, double *y);

#ifdef __cplusplus
}
#endif

#endif
