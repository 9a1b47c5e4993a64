package org.tafbm.morph;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.IntConsumer;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.tafbm.construction.RingPlan;
import org.tafbm.internal.Rings;
import org.tafbm.matching.SideMatcher;
import org.tafbm.matching.SideMatching;
import org.tafbm.testdata.NlsPairs;

/**
 * Speed-work diagnostic, not a test: the thread-CPU time (ThreadMXBean) of each step of {@link TafbmMorpher#plan}
 * on the bundled NLS pairs, each step run on its own over every pair (its inputs made beforehand), summed over the
 * pairs and divided by their count; the median and least of the second half of the rounds are printed (the first half warm the JIT). The steps
 * replay TafbmMorpher's, with the default options; the total is TafbmMorpher itself. Run with the test classpath:
 * {@code java -cp ... org.tafbm.morph.PlanSplit [rounds]}; {@code -Dsplit.only=prefix,prefix} runs only the steps whose
 * names start so.
 */
public final class PlanSplit {
    private static final ThreadMXBean CPU = ManagementFactory.getThreadMXBean();
    private static final TafbmOptions OPTIONS = TafbmOptions.defaults();

    private PlanSplit() {
    }

    /** One pair's intermediate values, as TafbmMorpher makes them. */
    private static final class Pair {
        Polygon rawA;
        Polygon rawB;
        Polygon a;
        Polygon b;
        GeometryFactory f;
        double radius;
        Coordinate centre;
        Coordinate[] frames;
        Coordinate[] shellA;
        Coordinate[] shellB;
        HoleMatching holes;
        Gates gates;
        boolean searched;
        boolean pocket;
        /** Whether the slot search asked for the plain plan's steadiness, and its answer. */
        boolean asked;
        boolean worth;
        RingPlan plain;
        SlotSpike.Spiked spikes;
        ValidityRepair.ShellMatch spiked;
        List<Object[]> candidates = new ArrayList<>();
        List<SideMatching> matchings = new ArrayList<>();
        List<RingPlan> plans = new ArrayList<>();
        ValidityRepair.ShellMatch shell;
        List<TafbmPlan.MatchedHole> matched;
    }

    public static void main(String[] args) {
        int rounds = args.length > 0 ? Integer.parseInt(args[0]) : 5;
        Object state = setUp(System.getProperty("split.only"));
        @SuppressWarnings("unchecked")
        Map<String, IntConsumer> steps = (Map<String, IntConsumer>) ((Object[]) state)[1];
        Pair[] pairs = (Pair[]) ((Object[]) state)[0];
        Map<String, double[]> times = new LinkedHashMap<>();
        for (String k : steps.keySet()) {
            times.put(k, new double[rounds]);
        }
        for (int round = 0; round < rounds; round++) {
            double[] t = round(state);
            int k = 0;
            for (double[] v : times.values()) {
                v[round] = t[k++];
            }
        }
        // the first half of the rounds warm the JIT; the median and the least of the rest are printed
        System.out.printf("%d pairs, %d rounds (first %d warm-up), thread-CPU us per pair (sum over the pairs / %d):"
                + " median, min%n", pairs.length, rounds, rounds / 2, pairs.length);
        times.forEach((k, v) -> {
            double[] rest = java.util.Arrays.copyOfRange(v, rounds / 2, rounds);
            java.util.Arrays.sort(rest);
            System.out.printf("%-58s %9.2f %9.2f%n", k, rest[rest.length / 2], rest[0]);
        });
        counts(pairs);
    }

    /**
     * The pairs prepared and the steps to time (those whose names start with one of the comma-separated prefixes
     * in only, or all): an opaque state for {@link #round} (public for a driver that times two builds in one JVM,
     * each from its own class loader).
     */
    public static Object setUp(String only) {
        List<NlsPairs.Pair> all = NlsPairs.all();
        Pair[] pairs = new Pair[all.size()];
        for (int i = 0; i < pairs.length; i++) {
            pairs[i] = prepare(all.get(i));
        }
        Map<String, IntConsumer> steps = steps(pairs);
        if (only != null) {
            List<String> prefixes = List.of(only.split(","));
            steps.keySet().removeIf(k -> prefixes.stream().noneMatch(k.trim()::startsWith));
        }
        return new Object[] {pairs, steps};
    }

    /** The names of the state's steps, in order. */
    @SuppressWarnings("unchecked")
    public static String[] names(Object state) {
        return ((Map<String, IntConsumer>) ((Object[]) state)[1]).keySet().toArray(new String[0]);
    }

