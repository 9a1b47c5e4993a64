package org.tafbm.morph;

import java.util.ArrayList;
import java.util.List;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.construction.RingPlan;
import org.tafbm.construction.Validity;

/**
 * The slots of one ring that close across their width ({@link SlotSpike}) made shallower as g falls to 0, so that
 * the crack a closed slot leaves near b is short when it is cut away below {@link TafbmPlan#GATE}. Closed across
 * its width alone, a slot is at g a crack g times its width wide but its full length deep: its regions hardly move
 * (the crack is thin), but its outline does, by the whole depth, in the one step where it is cut. Here, below
 * g = {@value #LATEST}, the slot is cut off at g / {@value #LATEST} of its depth ({@link RingPlan#atClipped}: a
 * line square to its first wall, the walls shortened, their directions kept), so its end travels its depth D over
 * that range, at D / {@value #LATEST} per unit g. That is allowed only where the end then moves by at most
 * {@value #RATE} × H per unit g, H a lower bound of the Hausdorff distance of a and b as regions (the continuity
 * goal's yardstick: a step of 0.01 moves the end by at most 0.02 H), D the slot's largest depth over the range; a
 * slot deeper than that (a slot that is most of what a and b differ in: H is its half-width) keeps its full depth,
 * as does every slot of a ring whose clipped ring is not simple at one of the plan-time probes. Known limit: the
 * slots kept deep still leave a full-length crack that is cut away at GATE (an outline jump, no region jump).
 * Immutable and thread-safe.
 */
final class SlotRetraction {
    /** The end's speed against the even rate H per unit g. */
    static final double RATE = 2;

    /**
     * A slot keeps its full depth above this g, and is made shallower at the least speed below it; far from the
     * other end's cuts (above 1 − GATE).
     */
    static final double LATEST = 0.9;

    /** The g at which a slot's depth is measured: its largest over the range counts. */
    private static final double[] DEPTH_AT = {0, 0.25, 0.5, 0.75, LATEST};

    /** Probes of the clipped ring, as fractions of until. */
    private static final double[] PROBES = {1.0 / 64, 1.0 / 16, 1.0 / 8, 0.25, 0.5, 0.75, 0.95};

    private final int[][] slots;
    private final double[] until;
    private final double latest;

    private SlotRetraction(int[][] slots, double[] until) {
        this.slots = slots;
        this.until = until;
        double most = 0;
        for (double u : until) {
            most = Math.max(most, u);
        }
        this.latest = most;
    }

    /**
     * The retraction of a ring plan's spikes, or null when none of them can be made shallower (no spike, or every
     * clipped ring fails a probe).
     *
     * @param plan the ring's plan (with the spikes)
     * @param spikes its spikes' cuts ({@link SlotSpike.Spiked#cuts}: {v1, v2, v2, v4, mergeP, 0, 0})
     * @param a the pair's a, for H
     * @param b the pair's b
     * @param factory the pair's factory (for JTS's verdict on large rings)
     */
    static SlotRetraction of(RingPlan plan, int[][] spikes, Polygon a, Polygon b, GeometryFactory factory) {
        if (spikes.length == 0) {
            return null;
        }
        Coordinate[] atB = plan.vertices(0);
        if (atB == null) {
            return null;
        }
        double h = regionDistanceBelow(a, b, atB, spikes);
        List<int[]> kept = new ArrayList<>();
        List<Double> ends = new ArrayList<>();
        for (int[] c : spikes) {
            int[] slot = {c[0], c[1], c[3]};
            double depth = 0;
            for (double g : DEPTH_AT) {
                depth = Math.max(depth, plan.slotDepth(g, slot)); // NaN (a flip at g) stays NaN: not kept
            }
            double end = LATEST;
            if (h > 0 && depth / LATEST <= RATE * h && probesSimple(plan, new int[][] {slot}, new double[] {end},
                    factory)) {
                kept.add(slot);
                ends.add(end);
            }
        }
        if (kept.isEmpty()) {
            return null;
        }
        int[][] s = kept.toArray(new int[0][]);
        double[] u = ends.stream().mapToDouble(Double::doubleValue).toArray();
        if (s.length > 1 && !probesSimple(plan, s, u, factory)) {
            return null; // the slots cut one by one were simple, together they are not: keep them deep
        }
        return new SlotRetraction(s, u);
    }

    /**
     * A lower bound of the Hausdorff distance of a and b as regions (what the continuity goal is measured in): the
     * farthest of a's vertices from b's region, of b's from a's, and of the spikes' tips (the slots' middles, half a
     * slot's width from a) from a's. A bound from below makes the retraction slower, never faster, than the goal.
     */
    private static double regionDistanceBelow(Polygon a, Polygon b, Coordinate[] atB, int[][] spikes) {
        GeometryFactory f = a.getFactory();
        double most = 0;
        for (Coordinate c : a.getCoordinates()) {
            most = Math.max(most, b.distance(f.createPoint(c)));
        }
        for (Coordinate c : b.getCoordinates()) {
            most = Math.max(most, a.distance(f.createPoint(c)));
        }
        for (int[] s : spikes) {
            most = Math.max(most, a.distance(f.createPoint(atB[s[1]])));
        }
        return most;
    }

    private static boolean probesSimple(RingPlan plan, int[][] slots, double[] until, GeometryFactory factory) {
        double most = 0;
        for (double u : until) {
            most = Math.max(most, u);
        }
        for (double f : PROBES) {
            double g = Math.max(TafbmPlan.GATE, f * most);
            Coordinate[] r = new SlotRetraction(slots, until).at(plan, g);
            if (r == null || !Validity.isSimpleShell(r, factory)) {
                return false;
            }
        }
        return true;
    }

    /** How many slots are made shallower. */
    int slots() {
        return slots.length;
    }

    /** Whether some slot is shallower than its full depth at g (then {@link #at} clips). */
    boolean active(double g) {
        return g < latest;
    }

    /** The ring at g, the slots still retracting at g cut off at g / until of their depth. */
    Coordinate[] at(RingPlan plan, double g) {
        int active = 0;
        for (double u : until) {
            active += g < u ? 1 : 0;
        }
        if (active == 0) {
            return plan.at(g);
        }
        int[][] s = new int[active][];
        double[] share = new double[active];
        int k = 0;
        for (int i = 0; i < slots.length; i++) {
            if (g < until[i]) {
                s[k] = slots[i];
                share[k++] = g / until[i];
            }
        }
        return plan.atClipped(g, s, share);
    }
}
