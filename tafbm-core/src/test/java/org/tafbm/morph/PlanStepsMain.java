package org.tafbm.morph;

import java.util.ArrayList;
import java.util.List;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.construction.RingPlan;
import org.tafbm.internal.Rings;
import org.tafbm.matching.SideMatcher;
import org.tafbm.matching.SideMatching;
import org.tafbm.testdata.NlsPairs;

/**
 * Throwaway timing harness (not a test): TafbmMorpher.plan's steps, replayed one by one with System.nanoTime
 * (thread CPU time unless -Dwall=true) around each, over the 574 NLS pairs, several rounds after a warm-up. Prints µs per pair for each step.
 */
public final class PlanStepsMain {
    static final String[] STEPS = {"forMorph", "copies", "centroids", "cleanCcw", "HoleMatching.of", "Gates.of",
        "shell:SideMatcher", "shell:RingPlan.of", "shell:probes", "matchHoles", "oneSided", "TafbmPlan", "total",
        "(17 at() of shell)", "(clock overhead)"};
    static final long[] T = new long[STEPS.length];
    static long candidates;
    static long probes;
    static final TafbmOptions OPT = TafbmOptions.defaults();
    /** Thread CPU time (default: the machine is shared, wall time counts other processes' turns) or wall time. */
    static final boolean WALL = Boolean.getBoolean("wall");
    static final java.lang.management.ThreadMXBean MX = java.lang.management.ManagementFactory.getThreadMXBean();

