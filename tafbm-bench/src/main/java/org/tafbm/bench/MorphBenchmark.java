package org.tafbm.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.simplify.DouglasPeuckerSimplifier;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.tafbm.bench.internal.NlsPairs;
import org.tafbm.morph.LinearMorpher;
import org.tafbm.morph.MorphPlan;
import org.tafbm.morph.MorphStrategy;
import org.tafbm.morph.TafbmMorpher;
import org.tafbm.morph.TafbmPlan;

/**
 * Plan and evaluate costs on the bundled NLS Helsinki 1:50k pairs and the tiled scale series
 * ({@link NlsPairs#tiled(int)}: 1,000, 10,000 and 100,000 pairs, the real set repeated on a grid).
 *
 * <p>Every benchmark handles <em>one</em> footprint (or pair) per operation, cycling through the set, so each
 * score is the cost per footprint in ns and the set is walked as a renderer walks its features. The g of each
 * evaluation cycles through 0.05, 0.10, ..., 0.95 on its own counter (19 values; for a set whose size is a multiple
 * of 19, such as the 532 plain pairs of {@link Kind}, the cycle shifts by one at each pass, so every footprint meets
 * every g), which the JIT cannot fold.
 *
 * <p>What a set's size does: at(g) reads its plan's arrays (about 1.3 KB for a plain pair of ~18 sides), so the
 * 1,000 plans of {@link #at} outgrow a 1 MB per-core L2 cache where the at most 574 of {@link #atKind} fit: the mix
 * costs more per footprint than the kinds' weighted mean (a thread-CPU check: the same 1,000 evaluations 1.4 ×
 * with 1,000 distinct plans than with 574 shared ones).
 *
 * <ul>
 *   <li>{@link #plan}: {@code new TafbmMorpher().plan(a, b)} of one pair.</li>
 *   <li>{@link #at}: a prepared TAFBM plan evaluated at g.</li>
 *   <li>{@link #copyFloor}: a's coordinates copied into a new JTS polygon, the least any morph has to do.</li>
 *   <li>{@link #linearAt}: the linear vertex interpolation baseline's prepared plan at the same g.</li>
 *   <li>{@link #simplify}: JTS Douglas-Peucker on a with a 2 m tolerance (roughly 1:50k: 0.04 mm on paper),
 *       for scale: the usual on-the-fly generalization a renderer might do instead of morphing.</li>
 *   <li>{@link #planKind} and {@link #atKind}: plan and at over the bundled pairs of one topology kind only
 *       ({@link Kind}: plain, courtyard, gate, slot), for what a courtyard, a gate that shuts and a slot closed
 *       across its width cost against a plain pair.</li>
 * </ul>
 *
 * <p>All data is deterministic (built in {@code @Setup(Level.Trial)}); results are returned to JMH so nothing
 * is dead code.
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 8, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(value = 1, jvmArgsAppend = {"-Xms3g", "-Xmx3g"})
public class MorphBenchmark {
    /** The g sweep: 0.05 to 0.95 in steps of 0.05. */
    static final double[] SWEEP = sweep();

    /** Douglas-Peucker tolerance in metres for {@link #simplify}. */
    static final double SIMPLIFY_TOLERANCE = 2.0;

    private static double[] sweep() {
        double[] g = new double[19];
        for (int i = 0; i < g.length; i++) {
            g[i] = (i + 1) * 0.05;
        }
        return g;
    }

    /** A cursor over a set of n items and over the g sweep. One per thread (the benchmarks are single threaded). */
    abstract static class Cursor {
        private int item;
        private int step;

        final int nextItem(int n) {
            int i = item;
            item = i + 1 == n ? 0 : i + 1;
            if (item == 0 && n % SWEEP.length == 0) {
                // n a multiple of 19 (the 532 plain pairs of atKind): shift the g cycle once per pass, or each
                // footprint would meet one g only
                step = step + 1 == SWEEP.length ? 0 : step + 1;
            }
            return i;
        }

        final double nextG() {
            int s = step;
            step = s + 1 == SWEEP.length ? 0 : s + 1;
            return SWEEP[s];
        }
    }

    /** The pairs of the scale series, unplanned: input of {@link #plan}. */
    @State(Scope.Thread)
    public static class Pairs extends Cursor {
        @Param({"1000", "10000", "100000"})
        public int pairs;

        Polygon[] detailed;
        Polygon[] generalized;

        @Setup(Level.Trial)
        public void setUp() {
            NlsPairs.Pair[] p = NlsPairs.tiled(pairs);
            detailed = new Polygon[p.length];
            generalized = new Polygon[p.length];
            for (int i = 0; i < p.length; i++) {
                detailed[i] = p[i].detailed();
                generalized[i] = p[i].generalized();
            }
        }
    }

    /** The detailed footprints a of the series: input of {@link #copyFloor} and {@link #simplify}. */
    @State(Scope.Thread)
    public static class Footprints extends Cursor {
        @Param({"1000", "10000"})
        public int pairs;

        Polygon[] detailed;

        @Setup(Level.Trial)
        public void setUp() {
            NlsPairs.Pair[] p = NlsPairs.tiled(pairs);
            detailed = new Polygon[p.length];
            for (int i = 0; i < p.length; i++) {
                detailed[i] = p[i].detailed();
            }
        }
    }

    /** Prepared plans of one strategy for the whole series. */
    abstract static class Plans extends Cursor {
        MorphPlan[] plans;

        final void prepare(MorphStrategy strategy, int pairs) {
            NlsPairs.Pair[] p = NlsPairs.tiled(pairs);
            plans = new MorphPlan[p.length];
            for (int i = 0; i < p.length; i++) {
                plans[i] = strategy.plan(p[i].detailed(), p[i].generalized());
            }
        }
    }

    /** Prepared TAFBM plans: input of {@link #at}. */
    @State(Scope.Thread)
    public static class TafbmPlans extends Plans {
        @Param({"1000", "10000"})
        public int pairs;

        @Setup(Level.Trial)
        public void setUp() {
            prepare(new TafbmMorpher(), pairs);
        }
    }

    /** Prepared linear-interpolation plans: input of {@link #linearAt}. */
    @State(Scope.Thread)
    public static class LinearPlans extends Plans {
        @Param({"1000", "10000"})
        public int pairs;

        @Setup(Level.Trial)
        public void setUp() {
            prepare(baseline(), pairs);
        }
    }

    /**
     * The bundled pairs of one topology kind, with their TAFBM plans: {@code plain} (no hole on either side, no
     * gate, no slot), {@code courtyard} (holes, matched or on one side only, but no gate and no slot), {@code gate}
     * (a courtyard whose gate shuts or opens between a and b), {@code slot} (a slot of a that b fills, closed across
     * its width, and no gate). Input of {@link #planKind} and {@link #atKind}.
     */
    @State(Scope.Thread)
    public static class Kind extends Cursor {
        @Param({"plain", "courtyard", "gate", "slot"})
        public String kind;

        Polygon[] detailed;
        Polygon[] generalized;
        MorphPlan[] plans;

        @Setup(Level.Trial)
        public void setUp() {
            List<Polygon> a = new ArrayList<>();
            List<Polygon> b = new ArrayList<>();
            List<MorphPlan> p = new ArrayList<>();
            for (NlsPairs.Pair pair : NlsPairs.bundled()) {
                TafbmPlan plan = new TafbmMorpher().plan(pair.detailed(), pair.generalized());
                if (kindOf(pair.detailed(), pair.generalized(), plan).equals(kind)) {
                    a.add(pair.detailed());
                    b.add(pair.generalized());
                    p.add(plan);
                }
            }
            if (p.isEmpty()) {
                throw new IllegalStateException("no bundled pair of kind " + kind);
            }
            detailed = a.toArray(new Polygon[0]);
            generalized = b.toArray(new Polygon[0]);
            plans = p.toArray(new MorphPlan[0]);
        }
    }

    /** A pair's topology kind ({@link Kind}). */
    static String kindOf(Polygon a, Polygon b, TafbmPlan plan) {
        if (plan.closingGates() + plan.openingGates() > 0) {
            return "gate";
        }
        if (plan.closedSlots() > 0) {
            return "slot";
        }
        return a.getNumInteriorRing() + b.getNumInteriorRing() > 0 ? "courtyard" : "plain";
    }

    /** How many bundled pairs each kind has, for the report: "plain=…,courtyard=…,gate=…,slot=…". */
    static String kindCounts() {
        int[] n = new int[4];
        List<String> kinds = List.of("plain", "courtyard", "gate", "slot");
        for (NlsPairs.Pair pair : NlsPairs.bundled()) {
            TafbmPlan plan = new TafbmMorpher().plan(pair.detailed(), pair.generalized());
            n[kinds.indexOf(kindOf(pair.detailed(), pair.generalized(), plan))]++;
        }
        return String.format(Locale.ROOT, "plain=%d,courtyard=%d,gate=%d,slot=%d", n[0], n[1], n[2], n[3]);
    }

    /** The linear vertex interpolation baseline. */
    static MorphStrategy baseline() {
        return new LinearMorpher();
    }

    /** The TAFBM plan of one pair. Score: ns per pair. */
    @Benchmark
    public MorphPlan plan(Pairs s) {
        int i = s.nextItem(s.detailed.length);
        return new TafbmMorpher().plan(s.detailed[i], s.generalized[i]);
    }

    /** A prepared TAFBM plan at g. Score: ns per footprint. */
    @Benchmark
    public Polygon at(TafbmPlans s) {
        return s.plans[s.nextItem(s.plans.length)].at(s.nextG());
    }

    /** The TAFBM plan of one bundled pair of one topology kind. Score: ns per pair. */
    @Benchmark
    public MorphPlan planKind(Kind s) {
        int i = s.nextItem(s.detailed.length);
        return new TafbmMorpher().plan(s.detailed[i], s.generalized[i]);
    }

    /** A prepared TAFBM plan of one topology kind at g. Score: ns per footprint. */
    @Benchmark
    public Polygon atKind(Kind s) {
        return s.plans[s.nextItem(s.plans.length)].at(s.nextG());
    }

    /** a's coordinates into a new polygon. Score: ns per footprint. */
    @Benchmark
    public Polygon copyFloor(Footprints s) {
        return copy(s.detailed[s.nextItem(s.detailed.length)]);
    }

    /** A prepared linear-interpolation plan at g. Score: ns per footprint. */
    @Benchmark
    public Polygon linearAt(LinearPlans s) {
        return s.plans[s.nextItem(s.plans.length)].at(s.nextG());
    }

    /** Douglas-Peucker on a at {@value #SIMPLIFY_TOLERANCE} m. Score: ns per footprint. */
    @Benchmark
    public Geometry simplify(Footprints s) {
        return DouglasPeuckerSimplifier.simplify(s.detailed[s.nextItem(s.detailed.length)], SIMPLIFY_TOLERANCE);
    }

    /**
     * A new polygon with new coordinates equal to a's: one Coordinate per vertex, one array per ring, one ring
     * object per ring and the polygon, which is what every morph result costs at least (TAFBM's at(g) likewise
     * builds a fresh Coordinate[] and hands it to the factory, which wraps it without copying).
     */
    static Polygon copy(Polygon a) {
        GeometryFactory f = a.getFactory();
        LinearRing shell = f.createLinearRing(copy(a.getExteriorRing().getCoordinateSequence()));
        int holes = a.getNumInteriorRing();
        if (holes == 0) {
            return f.createPolygon(shell);
        }
        LinearRing[] h = new LinearRing[holes];
        for (int k = 0; k < holes; k++) {
            h[k] = f.createLinearRing(copy(a.getInteriorRingN(k).getCoordinateSequence()));
        }
        return f.createPolygon(shell, h);
    }

    private static Coordinate[] copy(CoordinateSequence seq) {
        Coordinate[] c = new Coordinate[seq.size()];
        for (int i = 0; i < c.length; i++) {
            c[i] = new Coordinate(seq.getX(i), seq.getY(i));
        }
        return c;
    }
}
