package org.tafbm.metrics;

import java.util.Objects;
import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Polygon;

/**
 * How much of an intermediate shape Mid keeps the side directions of its ends a and b: the share of Mid's
 * boundary length, over all its rings, that lies on sides with a <i>kept</i> direction.
 *
 * <p>TAFBM's side matching is internal to it, so this is defined from the geometry alone. Directions are
 * directed (radians from +x), taken with the shell counter-clockwise and holes clockwise, so that a side and
 * its reverse differ by π. A side of Mid with direction d is kept when
 * <ol>
 *   <li>d is within the tolerance of the direction of some side of a or of b (any ring), or</li>
 *   <li>d lies on the shorter arc between the direction α of some side of a and the direction β(α) of the side
 *       of b nearest to α (ties: the first found), the arc widened by the tolerance at both ends. This admits a
 *       side turning from its a direction to its b direction as g goes from 1 to 0, without knowing which b side
 *       it was matched to.</li>
 * </ol>
 * Zero-length sides count for nothing. For the ends themselves the share is 1 (every side of a or b is within
 * tolerance of itself).
 *
 * <p>Inputs are not modified; instances (which hold a's and b's directions) are immutable and thread-safe.
 */
public final class DirectionsKept {
    private final double tolerance;
    /** Directions of the sides of a, then of b. */
    private final double[] ends;
    /** For each side direction α of a: [α, β(α)], the arc's ends. */
    private final double[] arcFrom;
    private final double[] arcTo;

    private DirectionsKept(Polygon a, Polygon b, double toleranceDegrees) {
        Objects.requireNonNull(a, "a");
        Objects.requireNonNull(b, "b");
        if (!(toleranceDegrees >= 0 && toleranceDegrees < 90)) {
            throw new IllegalArgumentException("Angle tolerance must be in [0, 90) degrees, not " + toleranceDegrees);
        }
        if (a.isEmpty() || b.isEmpty()) {
            throw new IllegalArgumentException("Directions of an empty polygon are undefined (a or b is empty)");
        }
        this.tolerance = Math.toRadians(toleranceDegrees);
        double[] da = directions(a);
        double[] db = directions(b);
        if (da.length == 0 || db.length == 0) {
            throw new IllegalArgumentException("a or b has no side of non-zero length");
        }
        ends = new double[da.length + db.length];
        System.arraycopy(da, 0, ends, 0, da.length);
        System.arraycopy(db, 0, ends, da.length, db.length);
        arcFrom = da;
        arcTo = new double[da.length];
        for (int i = 0; i < da.length; i++) {
            double best = Double.POSITIVE_INFINITY;
            for (double beta : db) {
                double d = Math.abs(RingTurning.turn(da[i], beta));
                if (d < best) {
                    best = d;
                    arcTo[i] = beta;
                }
            }
        }
    }

    /**
     * @param toleranceDegrees angle tolerance in [0, 90)
     * @throws IllegalArgumentException for a tolerance out of range, or an empty a or b
     */
    public static DirectionsKept of(Polygon a, Polygon b, double toleranceDegrees) {
        return new DirectionsKept(a, b, toleranceDegrees);
    }

    /** Shorthand for {@code of(a, b, toleranceDegrees).share(mid)}. */
    public static double share(Polygon mid, Polygon a, Polygon b, double toleranceDegrees) {
        return of(a, b, toleranceDegrees).share(mid);
    }

    /**
     * The kept share of mid's boundary length, in [0, 1].
     *
     * @throws IllegalArgumentException if mid is empty or has no side of non-zero length
     */
    public double share(Polygon mid) {
        Objects.requireNonNull(mid, "mid");
        if (mid.isEmpty()) {
            throw new IllegalArgumentException("The intermediate polygon is empty");
        }
        double[] kept = {0, 0}; // kept length, total length
        accumulate(mid.getExteriorRing(), true, kept);
        for (int h = 0; h < mid.getNumInteriorRing(); h++) {
            accumulate(mid.getInteriorRingN(h), false, kept);
        }
        if (!(kept[1] > 0)) {
            throw new IllegalArgumentException("The intermediate polygon has no side of non-zero length");
        }
        return kept[0] / kept[1];
    }

    /** Whether direction d (radians) is kept. */
    public boolean isKept(double d) {
        for (double e : ends) {
            if (Math.abs(RingTurning.turn(e, d)) <= tolerance) {
                return true;
            }
        }
        for (int i = 0; i < arcFrom.length; i++) {
            double span = Math.abs(RingTurning.turn(arcFrom[i], arcTo[i]));
            double viaFrom = Math.abs(RingTurning.turn(arcFrom[i], d));
            double viaTo = Math.abs(RingTurning.turn(d, arcTo[i]));
            // on the shorter arc iff the two parts add up to it (up to rounding)
            if (viaFrom + viaTo <= span + 1e-12) {
                return true;
            }
        }
        return false;
    }

    private void accumulate(LineString ring, boolean shell, double[] kept) {
        Coordinate[] c = ring.getCoordinates();
        boolean reverse = c.length >= 4 && Orientation.isCCW(c) != shell;
        for (int k = 0; k + 1 < c.length; k++) {
            double dx = c[k + 1].x - c[k].x;
            double dy = c[k + 1].y - c[k].y;
            double len = Math.hypot(dx, dy);
            if (len == 0) {
                continue;
            }
            double d = reverse ? Math.atan2(-dy, -dx) : Math.atan2(dy, dx);
            kept[1] += len;
            if (isKept(d)) {
                kept[0] += len;
            }
        }
    }

    /** Directions of all non-zero sides, shell counter-clockwise, holes clockwise. */
    private static double[] directions(Polygon p) {
        int n = 0;
        for (int r = 0; r <= p.getNumInteriorRing(); r++) {
            n += ring(p, r).getNumPoints();
        }
        double[] out = new double[n];
        int w = 0;
        for (int r = 0; r <= p.getNumInteriorRing(); r++) {
            Coordinate[] c = ring(p, r).getCoordinates();
            boolean reverse = c.length >= 4 && Orientation.isCCW(c) != (r == 0);
            for (int k = 0; k + 1 < c.length; k++) {
                double dx = c[k + 1].x - c[k].x;
                double dy = c[k + 1].y - c[k].y;
                if (dx != 0 || dy != 0) {
                    out[w++] = reverse ? Math.atan2(-dy, -dx) : Math.atan2(dy, dx);
                }
            }
        }
        return java.util.Arrays.copyOf(out, w);
    }

    private static LineString ring(Polygon p, int r) {
        return r == 0 ? p.getExteriorRing() : p.getInteriorRingN(r - 1);
    }

    public double toleranceDegrees() {
        return Math.toDegrees(tolerance);
    }
}
