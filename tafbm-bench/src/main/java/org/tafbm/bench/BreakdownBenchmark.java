package org.tafbm.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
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
import org.tafbm.construction.Validity;
import org.tafbm.morph.MorphPlan;
import org.tafbm.morph.TafbmMorpher;

/**
 * Diagnostic, not a target: where {@link MorphBenchmark#at}'s time goes on the 1,000-pair set, split by what
 * TafbmPlan.evaluate does (read in its source): every regular result's shell is checked for simplicity
 * ({@code RingPlan.isSimple}: only the side pairs whose plan-time vertex boxes meet, O(m) plus candidates, and the
 * full all-pairs scan {@link Validity#isSimpleShell} whenever a vertex leaves its box); a result with holes is
 * checked as a whole with {@code Validity.isValidPolygon} (its holes: each one's simplicity unless its plan found
 * it simple, the sides of rings that reach into each other's envelopes, nesting; the shell, already found simple,
 * is not scanned again); where that fails, the hole repair fits each hole with JTS {@code IsValidOp} (bisection on
 * a shrink factor) and the result is reported as a fallback.
 *
 * <ul>
 *   <li>{@link #at}: TAFBM at g over the evaluations (pair, g of the sweep) of one subset: {@code noHoles}
 *       (neither a nor b has a hole), {@code holesRegular} (a hole in a or b, regular result) and
 *       {@code holesFallback} (a hole in a or b, a hole-repair fallback), in g-major order.</li>
 *   <li>{@link #shellCheck}: the full all-pairs scan ({@link Validity#isSimpleCcwRing}) alone on the shells of the
 *       {@code noHoles} results (precomputed): what the shell check costs when the candidate pairs cannot be
 *       used.</li>
 *   <li>{@link #polygonCheck}: the full {@code Validity.isValidPolygon} (shell scan included, which TafbmPlan no
 *       longer runs) alone on the {@code holesRegular} results (precomputed).</li>
 * </ul>
 * Uses {@code org.tafbm.construction.Validity} to time it. Scores are ns per evaluation.
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 5, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(value = 1, jvmArgsAppend = {"-Xms1g", "-Xmx1g"})
public class BreakdownBenchmark {
    static final int PAIRS = 1000;
    static final List<String> SUBSETS = List.of("noHoles", "holesRegular", "holesFallback");

    /** The evaluations of one subset: plan i at g[i]. */
    record Items(MorphPlan[] plans, double[] g) {
        int size() {
            return g.length;
        }
    }

    static boolean hasHoles(NlsPairs.Pair p) {
        return p.detailed().getNumInteriorRing() > 0 || p.generalized().getNumInteriorRing() > 0;
    }

    /** The evaluations of the 1,000-pair set over the sweep that belong to the subset, g-major. */
    static Items items(String subset) {
        if (!SUBSETS.contains(subset)) {
            throw new IllegalArgumentException("subset must be one of " + SUBSETS + ", not " + subset);
        }
        boolean holes = !subset.equals("noHoles");
        List<MorphPlan> plans = new ArrayList<>();
        for (NlsPairs.Pair p : NlsPairs.tiled(PAIRS)) {
            if (hasHoles(p) == holes) {
                plans.add(new TafbmMorpher().plan(p.detailed(), p.generalized()));
            }
        }
        List<MorphPlan> outPlans = new ArrayList<>();
        List<Double> outG = new ArrayList<>();
        for (double g : MorphBenchmark.SWEEP) {
            for (MorphPlan p : plans) {
                boolean fallback = p.evaluate(g).isFallback();
                if (!holes || fallback == subset.equals("holesFallback")) {
                    outPlans.add(p);
                    outG.add(g);
                }
            }
        }
        double[] g = new double[outG.size()];
        for (int i = 0; i < g.length; i++) {
            g[i] = outG.get(i);
        }
        return new Items(outPlans.toArray(new MorphPlan[0]), g);
    }

    /** The evaluations of one subset. */
    @State(Scope.Thread)
    public static class Subset extends MorphBenchmark.Cursor {
        @Param({"noHoles", "holesRegular", "holesFallback"})
        public String subset;

        Items items;

        @Setup(Level.Trial)
        public void setUp() {
            items = items(subset);
            if (items.size() == 0) {
                throw new IllegalStateException("subset " + subset + " is empty on this data");
            }
        }
    }

    /** Shell rings of the noHoles results. */
    @State(Scope.Thread)
    public static class Shells extends MorphBenchmark.Cursor {
        Coordinate[][] rings;

        @Setup(Level.Trial)
        public void setUp() {
            Items it = items("noHoles");
            rings = new Coordinate[it.size()][];
            for (int i = 0; i < rings.length; i++) {
                rings[i] = it.plans()[i].at(it.g()[i]).getExteriorRing().getCoordinates();
            }
        }
    }

    /** Shells and holes of the holesRegular results. */
    @State(Scope.Thread)
    public static class Holed extends MorphBenchmark.Cursor {
        Coordinate[][] shells;
        Coordinate[][][] holes;
        GeometryFactory factory;

        @Setup(Level.Trial)
        public void setUp() {
            Items it = items("holesRegular");
            shells = new Coordinate[it.size()][];
            holes = new Coordinate[it.size()][][];
            for (int i = 0; i < shells.length; i++) {
                Polygon r = it.plans()[i].at(it.g()[i]);
                factory = r.getFactory();
                shells[i] = r.getExteriorRing().getCoordinates();
                holes[i] = new Coordinate[r.getNumInteriorRing()][];
                for (int k = 0; k < holes[i].length; k++) {
                    holes[i][k] = r.getInteriorRingN(k).getCoordinates();
                }
            }
        }
    }

    /** TAFBM at g over one subset. Score: ns per evaluation. */
    @Benchmark
    public Polygon at(Subset s) {
        int i = s.nextItem(s.items.size());
        return s.items.plans()[i].at(s.items.g()[i]);
    }

    /** The full all-pairs ring scan alone. Score: ns per evaluation. */
    @Benchmark
    public boolean shellCheck(Shells s) {
        return Validity.isSimpleCcwRing(s.rings[s.nextItem(s.rings.length)]);
    }

    /** The polygon scan alone on a regular result with holes. Score: ns per evaluation. */
    @Benchmark
    public boolean polygonCheck(Holed s) {
        int i = s.nextItem(s.shells.length);
        return Validity.isValidPolygon(s.shells[i], s.holes[i], s.factory);
    }
}
