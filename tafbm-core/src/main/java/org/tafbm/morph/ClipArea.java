package org.tafbm.morph;

import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;

/**
 * The area of the overlap of two simple rings, estimated by clipping with a bound on its error: a filter in front of
 * an overlay, for decisions that need only compare that area with something far enough from it (the overlay
 * decides the rest). A ring is clipped against each side's half-plane of a convex ring in turn (Sutherland &amp;
 * Hodgman 1974, "Reentrant polygon clipping", CACM 17(1)). Clipping a closed chain against a half-plane keeps its
 * winding number inside the half-plane and makes it zero outside (the chain may run along the clip line, which adds
 * no area), so the shoelace area of what is left after every side is the integral of the ring's winding number over
 * the convex ring: the overlap's area for a simple ring of any shape. A clip ring that is not convex is the signed
 * sum of the triangles from its first vertex over each of its sides (their winding numbers add up to the ring's), each
 * clipped so. Stateless; no JTS geometry is built.
 */
final class ClipArea {
    private ClipArea() {
    }

    /**
     * Whether a closed ring (a simple one: a valid polygon's) is convex: no two of its turns, read with JTS's robust
     * {@link Orientation#index}, of opposite signs, and no straight turn that reverses. Repeated points are skipped.
     */
    static boolean isConvex(Coordinate[] closed) {
        Coordinate[] v = new Coordinate[closed.length];
        int n = 0;
        for (int k = 0; k + 1 < closed.length; k++) {
            if (n == 0 || !closed[k].equals2D(v[n - 1])) {
                v[n++] = closed[k];
            }
        }
        while (n > 1 && v[n - 1].equals2D(v[0])) {
            n--;
        }
        if (n < 3) {
            return false;
        }
        int sign = 0;
        for (int k = 0; k < n; k++) {
            Coordinate p = v[k];
            Coordinate q = v[(k + 1) % n];
            Coordinate r = v[(k + 2) % n];
            int o = Orientation.index(p, q, r);
            if (o == 0 && (q.x - p.x) * (r.x - q.x) + (q.y - p.y) * (r.y - q.y) <= 0) {
                return false; // a spike: the ring turns back on itself
            }
            if (o != 0 && sign != 0 && o != sign) {
                return false;
            }
            sign = o != 0 ? o : sign;
        }
        return sign != 0;
    }

    /**
     * {estimate, bound}: |area(ring ∩ clip) − estimate| ≤ bound, for closed simple rings of either orientation. The
     * bound, {@code 1e-12 (n + m)(m + 1) L²} for a convex clip ring and {@code 4e-12 (n + 3) m L²} for a fan of m
     * triangles (n and m vertices, L the largest coordinate measured from clip's first vertex), is far above the
     * rounding of the clipping (a few ulps of L per vertex and pass) and of an overlay's floating noding.
     *
     * @param convex whether clip is convex ({@link #isConvex}): one clipping instead of a fan of triangles
     */
    static double[] overlap(Coordinate[] ring, Coordinate[] clip, boolean convex) {
        int n = ring.length - 1;
        int m = clip.length - 1;
        double x0 = clip[0].x;
        double y0 = clip[0].y;
        double[] xs = new double[n];
        double[] ys = new double[n];
        double l = 0;
        for (int i = 0; i < n; i++) {
            xs[i] = ring[i].x - x0;
            ys[i] = ring[i].y - y0;
            l = Math.max(l, Math.max(Math.abs(xs[i]), Math.abs(ys[i])));
        }
        for (int k = 0; k < m; k++) {
            l = Math.max(l, Math.max(Math.abs(clip[k].x - x0), Math.abs(clip[k].y - y0)));
        }
        if (convex) {
            Coordinate[] ccw = new Coordinate[m];
            boolean isCcw = Orientation.isCCW(clip);
            for (int k = 0; k < m; k++) {
                ccw[k] = clip[isCcw ? k : m - k];
            }
            return new double[] {Math.abs(clipped(xs, ys, ccw, x0, y0)) / 2, 1e-12 * (n + m) * (m + 1) * l * l};
        }
        double twice = 0;
        for (int k = 1; k + 1 < m; k++) {
            int o = Orientation.index(clip[0], clip[k], clip[k + 1]);
            if (o != 0) {
                Coordinate[] t = o > 0 ? new Coordinate[] {clip[0], clip[k], clip[k + 1]}
                        : new Coordinate[] {clip[0], clip[k + 1], clip[k]};
                twice += o * clipped(xs, ys, t, x0, y0);
            }
        }
        return new double[] {Math.abs(twice) / 2, 4e-12 * (n + 3) * m * l * l};
    }

    /**
     * Twice the signed area of the ring (xs, ys, measured from (x0, y0); not changed) clipped to the convex ring
     * ccw (open, counter-clockwise, no repeated points needed: a zero side is skipped).
     */
    private static double clipped(double[] x, double[] y, Coordinate[] ccw, double x0, double y0) {
        int n = x.length;
        double[] xs = x;
        double[] ys = y;
        for (int k = 0; k < ccw.length && n > 0; k++) {
            Coordinate s = ccw[k];
            Coordinate e = ccw[(k + 1) % ccw.length];
            double ax = s.x - x0;
            double ay = s.y - y0;
            double ux = e.x - s.x;
            double uy = e.y - s.y;
            if (ux == 0 && uy == 0) {
                continue; // a repeated point: no side
            }
            // keep the left of s→e, the inside of the counter-clockwise convex ring
            double[] bx = new double[2 * n];
            double[] by = new double[2 * n];
            int out = 0;
            for (int i = 0; i < n; i++) {
                int j = i == 0 ? n - 1 : i - 1;
                double dj = ux * (ys[j] - ay) - uy * (xs[j] - ax);
                double di = ux * (ys[i] - ay) - uy * (xs[i] - ax);
                if (di >= 0 != dj >= 0) {
                    double t = dj / (dj - di);
                    bx[out] = xs[j] + t * (xs[i] - xs[j]);
                    by[out++] = ys[j] + t * (ys[i] - ys[j]);
                }
                if (di >= 0) {
                    bx[out] = xs[i];
                    by[out++] = ys[i];
                }
            }
            xs = bx;
            ys = by;
            n = out;
        }
        double s = 0;
        for (int i = 0; i < n; i++) {
            int j = i + 1 < n ? i + 1 : 0;
            s += xs[i] * ys[j] - xs[j] * ys[i];
        }
        return s;
    }

    /**
     * A bound on how far an overlay's area of x and y (OverlayNGRobust) may be from the true area even where its
     * floating noding fails and it snaps: JTS snaps within the largest ordinate's magnitude / 1e12
     * ({@code OverlayNGRobust.snapTolerance}), which moves the area by at most that times the rings' length; ten
     * times that, so the first and second snapping tries. Known limit: where OverlayNGRobust needs its later tries
     * (tolerances up to 1e-8 of the magnitude, with snapSelf) or snap-rounding, its area may lie farther off; a
     * decision made from the estimate then follows the true area, not that overlay's (not met on the NLS or OSM data:
     * their hashes are unchanged).
     */
    static double overlayBound(Geometry x, Geometry y) {
        Envelope e = new Envelope(x.getEnvelopeInternal());
        e.expandToInclude(y.getEnvelopeInternal());
        double magnitude = Math.max(Math.max(Math.abs(e.getMinX()), Math.abs(e.getMaxX())),
                Math.max(Math.abs(e.getMinY()), Math.abs(e.getMaxY())));
        return 1e-11 * magnitude * (x.getLength() + y.getLength());
    }
}