    /** One round: each step over every pair, its thread-CPU µs per pair, in the order of {@link #names}. */
    @SuppressWarnings("unchecked")
    public static double[] round(Object state) {
        Pair[] pairs = (Pair[]) ((Object[]) state)[0];
        Map<String, IntConsumer> steps = (Map<String, IntConsumer>) ((Object[]) state)[1];
        double[] out = new double[steps.size()];
        int k = 0;
        for (IntConsumer s : steps.values()) {
            long t0 = CPU.getCurrentThreadCpuTime();
            for (int i = 0; i < pairs.length; i++) {
                s.accept(i);
            }
            out[k++] = (CPU.getCurrentThreadCpuTime() - t0) / 1e3 / pairs.length;
        }
        return out;
    }

    private static void counts(Pair[] pairs) {
        int forced = 0;
        int searched = 0;
        int pocket = 0;
        int asked = 0;
        int worth = 0;
        int spikes = 0;
        int kept = 0;
        int candidates = 0;
        int holes = 0;
        int[] byCount = new int[64];
        for (Pair p : pairs) {
            forced += p.gates.forced() != null ? 1 : 0;
            searched += p.searched ? 1 : 0;
            pocket += p.pocket ? 1 : 0;
            asked += p.asked ? 1 : 0;
            worth += p.worth ? 1 : 0;
            spikes += p.spikes != null ? 1 : 0;
            kept += p.spiked != null ? 1 : 0;
            candidates += p.candidates.size();
            byCount[Math.min(63, p.candidates.size())]++;
            holes += p.matched.size();
        }
        System.out.printf("pairs with courtyard slits (no slot search) %d; shells searched (<= %d vertices) %d; "
                + "past the pockets %d; worth searching %d; reach the overlay %d; with a slot %d; spiked plan kept %d%n",
                forced, SlotSpike.MAX_VERTICES, searched, asked, worth, pocket, spikes, kept);
        System.out.printf("matchShell candidates %d (per pair: ", candidates);
        for (int k = 0; k < 64; k++) {
            if (byCount[k] > 0) {
                System.out.printf("%d x%d ", k, byCount[k]);
            }
        }
        System.out.printf("); matched holes %d%n", holes);
    }

    private static Pair prepare(NlsPairs.Pair in) {
        Pair p = new Pair();
        p.rawA = in.detailed();
        p.rawB = in.generalized();
        prep(p);
        p.holes = HoleMatching.of(p.a, p.b);
        p.gates = Gates.of(p.f, p.a, p.b, p.shellA, p.shellB, p.holes);
        p.searched = p.gates.forced() == null && p.shellA.length <= SlotSpike.MAX_VERTICES
                && p.shellB.length <= SlotSpike.MAX_VERTICES;
        p.spikes = p.gates.forced() == null ? SlotSpike.of(p.f, p.shellA, p.shellB, false, () -> {
            p.asked = true;
            p.plain = plainPlan(p);
            p.worth = SpikeSteadiness.worthSearching(p.plain, p.shellA, p.shellB, false);
            return p.worth;
        }) : null;
        p.pocket = p.worth && reachesOverlay(p);
        p.spiked = p.spikes == null ? null : spikedShell(p);
        if (p.spiked == null) {
            p.shell = ValidityRepair.matchShell((r, delta, shift, forced) -> {
                p.candidates.add(new Object[] {r, delta, shift, forced});
                SideMatching m = match(p.gates.ringA(), p.gates.ringB(), forced ? p.gates.forced() : null, r, delta,
                        shift);
                p.matchings.add(m);
                RingPlan plan = RingPlan.of(m, null, RingPlan.Pin.CENTRE, p.centre, shift);
                p.plans.add(plan);
                return plan;
            }, p.radius, OPTIONS.angleTolerance(), p.frames, p.gates.forced() != null, p.f);
        } else {
            p.shell = p.spiked;
        }
        p.matched = matchHoles(p);
        return p;
    }

    private static void prep(Pair p) {
        // as TafbmMorpher: the check hands back the cleaned shells where it made them
        Coordinate[][] cleanA = new Coordinate[1][];
        Coordinate[][] cleanB = new Coordinate[1][];
        Polygon a = MorphInput.forMorph(p.rawA, "detailed", cleanA);
        Polygon b = MorphInput.forMorph(p.rawB, "generalized", cleanB);
        p.a = (Polygon) a.copy();
        p.b = (Polygon) b.copy();
        p.f = p.a.getFactory();
        p.radius = OPTIONS.radiusFor(p.b.getArea());
        p.centre = p.a.getCentroid().getCoordinate();
        Coordinate cb = p.b.getCentroid().getCoordinate();
        Coordinate moved = new Coordinate(p.centre.x - cb.x, p.centre.y - cb.y);
        Coordinate none = new Coordinate(0, 0);
        p.frames = p.a.getEnvelopeInternal().intersects(p.b.getEnvelopeInternal())
                ? new Coordinate[] {none, moved} : new Coordinate[] {moved, none};
        p.shellA = cleanA[0] != null ? cleanA[0] : Rings.cleanCcw(p.a.getExteriorRing());
        p.shellB = cleanB[0] != null ? cleanB[0] : Rings.cleanCcw(p.b.getExteriorRing());
    }

