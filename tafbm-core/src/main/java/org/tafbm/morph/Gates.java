package org.tafbm.morph;

import java.util.ArrayList;
import java.util.List;
import org.locationtech.jts.algorithm.RobustLineIntersector;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.construction.RingPlan;
import org.tafbm.internal.Rings;

/**
 * The shell rings TAFBM matches once courtyards that open or close between the scales are joined in: a hole of b
 * whose place in a is a notch open to the outside is joined to b's shell by a {@link CourtyardSlit} (its gate
 * closes as g goes to 0), and a hole of a whose place in b is such a notch is joined to a's shell (its gate opens
 * as g leaves 1). Holes without a partner and without a slit stay {@link OneSidedHole}s. Immutable.
 */
final class Gates {
    private static final int[][] NONE = new int[0][];
    private final Coordinate[] ringA;
    private final Coordinate[] ringB;
    private final int[][] wallsA;
    private final int[][] wallsB;
    private final boolean[] joinedA;
    private final boolean[] joinedB;
    /** Per vertex of ringB, the vertex of ringA its split point is given at (a slit's corners), else −1. */
    private final int[] forced;
    /** Per slit of a, then of b: whether Q lies inside a side of its hole (else at a vertex). */
    private final boolean[] insideA;
    private final boolean[] insideB;

    private Gates(Coordinate[] ringA, Coordinate[] ringB, int[][] wallsA, int[][] wallsB, boolean[] joinedA,
            boolean[] joinedB, int[] forced, List<CourtyardSlit.Slit> slitsA, List<CourtyardSlit.Slit> slitsB) {
        this.forced = forced;
        this.insideA = new boolean[slitsA.size()];
        this.insideB = new boolean[slitsB.size()];
        for (int k = 0; k < insideA.length; k++) {
            insideA[k] = !slitsA.get(k).atVertex();
        }
        for (int k = 0; k < insideB.length; k++) {
            insideB[k] = !slitsB.get(k).atVertex();
        }
        this.ringA = ringA;
        this.ringB = ringB;
        this.wallsA = wallsA;
        this.wallsB = wallsB;
        this.joinedA = joinedA;
        this.joinedB = joinedB;
    }

    /**
     * @param shellA a's shell, open, counter-clockwise, cleaned
     * @param shellB b's, the same
     */
    static Gates of(GeometryFactory f, Polygon a, Polygon b, Coordinate[] shellA, Coordinate[] shellB,
            HoleMatching holes) {
        if (a.getNumInteriorRing() == 0 && b.getNumInteriorRing() == 0) {
            return new Gates(shellA, shellB, NONE, NONE, new boolean[0], new boolean[0], null, List.of(), List.of());
        }
        boolean[] joinedA = new boolean[a.getNumInteriorRing()];
        boolean[] joinedB = new boolean[b.getNumInteriorRing()];
        List<int[]> wallsA = new ArrayList<>();
        List<int[]> wallsB = new ArrayList<>();
        List<CourtyardSlit.Slit> slitsA = new ArrayList<>();
        List<CourtyardSlit.Slit> slitsB = new ArrayList<>();
        Coordinate[] ringA = joined(f, a, shellA, b, joinedA, i -> holes.pairedA(i), wallsA, slitsA);
        Coordinate[] ringB = joined(f, b, shellB, a, joinedB, j -> holes.pairedB(j), wallsB, slitsB);
        if (slitsA.isEmpty() && slitsB.isEmpty()) {
            return new Gates(ringA, ringB, new int[0][], new int[0][], joinedA, joinedB, null, slitsA, slitsB);
        }
        int[] forced = new int[ringB.length];
        java.util.Arrays.fill(forced, -1);
        for (int k = 0; k < slitsB.size(); k++) {
            int[] c = CourtyardSlit.corners(slitsB.get(k), ringA);
            int[] at = wallsB.get(k);
            for (int i = 0; i < 4; i++) {
                forced[at[i]] = c[i];
            }
        }
        for (int k = 0; k < slitsA.size(); k++) {
            int[] c = CourtyardSlit.corners(slitsA.get(k), ringB);
            int[] at = wallsA.get(k);
            for (int i = 0; i < 4; i++) {
                forced[c[i]] = at[i];
            }
        }
        return new Gates(ringA, ringB, wallsA.toArray(new int[0][]), wallsB.toArray(new int[0][]), joinedA,
                joinedB, forced, slitsA, slitsB);
    }

