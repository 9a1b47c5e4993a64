package org.tafbm.metrics;

import org.locationtech.jts.geom.Polygon;

/**
 * The similarity degrees of eq. 15-16 of Li, Li &amp; Xie (2017): a_degree = 1 − TFD(a, Mid) and
 * b_degree = 1 − TFD(b, Mid), with TFD the {@link TurningFunctionDistance} brought to [0, 1].
 *
 * <p>The paper reports TFD "from 0 to 1" without saying how it scales the distance, which is in radians. This
 * class uses <b>TFD_norm = min(1, TFD / π)</b>, and so degree = 1 − min(1, TFD/π):
 * <ul>
 *   <li>π is the largest angle by which two directions can differ. After the optimal rotation the turning
 *       functions' difference has zero mean, and a root-mean-square difference of π means that the sides of the
 *       two shapes point, on average over the perimeter, half a turn apart: nothing of the shape is shared.
 *       For comparison, a square against a 2:1 rectangle is π√5/12 ≈ 0.585 rad (TFD_norm ≈ 0.186), a square
 *       against an infinitely thin needle π/4 (TFD_norm = 0.25).</li>
 *   <li>π is not a bound: the turning function is cumulative, and two very differently winding non-convex rings
 *       can be further apart than π. Such values clamp to TFD_norm = 1 (degree 0).</li>
 *   <li>The scale is fixed, not fitted to data, so degrees of different methods and data sets compare.</li>
 * </ul>
 * The absolute values therefore need not match the paper's Table 2, whose scaling is unknown; the trend with g
 * is what compares.
 *
 * <p>Outer rings only (see {@link TurningFunctionDistance}); the same errors. Stateless and thread-safe.
 */
public final class SimilarityDegree {
    /** The distance (radians) that maps to TFD_norm = 1. */
    public static final double NORMALIZER = Math.PI;

    private SimilarityDegree() {
    }

    /**
     * min(1, tfd / π).
     *
     * @throws IllegalArgumentException if tfd is negative or NaN
     */
    public static double normalize(double tfdRadians) {
        if (!(tfdRadians >= 0)) {
            throw new IllegalArgumentException("A turning function distance is a non-negative number, not "
                    + tfdRadians);
        }
        return Math.min(1.0, tfdRadians / NORMALIZER);
    }

    /** 1 − min(1, tfd / π). @throws IllegalArgumentException if tfd is negative or NaN */
    public static double fromDistance(double tfdRadians) {
        return 1.0 - normalize(tfdRadians);
    }

    /** 1 − TFD_norm(shape, mid): a_degree when shape is a, b_degree when shape is b. */
    public static double degree(Polygon shape, Polygon mid) {
        return fromDistance(TurningFunctionDistance.distance(shape, mid));
    }

    /** Eq. 15: a_degree = 1 − TFD_norm(a, Mid). */
    public static double aDegree(Polygon a, Polygon mid) {
        return degree(a, mid);
    }

    /** Eq. 16: b_degree = 1 − TFD_norm(b, Mid). */
    public static double bDegree(Polygon b, Polygon mid) {
        return degree(b, mid);
    }
}