    private static Map<String, IntConsumer> steps(Pair[] ps) {
        Map<String, IntConsumer> s = new LinkedHashMap<>();
        TafbmMorpher morpher = new TafbmMorpher();
        s.put("TOTAL TafbmMorpher.plan", i -> morpher.plan(ps[i].rawA, ps[i].rawB));
        s.put("MorphInput.forMorph x2", i -> {
            MorphInput.forMorph(ps[i].rawA, "detailed");
            MorphInput.forMorph(ps[i].rawB, "generalized");
        });
        s.put("input+copy+centroids+frames+cleaned (incl. MorphInput)", i -> {
            Pair q = new Pair();
            q.rawA = ps[i].rawA;
            q.rawB = ps[i].rawB;
            prep(q);
        });
        s.put("HoleMatching.of", i -> HoleMatching.of(ps[i].a, ps[i].b));
        s.put("Gates.of", i -> Gates.of(ps[i].f, ps[i].a, ps[i].b, ps[i].shellA, ps[i].shellB, ps[i].holes));
        s.put("SlotSpike.of (shell) all, asking for steadiness (incl. the plain plan)", i -> {
            Pair p = ps[i];
            if (p.gates.forced() == null) {
                SlotSpike.of(p.f, p.shellA, p.shellB, false, () -> SpikeSteadiness.worthSearching(plainPlan(p), p.shellA, p.shellB,
                        false));
            }
        });
        s.put("  SlotSpike sub: search to the pockets (all searched)", i -> {
            if (ps[i].searched) {
                SlotSpike.search(ps[i].f, ps[i].shellA, ps[i].shellB, false, () -> false);
            }
        });
        s.put("  SlotSpike sub: worthSearching (pairs asked; plain plan made before)", i -> {
            Pair p = ps[i];
            if (p.asked) {
                SpikeSteadiness.worthSearching(p.plain, p.shellA, p.shellB, false);
            }
        });
        s.put("  SlotSpike sub: search after the pockets, before the overlay (pairs worth it)", i -> {
            if (ps[i].worth) {
                SlotSpike.search(ps[i].f, ps[i].shellA, ps[i].shellB, false);
            }
        });
        s.put("  SlotSpike sub: overlay b - a (pairs reaching it)", i -> {
            if (ps[i].pocket) {
                Pair p = ps[i];
                OverlayNGRobust.overlay(p.f.createPolygon(closed(p.shellB)), p.f.createPolygon(closed(p.shellA)),
                        OverlayNG.DIFFERENCE);
            }
        });
        s.put("spikedShell (pairs with a slot)", i -> {
            if (ps[i].spikes != null) {
                spikedShell(ps[i]);
            }
        });
        s.put("matchShell all (unspiked pairs)", i -> {
            Pair p = ps[i];
            if (p.spiked == null) {
                ValidityRepair.matchShell((r, delta, shift, forced) -> RingPlan.of(match(p.gates.ringA(),
                        p.gates.ringB(), forced ? p.gates.forced() : null, r, delta, shift), null,
                        RingPlan.Pin.CENTRE, p.centre, shift), p.radius, OPTIONS.angleTolerance(), p.frames,
                        p.gates.forced() != null, p.f);
            }
        });
        s.put("  matchShell sub: SideMatcher.match (incl. shift copy)", i -> {
            Pair p = ps[i];
            for (Object[] c : p.candidates) {
                match(p.gates.ringA(), p.gates.ringB(), (Boolean) c[3] ? p.gates.forced() : null, (Double) c[0],
                        (Double) c[1], (Coordinate) c[2]);
            }
        });
        s.put("  matchShell sub: RingPlan.of", i -> {
            Pair p = ps[i];
            for (int k = 0; k < p.candidates.size(); k++) {
                RingPlan.of(p.matchings.get(k), null, RingPlan.Pin.CENTRE, p.centre, (Coordinate) p.candidates.get(k)[2]);
            }
        });
        s.put("  matchShell sub: probesValid", i -> {
            for (RingPlan plan : ps[i].plans) {
                ValidityRepair.probesValid(plan, ps[i].f);
            }
        });
        s.put("matchHoles (incl. holes' SlotSpike)", i -> matchHoles(ps[i]));
        s.put("oneSided + new TafbmPlan", i -> {
            Pair p = ps[i];
            List<OneSidedHole> oneSided = p.holes.oneSided(p.a, p.b, r -> Rings.closed(Rings.cleanCcw(r), false),
                    p.gates.joinedA(), p.gates.joinedB());
            new TafbmPlan(p.a, p.b, p.shell.plan(), p.matched, oneSided,
                    p.spiked != null ? p.spikes.cuts(p.shell.plan()) : p.gates.closing(p.shell.plan()),
                    p.gates.opening(p.shell.plan()), p.shell.radius(), p.shell.angleTolerance());
        });
        return s;
    }

