package org.tafbm.metrics;

import java.util.Objects;
import org.locationtech.jts.algorithm.distance.DiscreteHausdorffDistance;
import org.locationtech.jts.geom.Geometry;
import org.tafbm.internal.InputChecks;
import org.tafbm.morph.MorphPlan;

/**
 * How far a morph jumps between neighbouring g: the Hausdorff distance between the boundaries of Mid(g) and
 * Mid(g'), relative to the Hausdorff distance between the ends a and b.
 *
 * <p>The distance is JTS's {@link DiscreteHausdorffDistance} with densify fraction {@value #DENSIFY_FRACTION}:
 * every segment of each geometry is split into 1/{@value #DENSIFY_FRACTION} = 10 equal parts and the largest
 * distance from those points to the other geometry is taken, both ways. For polygons JTS measures to the
 * boundary (DistanceToPoint runs over the rings' segments), so this is a boundary Hausdorff distance, from below
 * (discrete Hausdorff ≤ true Hausdorff, per the JTS class doc), within 1/20 of the longest segment.
 *
 * <p>Stateless and thread-safe.
 */
public final class MorphJump {
    /** The densify fraction passed to {@link DiscreteHausdorffDistance}. */
    public static final double DENSIFY_FRACTION = 0.1;

    private MorphJump() {
    }

    /** Discrete boundary Hausdorff distance with densify fraction {@value #DENSIFY_FRACTION}. */
    public static double hausdorff(Geometry x, Geometry y) {
        Objects.requireNonNull(x, "x");
        Objects.requireNonNull(y, "y");
        if (x.isEmpty() || y.isEmpty()) {
            throw new IllegalArgumentException("Hausdorff distance of an empty geometry is undefined");
        }
        return DiscreteHausdorffDistance.distance(x, y, DENSIFY_FRACTION);
    }

    /** Ends closer than this fraction of a's envelope diagonal count as the same shape: nothing to jump in. */
    public static final double SAME_ENDS = 1e-6;

    /**
     * hausdorff(at(g), at(g')) / hausdorff(a, b) with g' = g + step, or g − step where g + step exceeds 1.
     * NaN when a and b are the same shape (hausdorff(a, b) at most {@value #SAME_ENDS} of a's envelope diagonal,
     * e.g. one ring restarted at another vertex, where the discrete distance is rounding, 1e-10, and the ratio
     * would be noise).
     *
     * @param step in (0, 1]
     * @throws IllegalArgumentException for g outside [0, 1] or a step outside (0, 1]
     */
    public static double relative(MorphPlan plan, double g, double step) {
        InputChecks.g(g);
        if (!(step > 0 && step <= 1)) {
            throw new IllegalArgumentException("Step must be in (0, 1], not " + step);
        }
        return relative(plan, g, step, endsDistance(plan));
    }

    /** hausdorff(a, b), or NaN when a and b are the same shape (see {@link #relative}). */
    static double endsDistance(MorphPlan plan) {
        double ends = hausdorff(plan.detailed(), plan.generalized());
        double size = plan.detailed().getEnvelopeInternal().getDiameter();
        return ends > SAME_ENDS * size ? ends : Double.NaN;
    }

    /** As {@link #relative(MorphPlan, double, double)} with {@link #endsDistance} already known. */
    static double relative(MorphPlan plan, double g, double step, double ends) {
        double g2 = g + step <= 1.0 ? g + step : g - step;
        if (Double.isNaN(ends)) {
            return Double.NaN;
        }
        return hausdorff(plan.at(g), plan.at(g2)) / ends;
    }
}