    /** Per vertex of ringB, the vertex of ringA its split point is given at, else −1; null when none is. */
    int[] forced() {
        return forced == null ? null : forced.clone();
    }

    private static Coordinate[] joined(GeometryFactory f, Polygon p, Coordinate[] shell, Polygon other,
            boolean[] joined, java.util.function.IntPredicate paired, List<int[]> walls,
            List<CourtyardSlit.Slit> slits) {
        boolean anyFree = false;
        for (int i = 0; i < p.getNumInteriorRing() && !anyFree; i++) {
            anyFree = !paired.test(i);
        }
        if (!anyFree) {
            return shell; // every hole has a partner: no slit to find, no hole to clean
        }
        List<Coordinate[]> holes = new ArrayList<>();
        for (int i = 0; i < p.getNumInteriorRing(); i++) {
            holes.add(Rings.cleanCcw(p.getInteriorRingN(i)));
        }
        for (int i = 0; i < holes.size(); i++) {
            if (paired.test(i) || holes.get(i).length < 3) {
                continue;
            }
            CourtyardSlit.Slit s = CourtyardSlit.find(f, shell, holes, i, other);
            if (s != null && !crossesAny(s, slits)) {
                slits.add(s);
                joined[i] = true;
            }
        }
        if (slits.isEmpty()) {
            return shell;
        }
        int[][] w = new int[slits.size()][];
        Coordinate[] ring = CourtyardSlit.join(shell, holes, slits, w);
        walls.addAll(List.of(w));
        return ring;
    }

    private static boolean crossesAny(CourtyardSlit.Slit s, List<CourtyardSlit.Slit> kept) {
        Coordinate[] a = s.path();
        for (CourtyardSlit.Slit k : kept) {
            Coordinate[] b = k.path();
            for (int i = 0; i + 1 < a.length; i++) {
                for (int j = 0; j + 1 < b.length; j++) {
                    if (segmentsMeet(a[i], a[i + 1], b[j], b[j + 1])) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

    private static boolean segmentsMeet(Coordinate p0, Coordinate p1, Coordinate q0, Coordinate q1) {
        RobustLineIntersector li = new RobustLineIntersector();
        li.computeIntersection(p0, p1, q0, q1);
        return li.hasIntersection();
    }

    /** a's ring as TAFBM matches it: its shell, with the holes that open by b's scale joined in. */
    Coordinate[] ringA() {
        return ringA;
    }

    /** b's ring: its shell, with the holes that were notches at a's scale joined in. */
    Coordinate[] ringB() {
        return ringB;
    }

    /** Which holes of a are joined (not one-sided holes). */
    boolean[] joinedA() {
        return joinedA.clone();
    }

    boolean[] joinedB() {
        return joinedB.clone();
    }

    /**
     * The cuts {v1, v2, v3, v4, 1, Q inside a side} ({@link RingPlan#atCut}) of the gates that close at b, in the
     * shell's plan.
     */
    int[][] closing(RingPlan plan) {
        int[][] cuts = new int[wallsB.length][];
        for (int k = 0; k < wallsB.length; k++) {
            int[] w = wallsB[k];
            cuts[k] = new int[] {plan.vertexOfB(w[0]), plan.vertexOfB(w[1]), plan.vertexOfB(w[2]),
                plan.vertexOfB(w[3]), 1, insideB[k] ? 1 : 0};
        }
        return cuts;
    }

    /** The cuts of the gates that open from a (the hole is a's, its walls are a's sides). */
    int[][] opening(RingPlan plan) {
        int[][] cuts = new int[wallsA.length][];
        for (int k = 0; k < wallsA.length; k++) {
            // a wall of a bent slit is several sides of a: from the start of its first to the end of its last
            int[] w = wallsA[k];
            cuts[k] = new int[] {plan.sideOfA(w[0])[0], plan.sideOfA(w[1] - 1)[1], plan.sideOfA(w[2])[0],
                plan.sideOfA(w[3] - 1)[1], 1, insideA[k] ? 1 : 0};
        }
        return cuts;
    }
}
