package org.tafbm.turning;

import java.util.Arrays;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.LinearRing;
import org.tafbm.internal.Rings;

/**
 * The turning function of a ring (Li, Li &amp; Xie 2017, section 3.2): the cumulative turning angle θ against arc
 * length t along the boundary, counter-clockwise from a start vertex P0. θ(0) is the azimuth of the first side
 * P0P1 from the +x axis; each vertex adds its turn, positive counter-clockwise (eq. 3). The arc length is
 * available raw (t ∈ [0, perimeter]) and normalized to [0, 1] (eq. 4).
 *
 * <p>The function is a step function: side i covers [t_i, t_{i+1}) with value θ_i. Repeated points and collinear
 * vertices are removed first and a clockwise ring is read counter-clockwise, so the function does not depend
 * on how the ring was written (except for the chosen start vertex).
 *
 * <p>Immutable and thread-safe. A ring that collapses to fewer than three distinct, non-collinear vertices has
 * no turning function: {@link #of(LinearRing)} throws {@code IllegalArgumentException}.
 */
public final class TurningFunction {
    private final Coordinate[] vertices;
    private final double[] lengths;
    private final double[] theta;
    private final double[] start;
    private final double perimeter;

    private TurningFunction(Coordinate[] vertices) {
        int n = vertices.length;
        this.vertices = vertices;
        this.lengths = new double[n];
        this.theta = new double[n];
        this.start = new double[n + 1];
        double t = 0;
        for (int i = 0; i < n; i++) {
            Coordinate p = vertices[i];
            Coordinate q = vertices[(i + 1) % n];
            lengths[i] = Math.hypot(q.x - p.x, q.y - p.y);
            if (i == 0) {
                theta[0] = Math.atan2(q.y - p.y, q.x - p.x);
            } else {
                theta[i] = theta[i - 1] + Rings.turn(vertices[i - 1], p, q);
            }
            start[i] = t;
            t += lengths[i];
        }
        start[n] = t;
        this.perimeter = t;
    }

    /**
     * The turning function of a ring, starting at its first vertex (after clean-up).
     *
     * @throws IllegalArgumentException if the ring is null or has fewer than 3 distinct non-collinear vertices
     */
    public static TurningFunction of(LinearRing ring) {
        if (ring == null) {
            throw new IllegalArgumentException("Ring must not be null");
        }
        return ofCleanCcw(Rings.cleanCcw(ring));
    }

    /**
     * The turning function of an open, counter-clockwise vertex array without repeated or collinear vertices, as
     * {@link Rings#cleanCcw} returns it. The array is copied.
     */
    public static TurningFunction ofCleanCcw(Coordinate[] openCcw) {
        if (openCcw.length < 3 || Rings.signedArea(openCcw) == 0) {
            throw new IllegalArgumentException("A turning function needs at least 3 distinct, non-collinear vertices,"
                    + " got " + openCcw.length + (openCcw.length >= 3 ? " on one line" : ""));
        }
        if (!(Rings.signedArea(openCcw) > 0)) {
            throw new IllegalArgumentException("The vertices must run counter-clockwise (Rings.cleanCcw orients them)");
        }
        Coordinate[] copy = new Coordinate[openCcw.length];
        for (int i = 0; i < copy.length; i++) {
            copy[i] = new Coordinate(openCcw[i].x, openCcw[i].y);
        }
        return new TurningFunction(copy);
    }

    /** The same ring read from vertex k on. */
    public TurningFunction startingAt(int k) {
        int n = vertices.length;
        if (k < 0 || k >= n) {
            throw new IllegalArgumentException("Start vertex must be in [0, " + n + "), not " + k);
        }
        Coordinate[] v = new Coordinate[n];
        for (int i = 0; i < n; i++) {
            v[i] = vertices[(i + k) % n];
        }
        return new TurningFunction(v);
    }

    /** Number of sides (= vertices). */
    public int size() {
        return vertices.length;
    }

    /** Vertex i (P_i), a copy. */
    public Coordinate vertex(int i) {
        return vertices[i].copy();
    }

    /** Length of side i, from P_i to P_{i+1}. */
    public double length(int i) {
        return lengths[i];
    }

    /** θ on side i: the azimuth of side 0 plus all turns up to P_i (eq. 3), in radians. */
    public double theta(int i) {
        return theta[i];
    }

    /** The azimuth of side i in (−π, π]. */
    public double azimuth(int i) {
        return Math.atan2(Math.sin(theta[i]), Math.cos(theta[i]));
    }

    /** Raw arc length at the start of side i (t_i; t_n is the perimeter). */
    public double arcLength(int i) {
        return start[i];
    }

    /** Normalized arc length at the start of side i, in [0, 1] (eq. 4). */
    public double normalizedArcLength(int i) {
        return start[i] / perimeter;
    }

    public double perimeter() {
        return perimeter;
    }

    /** θ at normalized arc length s ∈ [0, 1] (the value of the side that covers s; at 1, the last side's). */
    public double valueAt(double s) {
        double t = s * perimeter;
        int k = Arrays.binarySearch(start, 0, vertices.length, t);
        int i = k >= 0 ? k : -k - 2;
        return theta[Math.max(0, Math.min(vertices.length - 1, i))];
    }

    /** The total turn: 2π for a simple counter-clockwise ring. */
    public double totalTurn() {
        int n = vertices.length;
        return theta[n - 1] - theta[0] + Rings.turn(vertices[n - 1], vertices[0], vertices[1]);
    }
}
