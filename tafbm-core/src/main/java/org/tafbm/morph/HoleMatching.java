package org.tafbm.morph;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Function;
import org.locationtech.jts.algorithm.RayCrossingCounter;
import org.locationtech.jts.algorithm.RobustLineIntersector;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Location;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;

/**
 * Pairs the holes of a with the holes of b one to one, greedily by overlap area, largest first; holes that
 * overlap no free partner stay unpaired and become {@link OneSidedHole}s. Shared by every morph so they agree on
 * which courtyard is which. The pairs and their order are those of the overlay's areas (OverlayNGRobust); most are
 * decided without one ({@link ClipArea}'s estimates where they are far enough apart).
 */
final class HoleMatching {
    private final int[][] pairs;
    private final boolean[] pairedA;
    private final boolean[] pairedB;

    private HoleMatching(int[][] pairs, boolean[] pairedA, boolean[] pairedB) {
        this.pairs = pairs;
        this.pairedA = pairedA;
        this.pairedB = pairedB;
    }

    /** Matches the holes of two polygons. */
    static HoleMatching of(Polygon a, Polygon b) {
        int na = a.getNumInteriorRing();
        int nb = b.getNumInteriorRing();
        boolean[] usedA = new boolean[na];
        boolean[] usedB = new boolean[nb];
        if (na == 0 || nb == 0) {
            return new HoleMatching(new int[0][], usedA, usedB);
        }
        GeometryFactory f = a.getFactory();
        Polygon[] ha = new Polygon[na];
        Polygon[] hb = new Polygon[nb];
        for (int i = 0; i < na; i++) {
            ha[i] = f.createPolygon(a.getInteriorRingN(i).getCoordinates());
        }
        for (int j = 0; j < nb; j++) {
            hb[j] = f.createPolygon(b.getInteriorRingN(j).getCoordinates());
        }
        List<int[]> near = new ArrayList<>();
        for (int i = 0; i < na; i++) {
            for (int j = 0; j < nb; j++) {
                if (ha[i].getEnvelopeInternal().intersects(hb[j].getEnvelopeInternal())) {
                    near.add(new int[] {i, j});
                }
            }
        }
        List<double[]> overlaps = overlaps(ha, hb, near);
        overlaps.sort((x, y) -> Double.compare(y[0], x[0]));
        List<int[]> out = new ArrayList<>();
        for (double[] o : overlaps) {
            int i = (int) o[1];
            int j = (int) o[2];
            if (!usedA[i] && !usedB[j]) {
                usedA[i] = true;
                usedB[j] = true;
                out.add(new int[] {i, j});
            }
        }
        return new HoleMatching(out.toArray(new int[0][]), usedA, usedB);
    }

    /**
     * The candidates {i, j} that overlap, each as {area, i, j, bound}: a bound of 0 where the area is the overlay's
     * (or 1 for a lone candidate), else an estimate ± bound, far enough from every other candidate's to order them as
     * the overlay areas would.
     */
    private static List<double[]> overlaps(Polygon[] ha, Polygon[] hb, List<int[]> near) {
        List<double[]> overlaps = new ArrayList<>();
        Boolean[] convexA = new Boolean[ha.length];
        Boolean[] convexB = new Boolean[hb.length];
        for (int[] ij : near) {
            Polygon x = ha[ij[0]];
            Polygon y = hb[ij[1]];
            // a lone candidate needs no area, only whether it is positive: so when a vertex of one hole lies
            // strictly inside the other; else ClipArea's estimate where it is surely positive (the areas then only
            // order the candidates), OverlayNGRobust (JTS's overlay with snapping fallbacks, no TopologyException
            // on valid rings) where it is not
            boolean inside = vertexInside(x, y) || vertexInside(y, x);
            if (!inside && !boundariesMeet(x, y)) {
                continue; // disjoint: neither holds a vertex of the other and their rings do not meet
            }
            if (near.size() == 1 && inside) {
                overlaps.add(new double[] {1, ij[0], ij[1], 0});
                continue;
            }
            if (convexA[ij[0]] == null) {
                convexA[ij[0]] = ClipArea.isConvex(x.getExteriorRing().getCoordinates());
            }
            if (convexB[ij[1]] == null) {
                convexB[ij[1]] = ClipArea.isConvex(y.getExteriorRing().getCoordinates());
            }
            double[] est = estimate(x, y, convexA[ij[0]], convexB[ij[1]]);
            if (est != null && est[0] > est[1]) {
                overlaps.add(new double[] {est[0], ij[0], ij[1], est[1]});
                continue; // surely positive: its area only orders it, and is made exact below where that is close
            }
            double area = overlap(x, y);
            if (area > 0) {
                overlaps.add(new double[] {area, ij[0], ij[1], 0});
            }
        }
        exactWhereClose(overlaps, ha, hb);
        return overlaps;
    }

    private static double overlap(Polygon x, Polygon y) {
        return OverlayNGRobust.overlay(x, y, OverlayNG.INTERSECTION).getArea();
    }

