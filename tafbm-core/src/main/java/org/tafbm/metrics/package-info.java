/**
 * Measuring morphs: the turning function distance of Arkin et al. (1991)
 * ({@link org.tafbm.metrics.TurningFunctionDistance}), the similarity degrees of eq. 15-16 of Li, Li &amp; Xie
 * (2017) ({@link org.tafbm.metrics.SimilarityDegree}), rectilinearity and kept side directions
 * ({@link org.tafbm.metrics.Rectilinearity}, {@link org.tafbm.metrics.DirectionsKept}), the jump between
 * neighbouring g ({@link org.tafbm.metrics.MorphJump}), and the per-g evaluation of a strategy on a set of pairs
 * in the manner of the paper's Table 2 ({@link org.tafbm.metrics.MorphEvaluation}).
 */
package org.tafbm.metrics;