    static long now() {
        return WALL ? System.nanoTime() : MX.getCurrentThreadCpuTime();
    }

    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 20;
        List<NlsPairs.Pair> pairs = NlsPairs.all();
        for (int w = 0; w < 10; w++) {
            for (NlsPairs.Pair p : pairs) {
                plan(p.detailed(), p.generalized());
            }
        }
        java.util.Arrays.fill(T, 0);
        candidates = 0;
        probes = 0;
        for (int r = 0; r < rounds; r++) {
            for (NlsPairs.Pair p : pairs) {
                plan(p.detailed(), p.generalized());
            }
        }
        double n = (double) rounds * pairs.size();
        for (int i = 0; i < STEPS.length; i++) {
            System.out.printf("%-22s %8.2f us/pair%n", STEPS[i], T[i] / n / 1000);
        }
        System.out.printf("shell candidates per pair %.3f, probes per pair %.3f%n", candidates / n, probes / n);
    }

    static TafbmPlan plan(Polygon detailed, Polygon generalized) {
        long t0 = now();
        Polygon a = MorphInput.forMorph(detailed, "detailed");
        Polygon b = MorphInput.forMorph(generalized, "generalized");
        long t1 = now();
        a = (Polygon) a.copy();
        b = (Polygon) b.copy();
        long t2 = now();
        GeometryFactory f = a.getFactory();
        double radius = OPT.radiusFor(b.getArea());
        Coordinate centre = a.getCentroid().getCoordinate();
        Coordinate cb = b.getCentroid().getCoordinate();
        Coordinate moved = new Coordinate(centre.x - cb.x, centre.y - cb.y);
        Coordinate none = new Coordinate(0, 0);
        Coordinate[] frames = a.getEnvelopeInternal().intersects(b.getEnvelopeInternal())
                ? new Coordinate[] {none, moved} : new Coordinate[] {moved, none};
        long t3 = now();
        Coordinate[] shellA = Rings.cleanCcw(a.getExteriorRing());
        Coordinate[] shellB = Rings.cleanCcw(b.getExteriorRing());
        long t4 = now();
        HoleMatching holes = HoleMatching.of(a, b);
        long t5 = now();
        Gates gates = Gates.of(f, a, b, shellA, shellB, holes);
        long t6 = now();
        ValidityRepair.ShellMatch shell = matchShell(gates, radius, OPT.angleTolerance(), frames,
                gates.forced() != null, f, centre);
        long t7 = now();
        long keep6 = T[6];
        long keep7 = T[7];
        List<TafbmPlan.MatchedHole> matched = matchHoles(holes, a, b, shell.shift());
        T[6] = keep6;
        T[7] = keep7;
        long t8 = now();
        List<OneSidedHole> oneSided = holes.oneSided(a, b, PlanStepsMain::cw, gates.joinedA(), gates.joinedB());
        long t9 = now();
        TafbmPlan plan = new TafbmPlan(a, b, shell.plan(), matched, oneSided, gates.closing(shell.plan()),
                gates.opening(shell.plan()), shell.radius(), shell.angleTolerance());
        long t10 = now();
        T[0] += t1 - t0;
        T[1] += t2 - t1;
        T[2] += t3 - t2;
        T[3] += t4 - t3;
        T[4] += t5 - t4;
        T[5] += t6 - t5;
        T[9] += t8 - t7;
        T[10] += t9 - t8;
        T[11] += t10 - t9;
        T[12] += t10 - t0;
        long s0 = now();
        for (int k = 0; k < 17; k++) {
            shell.plan().at((k + 0.5) / 17);
        }
        T[13] += now() - s0;
        long c0 = now();
        T[14] += now() - c0;
        return plan;
    }

    static ValidityRepair.ShellMatch matchShell(Gates gates, double radius, double delta, Coordinate[] frames,
            boolean slits, GeometryFactory factory, Coordinate centre) {
        ValidityRepair.ShellMatch first = null;
        for (boolean forced : slits ? new boolean[] {false, true} : new boolean[] {false}) {
            for (double tolerance : ValidityRepair.angleTolerances(delta)) {
                for (Coordinate frame : frames) {
                    for (double factor : ValidityRepair.RADIUS_FACTORS) {
                        candidates++;
                        RingPlan candidate = ringPlan(gates.ringA(), gates.ringB(), forced ? gates.forced() : null,
                                radius * factor, tolerance, null, centre, frame);
                        if (first == null) {
                            first = new ValidityRepair.ShellMatch(candidate, radius, delta, frames[0]);
                        }
                        long s = now();
                        boolean ok = probesValid(candidate, factory);
                        T[8] += now() - s;
                        if (ok) {
                            return new ValidityRepair.ShellMatch(candidate, radius * factor, tolerance, frame);
                        }
                    }
                }
            }
        }
        return first;
    }

    static boolean probesValid(RingPlan plan, GeometryFactory factory) {
        for (double g : ValidityRepair.PROBES) {
            probes++;
            Coordinate[] c = plan.at(g);
            if (c == null || !plan.isSimple(c, factory)) {
                return false;
            }
        }
        return true;
    }

    static RingPlan ringPlan(Coordinate[] ca, Coordinate[] cb, int[] forced, double radius, double delta,
            Coordinate anchor, Coordinate centre, Coordinate shift) {
        long s0 = now();
        Coordinate[] moved = new Coordinate[cb.length];
        for (int i = 0; i < cb.length; i++) {
            moved[i] = new Coordinate(cb[i].x + shift.x, cb[i].y + shift.y);
        }
        SideMatching m = new SideMatcher(radius, delta).match(ca, moved, forced);
        long s1 = now();
        RingPlan p = RingPlan.of(m, anchor, RingPlan.Pin.CENTRE, centre, shift);
        long s2 = now();
        T[6] += s1 - s0;
        T[7] += s2 - s1;
        return p;
    }

    static List<TafbmPlan.MatchedHole> matchHoles(HoleMatching holes, Polygon a, Polygon b, Coordinate shift) {
        GeometryFactory f = a.getFactory();
        List<TafbmPlan.MatchedHole> matched = new ArrayList<>();
        for (int[] ij : holes.pairs()) {
            LinearRing holeA = a.getInteriorRingN(ij[0]);
            LinearRing holeB = b.getInteriorRingN(ij[1]);
            double radius = OPT.radiusFor(f.createPolygon(holeB.getCoordinates()).getArea());
            Coordinate centre = f.createPolygon(holeA.getCoordinates()).getCentroid().getCoordinate();
            RingPlan plan = ringPlan(Rings.cleanCcw(holeA), Rings.cleanCcw(holeB), null, radius,
                    OPT.angleTolerance(), null, centre, shift);
            matched.add(new TafbmPlan.MatchedHole(plan, cw(holeA), cw(holeB)));
        }
        return matched;
    }

    static Coordinate[] cw(LinearRing r) {
        return Rings.closed(Rings.cleanCcw(r), false);
    }
}
