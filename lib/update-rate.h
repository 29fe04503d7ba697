/* The filters' learning rate for an update that comes after frames
 * without one. */
#ifndef MCVT_UPDATE_RATE_H
#define MCVT_UPDATE_RATE_H

#include <math.h>

/* A model updated on every frame at @rate keeps (1 - rate)^k of what it
 * was k frames ago. With the network on its schedule the filters learn only
 * on the frames sent to it, about one in two; at @rate per update their
 * memory would stretch to twice as many frames as the spec's rate gives
 * and a drifting target would be followed half as fast. One update after
 * @frames frames (at least 1) therefore takes 1 - (1 - rate)^frames, the
 * weight @frames updates at @rate would have given the new sample's
 * appearance together, so the model forgets at the spec's pace per frame
 * whatever the schedule (ECO's sparse updates, Danelljan et al. 2017;
 * chosen by docs/protocol.md, "Kept: the filters' rate over the frames
 * since their last update"). */
static inline double
mcvt_update_rate (double rate, int frames)
{
  /* one frame: @rate itself, which 1 - (1 - rate) would round away from */
  return frames <= 1 ? rate : 1 - pow (1 - rate, frames);
}

#endif
