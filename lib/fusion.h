/* MCVT's fusion of the cue responses (spec steps 3 and 4): every response is
 * normalised by a 2-D softmax, and the fused map is their element-wise
 * product. */
#ifndef MCVT_FUSION_H
#define MCVT_FUSION_H

#include <stddef.h>

/* out = exp(map) / sum(exp(map)) over @n values. Stable for any value range
 * (the maximum is subtracted first). @out may equal @map. */
void mcvt_softmax (const float *map, size_t n, float *out);

/* out = softmax(maps[0]) (.) softmax(maps[1]) (.) ... over @n_maps maps of
 * @n values. Computed as exp(sum_k maps[k] - sum_k log Z_k), which is the same
 * product without underflow between the factors. Returns the index of its
 * maximum (the first one). */
size_t mcvt_fuse (const float *const *maps, int n_maps, size_t n, float *out);

#endif