    /** The shell's plain plan in the first frame, as TafbmMorpher makes it for the slot search. */
    private static RingPlan plainPlan(Pair p) {
        return RingPlan.of(match(p.shellA, p.shellB, null, p.radius, OPTIONS.angleTolerance(), p.frames[0]), null,
                RingPlan.Pin.CENTRE, p.centre, p.frames[0]);
    }

    /** Whether SlotSpike.of reaches its overlay for the pair's shells. */
    private static boolean reachesOverlay(Pair p) {
        return SlotSpike.search(p.f, p.shellA, p.shellB, false) != null;
    }

    private static ValidityRepair.ShellMatch spikedShell(Pair p) {
        Coordinate none = p.frames[0];
        RingPlan plan = RingPlan.of(match(p.shellA, p.spikes.ring(), p.spikes.forced(), p.radius,
                OPTIONS.angleTolerance(), none), null, RingPlan.Pin.CENTRE, p.centre, none);
        if (!ValidityRepair.probesValid(plan, p.f)) {
            return null;
        }
        // the plain plan was made by the slot search (TafbmMorpher reuses it)
        return SpikeSteadiness.steadier(plan, p.plain, SpikeSteadiness.enough(p.shellA, p.shellB, false))
                ? new ValidityRepair.ShellMatch(plan, p.radius, OPTIONS.angleTolerance(), none) : null;
    }

    private static SideMatching match(Coordinate[] ca, Coordinate[] cb, int[] forced, double radius, double delta,
            Coordinate shift) {
        Coordinate[] moved = new Coordinate[cb.length];
        for (int i = 0; i < cb.length; i++) {
            moved[i] = new Coordinate(cb[i].x + shift.x, cb[i].y + shift.y);
        }
        return new SideMatcher(radius, delta).match(ca, moved, forced);
    }

    private static List<TafbmPlan.MatchedHole> matchHoles(Pair p) {
        List<TafbmPlan.MatchedHole> matched = new ArrayList<>();
        Coordinate shift = p.shell.shift();
        for (int[] ij : p.holes.pairs()) {
            var holeA = p.a.getInteriorRingN(ij[0]);
            var holeB = p.b.getInteriorRingN(ij[1]);
            double radius = OPTIONS.radiusFor(p.f.createPolygon(holeB.getCoordinates()).getArea());
            Coordinate centre = p.f.createPolygon(holeA.getCoordinates()).getCentroid().getCoordinate();
            Coordinate[] ca = Rings.cleanCcw(holeA);
            Coordinate[] cb = Rings.cleanCcw(holeB);
            RingPlan plan = RingPlan.of(match(ca, cb, null, radius, OPTIONS.angleTolerance(), shift), null,
                    RingPlan.Pin.CENTRE, centre, shift);
            SlotSpike.Spiked spikes = SlotSpike.of(p.f, ca, cb, true,
                    () -> SpikeSteadiness.worthSearching(plan, ca, cb, true));
            RingPlan spiked = spikes == null ? null : RingPlan.of(match(ca, spikes.ring(), spikes.forced(), radius,
                    OPTIONS.angleTolerance(), shift), null, RingPlan.Pin.CENTRE, centre, shift);
            boolean use = spiked != null && ValidityRepair.probesValid(spiked, p.f)
                    && SpikeSteadiness.steadier(spiked, plan, SpikeSteadiness.enough(ca, cb, true));
            matched.add(new TafbmPlan.MatchedHole(use ? spiked : plan, Rings.closed(ca, false),
                    Rings.closed(cb, false), use ? spikes.cuts(spiked) : new int[0][]));
        }
        return matched;
    }

    private static Coordinate[] closed(Coordinate[] open) {
        Coordinate[] c = java.util.Arrays.copyOf(open, open.length + 1);
        c[open.length] = open[0];
        return c;
    }
}
