package org.tafbm.internal;

import java.util.Arrays;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.LineString;

/**
 * Ring clean-up shared by the morphs, the matching and the turning functions: open coordinate arrays (no closing
 * point), counter-clockwise, without repeated points (and, for {@link #cleanCcw}, without collinear vertices).
 * Not API.
 */
public final class Rings {
    /** A turn (radians) below which a vertex counts as collinear and is removed. */
    static final double COLLINEAR_TURN = 1e-9;

    private Rings() {
    }

    /**
     * The ring's vertices, counter-clockwise, without closing point, repeated points or collinear vertices.
     * Never mutates the ring. May return fewer than 3 points for a degenerate ring.
     */
    public static Coordinate[] cleanCcw(LineString ring) {
        Coordinate[] pts = withoutRepeats(ring);
        int n = pts.length;
        // drop collinear vertices until none is left (a removal can make a neighbour collinear); the neighbours
        // without a modulo, the removal in the array itself: the same vertices as a list's removals in this order
        boolean changed = true;
        while (changed && n > 3) {
            changed = false;
            for (int i = 0; i < n && n > 3; i++) {
                Coordinate p = pts[i == 0 ? n - 1 : i - 1];
                Coordinate q = pts[i];
                Coordinate r = pts[i + 1 < n ? i + 1 : 0];
                if (nearlyStraight(p, q, r) && Math.abs(turn(p, q, r)) < COLLINEAR_TURN) {
                    System.arraycopy(pts, i + 1, pts, i, n - i - 1);
                    n--;
                    i--;
                    changed = true;
                }
            }
        }
        Coordinate[] out = n == pts.length ? pts : Arrays.copyOf(pts, n);
        if (out.length >= 3 && signedArea(out) < 0) {
            reverse(out);
        }
        return out;
    }

    /**
     * The ring's vertices without closing point or repeated points, counter-clockwise: a clockwise ring is read
     * backwards from its first vertex, which stays first. Collinear vertices stay. Never mutates the ring.
     */
    public static Coordinate[] openCcw(LineString ring) {
        Coordinate[] open = withoutRepeats(ring);
        if (open.length == 0 || signedArea(open) >= 0) {
            return open;
        }
        Coordinate[] out = new Coordinate[open.length];
        for (int i = 0; i < open.length; i++) {
            out[i] = open[(open.length - i) % open.length];
        }
        return out;
    }

    /** 2D copies of the ring's vertices without closing point or consecutive repeated points. */
    private static Coordinate[] withoutRepeats(LineString ring) {
        Coordinate[] c = ring.getCoordinates();
        Coordinate[] pts = new Coordinate[Math.max(0, c.length - 1)];
        int n = 0;
        for (int i = 0; i < c.length - 1; i++) {
            Coordinate p = c[i];
            if (n == 0 || !pts[n - 1].equals2D(p)) {
                pts[n++] = new Coordinate(p.x, p.y);
            }
        }
        while (n > 1 && pts[0].equals2D(pts[n - 1])) {
            n--;
        }
        return n == pts.length ? pts : Arrays.copyOf(pts, n);
    }

    /**
     * Signed area of a ring, open or closed (a closing point adds nothing), positive counter-clockwise. No
     * allocation.
     */
    public static double signedArea(Coordinate[] ring) {
        double s = 0;
        double x0 = ring[0].x;
        double y0 = ring[0].y;
        for (int i = 0; i + 1 < ring.length; i++) {
            Coordinate p = ring[i];
            Coordinate q = ring[i + 1];
            s += (p.x - x0) * (q.y - y0) - (q.x - x0) * (p.y - y0);
        }
        return s / 2;
    }

    /**
     * False when the turn at q is surely not below {@link #COLLINEAR_TURN}: |cross| &gt; 1e-6 |dot| makes |atan2| at
     * least atan(1e-6), a thousand times more (and π/2 or more when dot ≤ 0), so only the other vertices need
     * {@link #turn}'s atan2; the same products as turn's, so the decision is the same.
     */
    private static boolean nearlyStraight(Coordinate p, Coordinate q, Coordinate r) {
        double ux = q.x - p.x;
        double uy = q.y - p.y;
        double vx = r.x - q.x;
        double vy = r.y - q.y;
        return !(Math.abs(ux * vy - uy * vx) > 1e-6 * Math.abs(ux * vx + uy * vy));
    }

    /** Turn at q going p → q → r, in (−π, π], positive counter-clockwise. */
    public static double turn(Coordinate p, Coordinate q, Coordinate r) {
        double ux = q.x - p.x;
        double uy = q.y - p.y;
        double vx = r.x - q.x;
        double vy = r.y - q.y;
        return Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy);
    }

    static void reverse(Coordinate[] a) {
        for (int i = 0, j = a.length - 1; i < j; i++, j--) {
            Coordinate t = a[i];
            a[i] = a[j];
            a[j] = t;
        }
    }

    /** A closed copy of an open ring, in the given orientation. */
    public static Coordinate[] closed(Coordinate[] open, boolean counterClockwise) {
        Coordinate[] out = new Coordinate[open.length + 1];
        boolean ccw = signedArea(open) > 0;
        for (int i = 0; i < open.length; i++) {
            Coordinate p = ccw == counterClockwise ? open[i] : open[(open.length - i) % open.length];
            out[i] = new Coordinate(p.x, p.y);
        }
        out[open.length] = new Coordinate(out[0].x, out[0].y);
        return out;
    }
}
