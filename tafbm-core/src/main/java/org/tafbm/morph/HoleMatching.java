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
 * which courtyard is which.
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
        List<double[]> overlaps = new ArrayList<>();
        for (int[] ij : near) {
            Polygon x = ha[ij[0]];
            Polygon y = hb[ij[1]];
            // a lone candidate needs no area, only whether it is positive: so when a vertex of one hole lies
            // strictly inside the other; OverlayNGRobust (JTS's overlay with snapping fallbacks, no
            // TopologyException on valid rings) otherwise
            boolean inside = vertexInside(x, y) || vertexInside(y, x);
            if (!inside && !boundariesMeet(x, y)) {
                continue; // disjoint: neither holds a vertex of the other and their rings do not meet
            }
            double area = near.size() == 1 && inside ? 1
                    : OverlayNGRobust.overlay(x, y, OverlayNG.INTERSECTION).getArea();
            if (area > 0) {
                overlaps.add(new double[] {area, ij[0], ij[1]});
            }
        }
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
