/* The integral sidelobe ratio of a response map (spec step 5): how much of the
 * response's power sits in the main lobe around its peak rather than in the
 * sidelobes. A sharp single peak scores high; a flat or multi-peaked response
 * (occlusion, drift, a look-alike) scores low. */
#ifndef MCVT_ISLR_H
#define MCVT_ISLR_H

#include "mcvt.h"
#include "response.h"

/* Main-lobe radius of the peak: the half-widths where the amplitude falls
 * below peak / sqrt(2), measured (with linear interpolation between samples)
 * along the row and the column through the peak, averaged, rounded up; at
 * least 1. The map is periodic. */
int mcvt_main_lobe_radius (const float *map, int rows, int cols, McvtPeak peak);

/* islr = 10 log10(P_main / (P_total - P_main)), P = sum of squared values,
 * P_main within the main-lobe radius rho of the peak, P_total within
 * 10 rho, both over discs (MCVT_ISLR_2D) or over the row and the column
 * through the peak (MCVT_ISLR_ROW_COLUMN). A region wider than the map is cut
 * to the map (each sample counted once). Returns -INFINITY when the peak is
 * not positive and 100 dB when there is no sidelobe power at all. When
 * @radius is not NULL it receives rho. */
double mcvt_islr (const float *map, int rows, int cols, McvtPeak peak,
    McvtIslrForm form, int *radius);

#endif
