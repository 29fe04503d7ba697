/* MCVT's fusion of the cue responses (spec steps 3 and 4): every response is
 * normalised by a 2-D softmax, and the fused map is their element-wise
 * product. */
#ifndef MCVT_FUSION_H
#define MCVT_FUSION_H

#include <stddef.h>

#include "mcvt.h"

/* out = exp(map) / sum(exp(map)) over @n values. Stable for any value range
 * (the maximum is subtracted first). @out may equal @map. */
void mcvt_softmax (const float *map, size_t n, float *out);

/* out = softmax(m_0) (.) softmax(m_1) (.) ... over @n_maps (1 to MCVT_N_CUES) maps of @n
 * values, where m_k = maps[k] (MCVT_FUSION_SOFTMAX) or maps[k] rescaled so
 * that its mean is 0 and its peak 1 (MCVT_FUSION_RANGE_SOFTMAX; a flat map
 * is left as it is). The maps are not modified. Computed as
 * exp(sum_k m_k - sum_k log Z_k), the same product without underflow
 * between the factors. Returns the index of its maximum (the first one). */
size_t mcvt_fuse (const float *const *maps, int n_maps, size_t n,
    McvtFusion fusion, float *out);

#endif