    /**
     * {area, bound} of the overlap of two holes ({@link ClipArea}, the one with fewer vertices or a convex one
     * clipping the other), the bound widened to hold an overlay's snapping ({@link ClipArea#overlayBound}).
     */
    private static double[] estimate(Polygon x, Polygon y, boolean convexX, boolean convexY) {
        Coordinate[] rx = x.getExteriorRing().getCoordinates();
        Coordinate[] ry = y.getExteriorRing().getCoordinates();
        boolean byX = convexX || !convexY && rx.length <= ry.length;
        double[] a = byX ? ClipArea.overlap(ry, rx, convexX) : ClipArea.overlap(rx, ry, convexY);
        a[1] += ClipArea.overlayBound(x, y); // the clipping's error and the overlay's add up
        return a;
    }

    /**
     * Replaces estimates by overlay areas where two of the candidates' ranges (area ± bound) meet, until every two
     * are apart or both exact: then sorting by these values orders the candidates as sorting by their overlay
     * areas does, ties included (a stable sort, and every comparison decided the same way).
     */
    private static void exactWhereClose(List<double[]> overlaps, Polygon[] ha, Polygon[] hb) {
        boolean changed = true;
        while (changed) {
            changed = false;
            for (int k = 0; k < overlaps.size(); k++) {
                for (int l = k + 1; l < overlaps.size(); l++) {
                    double[] u = overlaps.get(k);
                    double[] v = overlaps.get(l);
                    if ((u[3] > 0 || v[3] > 0) && Math.abs(u[0] - v[0]) <= u[3] + v[3]) {
                        for (double[] w : new double[][] {u, v}) {
                            if (w[3] > 0) {
                                w[0] = overlap(ha[(int) w[1]], hb[(int) w[2]]);
                                w[3] = 0;
                            }
                        }
                        changed = true;
                    }
                }
            }
        }
        overlaps.removeIf(o -> !(o[0] > 0)); // made exact: positive as the estimate said, but checked as before
    }

    /**
     * Whether a vertex of x lies strictly inside y: then so does a neighbourhood of it, which holds part of x's
     * interior (x's corner there), and the two overlap with positive area.
     */
    private static boolean vertexInside(Polygon x, Polygon y) {
        Coordinate[] ring = y.getExteriorRing().getCoordinates();
        for (Coordinate c : x.getExteriorRing().getCoordinates()) {
            if (RayCrossingCounter.locatePointInRing(c, ring) == Location.INTERIOR) {
                return true;
            }
        }
        return false;
    }

    /** Whether the shells of x and y touch or cross (JTS's robust segment intersection test). */
    private static boolean boundariesMeet(Polygon x, Polygon y) {
        Coordinate[] r = x.getExteriorRing().getCoordinates();
        Coordinate[] s = y.getExteriorRing().getCoordinates();
        RobustLineIntersector li = new RobustLineIntersector();
        for (int i = 0; i + 1 < r.length; i++) {
            Envelope e = new Envelope(r[i], r[i + 1]);
            for (int j = 0; j + 1 < s.length; j++) {
                if (e.intersects(s[j], s[j + 1])) {
                    li.computeIntersection(r[i], r[i + 1], s[j], s[j + 1]);
                    if (li.hasIntersection()) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

    /** Whether hole i of a has a partner in b. */
    boolean pairedA(int i) {
        return pairedA[i];
    }

    /** Whether hole j of b has a partner in a. */
    boolean pairedB(int j) {
        return pairedB[j];
    }

    /** The pairs {hole of a, hole of b}, largest overlap first. */
    int[][] pairs() {
        return pairs.clone();
    }

    /**
     * The holes without a partner, a's first, each side's in order, as one-sided holes scaled towards the other end.
     *
     * @param closedCw how a plan makes a hole's closed, clockwise ring
     */
    List<OneSidedHole> oneSided(Polygon a, Polygon b, Function<LinearRing, Coordinate[]> closedCw) {
        return oneSided(a, b, closedCw, new boolean[pairedA.length], new boolean[pairedB.length]);
    }

    /**
     * As {@link #oneSided(Polygon, Polygon, Function)}, leaving out the holes marked in skipA and skipB (courtyards
     * joined to their shell by a {@link CourtyardSlit}).
     */
    List<OneSidedHole> oneSided(Polygon a, Polygon b, Function<LinearRing, Coordinate[]> closedCw, boolean[] skipA,
            boolean[] skipB) {
        GeometryFactory f = a.getFactory();
        List<OneSidedHole> out = new ArrayList<>();
        for (int i = 0; i < pairedA.length; i++) {
            if (!pairedA[i] && !skipA[i]) {
                out.add(OneSidedHole.of(f, closedCw.apply(a.getInteriorRingN(i)), true, b));
            }
        }
        for (int j = 0; j < pairedB.length; j++) {
            if (!pairedB[j] && !skipB[j]) {
                out.add(OneSidedHole.of(f, closedCw.apply(b.getInteriorRingN(j)), false, a));
            }
        }
        return out;
    }
}
