/* Stage 1 of MCVT's evaluation: the ISLR gate over the cue responses. */
#ifndef MCVT_GATE_H
#define MCVT_GATE_H

#include "mcvt.h"

/* The verdict on @n ISLR values (dB; n = the enabled cues): FAIL when all n
 * are below @g1, when at least two are below @g2, or when at least one is
 * below @g3; PASS otherwise. The reference thresholds are g1 = 0.8,
 * g2 = 0.5, g3 = -2.5: the more cues look doubtful, the milder the doubt it
 * takes to fail. */
McvtGateVerdict mcvt_gate (const double *islr, int n, double g1, double g2,
    double g3);

/* How far (dB) the same ISLRs are from changing that verdict: the least of
 * (largest - g1), (second smallest - g2, with two or more values) and
 * (smallest - g3); with all values finite, >= 0 exactly when the gate
 * passes. Non-finite values are left out (mcvt_gate() counts a NaN as not
 * below any threshold, so the two can differ then); NAN when none is left.
 * At most MCVT_N_CUES values. */
double mcvt_gate_margin (const double *islr, int n, double g1, double g2, double g3);

#endif
