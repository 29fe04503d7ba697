/* From the tracker's fused map to the GstMcvtResponseMeta of a frame. */
#ifndef MCVT_RESPONSE_MAP_H
#define MCVT_RESPONSE_MAP_H

#include "gstmcvtmeta.h"
#include "mcvt.h"

G_BEGIN_DECLS

/* The response-map property of mcvttrack and mcvtfusion: off, so that a
 * normal run pays nothing. */
#define MCVT_RESPONSE_MAP_DEFAULT FALSE
GParamSpec *mcvt_response_param_response_map (void);

/* Attaches to the writable @buffer a GstMcvtResponseMeta for @track_id
 * holding @tracker's last fused map (mcvt_tracker_fused_map): unwrapped
 * from FFT order so that zero displacement is at the centre, reduced by the
 * smallest integer factor that brings both sides to at most
 * GST_MCVT_RESPONSE_MAX_SIDE (the maximum of each block: the peak, a few
 * pixels wide, survives what an average would flatten), then rescaled to
 * 0..1. Returns NULL, attaching nothing, when the tracker has no fused map
 * (before the first fused frame of a track). */
GstMcvtResponseMeta *mcvt_response_attach (GstBuffer *buffer, guint track_id,
    const McvtTracker *tracker);

G_END_DECLS

#endif
