package org.tafbm.metrics;

import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.LineString;

/**
 * The turning function Θ(s) of one ring (Arkin et al. 1991, section II): the direction of the side at normalized
 * arc length s ∈ [0, 1), counter-clockwise, starting at a vertex, extended by Θ(s + 1) = Θ(s) + 2π.
 *
 * <p>Stored twice over ("doubled") so that the function seen from any start vertex i is a plain slice:
 * breakpoints {@code pos[i + k] - pos[i]} and values {@code theta[i + k]}, k = 0 … m − 1.
 *
 * <p>Package-private: the metrics' own preparation of a ring (orientation, repeated and collinear vertices).
 */
final class RingTurning {
    /** Vertices whose turn is at most this (radians) are collinear and dropped: they are no breakpoint. */
    static final double COLLINEAR = 1e-12;
    /** A simple ring turns 2π; a ring further than this from 2π is not simple (e.g. a figure eight turns 0). */
    private static final double WINDING_TOLERANCE = 1e-6;
    private static final double TWO_PI = 2 * Math.PI;

    /** Number of sides m. */
    final int m;
    /** pos[k], k = 0 … 2m: normalized arc length at vertex k (pos[0] = 0, pos[m] = 1, pos[k + m] = pos[k] + 1). */
    final double[] pos;
    /** theta[k], k = 0 … 2m − 1: direction of side k (theta[k + m] = theta[k] + 2π). */
    final double[] theta;

    private RingTurning(int m, double[] pos, double[] theta) {
        this.m = m;
        this.pos = pos;
        this.theta = theta;
    }

    /**
     * @param ring a closed ring
     * @param what names the ring in messages
     * @throws IllegalArgumentException if the ring has fewer than 3 distinct vertices, zero area or is not simple
     *     (total turning other than ±2π)
     */
    static RingTurning of(LineString ring, String what) {
        double[][] xy = cleanCounterClockwise(ring.getCoordinates(), what);
        double[] x = xy[0];
        double[] y = xy[1];
        int m = x.length;
        double[] len = new double[m];
        double[] dir = new double[m];
        double perimeter = 0;
        for (int k = 0; k < m; k++) {
            int k1 = (k + 1) % m;
            double dx = x[k1] - x[k];
            double dy = y[k1] - y[k];
            len[k] = Math.hypot(dx, dy);
            dir[k] = Math.atan2(dy, dx);
            perimeter += len[k];
        }
        double[] pos = new double[2 * m + 1];
        double[] theta = new double[2 * m];
        double cum = 0;
        theta[0] = dir[0];
        double total = 0;
        for (int k = 0; k < m; k++) {
            pos[k] = cum / perimeter;
            cum += len[k];
            if (k > 0) {
                double turn = turn(dir[k - 1], dir[k]);
                theta[k] = theta[k - 1] + turn;
                total += turn;
            }
        }
        total += turn(dir[m - 1], dir[0]);
        if (Math.abs(total - TWO_PI) > WINDING_TOLERANCE) {
            throw new IllegalArgumentException("The " + what + " ring is not simple: it turns "
                    + total + " rad in all, a simple ring turns 2π");
        }
        pos[m] = 1.0;
        for (int k = 0; k < m; k++) {
            pos[k + m] = pos[k] + 1.0;
            theta[k + m] = theta[k] + TWO_PI;
        }
        pos[2 * m] = 2.0;
        return new RingTurning(m, pos, theta);
    }

    /** The signed turn from direction d0 to d1, in (−π, π]. */
    static double turn(double d0, double d1) {
        double t = d1 - d0;
        while (t > Math.PI) {
            t -= TWO_PI;
        }
        while (t <= -Math.PI) {
            t += TWO_PI;
        }
        return t;
    }

    /**
     * The ring's vertices without the closing point, without repeated points, without collinear vertices
     * (turn ≤ {@link #COLLINEAR}), counter-clockwise.
     */
    static double[][] cleanCounterClockwise(Coordinate[] ring, String what) {
        int n = ring.length;
        double[] x = new double[n];
        double[] y = new double[n];
        int k = 0;
        for (Coordinate c : ring) {
            if (k == 0 || c.x != x[k - 1] || c.y != y[k - 1]) {
                x[k] = c.x;
                y[k] = c.y;
                k++;
            }
        }
        while (k > 1 && x[k - 1] == x[0] && y[k - 1] == y[0]) {
            k--; // the closing point (and any repeat of the first)
        }
        // Collinear vertices: one pass decides on the original neighbours, a second catches chains.
        for (int pass = 0; pass < 2 && k >= 3; pass++) {
            boolean[] keep = new boolean[k];
            int kept = 0;
            for (int i = 0; i < k; i++) {
                int p = (i + k - 1) % k;
                int q = (i + 1) % k;
                double t = turn(Math.atan2(y[i] - y[p], x[i] - x[p]), Math.atan2(y[q] - y[i], x[q] - x[i]));
                keep[i] = Math.abs(t) > COLLINEAR;
                if (keep[i]) {
                    kept++;
                }
            }
            if (kept == k) {
                break;
            }
            int w = 0;
            for (int i = 0; i < k; i++) {
                if (keep[i]) {
                    x[w] = x[i];
                    y[w] = y[i];
                    w++;
                }
            }
            k = w;
        }
        if (k < 3) {
            throw new IllegalArgumentException("The " + what + " ring has fewer than 3 distinct, non-collinear vertices");
        }
        // Shoelace sum about the first vertex (translation-stable); its sign is the orientation.
        double area2 = 0;
        for (int i = 1; i + 1 < k; i++) {
            area2 += (x[i] - x[0]) * (y[i + 1] - y[0]) - (x[i + 1] - x[0]) * (y[i] - y[0]);
        }
        if (area2 == 0) {
            throw new IllegalArgumentException("The " + what + " ring has zero area");
        }
        double[] ox = new double[k];
        double[] oy = new double[k];
        for (int i = 0; i < k; i++) {
            int src = area2 > 0 ? i : (k - i) % k; // clockwise: reverse, keeping vertex 0 first
            ox[i] = x[src];
            oy[i] = y[src];
        }
        return new double[][] {ox, oy};
    }
}
