package org.tafbm.metrics;

import java.util.Objects;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Polygon;

/**
 * Whether a footprint is rectilinear: every corner a right angle, within a tolerance, once wiggles far below a
 * pixel are ignored. It is how "the orthogonal characteristics are preserved" (Li, Li &amp; Xie 2017) is checked.
 *
 * <p>What is computed, ring by ring (the shell and every hole must pass):
 * <ol>
 *   <li>Sides shorter than {@code minSideLength} (map units) are ignored; the corner is taken between the long
 *       sides on either side of them, so a 2 cm chamfer at a right corner does not spoil it.</li>
 *   <li>Starting at the longest side, the long sides are walked in ring order and grouped into walls. A side
 *       whose direction is within the tolerance of the current wall's <i>first</i> side continues the wall
 *       (a corner of about 180°, a collinear or nearly collinear vertex, is no corner); measuring against the
 *       wall's first side rather than the previous side keeps a slowly curving chain of small turns from
 *       passing. A side within the tolerance of ±90° to the wall starts a new wall (a corner). Any other
 *       direction, including a spike (about 180° of turn), makes the ring not rectilinear.</li>
 *   <li>A ring needs at least 4 such corners, and at least 4 long sides.</li>
 * </ol>
 * An empty polygon is not rectilinear. Invalid polygons are measured as they are. Inputs are not modified;
 * instances are immutable and thread-safe.
 */
public final class Rectilinearity {
    private final double tolerance;
    private final double minSideLength;

    private Rectilinearity(double toleranceDegrees, double minSideLength) {
        if (!(toleranceDegrees >= 0 && toleranceDegrees < 45)) {
            throw new IllegalArgumentException("Angle tolerance must be in [0, 45) degrees, not " + toleranceDegrees);
        }
        if (!(minSideLength >= 0) || Double.isInfinite(minSideLength)) {
            throw new IllegalArgumentException("Minimum side length must be a finite number >= 0, not "
                    + minSideLength);
        }
        this.tolerance = Math.toRadians(toleranceDegrees);
        this.minSideLength = minSideLength;
    }

    /**
     * @param toleranceDegrees how far a corner may be from 90° (and a straight continuation from 0° of turn), in
     *     [0, 45)
     * @param minSideLength sides shorter than this (map units) are ignored; 0 keeps all
     * @throws IllegalArgumentException outside those ranges
     */
    public static Rectilinearity of(double toleranceDegrees, double minSideLength) {
        return new Rectilinearity(toleranceDegrees, minSideLength);
    }

    /** Shorthand for {@code of(toleranceDegrees, minSideLength).test(p)}. */
    public static boolean isRectilinear(Polygon p, double toleranceDegrees, double minSideLength) {
        return of(toleranceDegrees, minSideLength).test(p);
    }

    /** @throws NullPointerException for null */
    public boolean test(Polygon p) {
        Objects.requireNonNull(p, "polygon");
        if (p.isEmpty()) {
            return false;
        }
        if (!ringIsRectilinear(p.getExteriorRing())) {
            return false;
        }
        for (int h = 0; h < p.getNumInteriorRing(); h++) {
            if (!ringIsRectilinear(p.getInteriorRingN(h))) {
                return false;
            }
        }
        return true;
    }

    private boolean ringIsRectilinear(LineString ring) {
        Coordinate[] c = ring.getCoordinates();
        int n = c.length - 1; // sides of the closed ring
        double[] dir = new double[Math.max(n, 0)];
        int longSides = 0;
        int longest = -1;
        double longestLength = -1;
        for (int k = 0; k < n; k++) {
            double dx = c[k + 1].x - c[k].x;
            double dy = c[k + 1].y - c[k].y;
            double len = Math.hypot(dx, dy);
            if (len > 0 && len >= minSideLength) {
                if (len > longestLength) {
                    longestLength = len;
                    longest = longSides;
                }
                dir[longSides++] = Math.atan2(dy, dx);
            }
        }
        if (longSides < 4) {
            return false;
        }
        double wall = dir[longest];
        int corners = 0;
        for (int k = 1; k <= longSides; k++) {
            double d = dir[(longest + k) % longSides];
            double turn = Math.abs(RingTurning.turn(wall, d));
            if (turn <= tolerance) {
                continue;
            }
            if (Math.abs(turn - Math.PI / 2) <= tolerance) {
                corners++;
                wall = d;
                continue;
            }
            return false;
        }
        return corners >= 4;
    }

    public double toleranceDegrees() {
        return Math.toDegrees(tolerance);
    }

    public double minSideLength() {
        return minSideLength;
    }

    @Override
    public String toString() {
        return "Rectilinearity[±" + toleranceDegrees() + "°, sides >= " + minSideLength + "]";
    }
}
