package org.tafbm.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.valid.IsValidOp;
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
import org.tafbm.internal.Validity;
import org.tafbm.morph.MorphPlan;
import org.tafbm.morph.TafbmMorpher;

/**
 * Diagnostic, not a target: where {@link MorphBenchmark#at}'s time goes on the 1,000-pair set, split by what
 * TafbmPlan.evaluate does (read in its source): every regular result's shell is checked with the internal
 * O(n²) ring scan ({@link Validity#isSimpleCcwRing}, used for rings of up to 256 vertices, so for every NLS
 * pair), and a result with holes is checked again as a whole with JTS {@link IsValidOp}.
 *
 * <ul>
 *   <li>{@link #at}: TAFBM at g over the pairs without holes ({@code noHoles}) or with a hole in a or b
 *       ({@code holes}).</li>
 *   <li>{@link #shellCheck}: the ring scan alone, on the shells of the morphs of the {@code noHoles} pairs
 *       over the sweep (precomputed).</li>
 *   <li>{@link #polygonCheck}: IsValidOp alone on the morphs of the {@code holes} pairs over the sweep
 *       (precomputed).</li>
 * </ul>
 * Uses {@code org.tafbm.internal.Validity}, which is not API, only to time it. Scores are ns per footprint.
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 5, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(value = 1, jvmArgsAppend = {"-Xms1g", "-Xmx1g"})
public class BreakdownBenchmark {
    static final int PAIRS = 1000;

    static boolean hasHoles(NlsPairs.Pair p) {
        return p.detailed().getNumInteriorRing() > 0 || p.generalized().getNumInteriorRing() > 0;
    }

    static List<MorphPlan> plans(boolean holes) {
        List<MorphPlan> out = new ArrayList<>();
        for (NlsPairs.Pair p : NlsPairs.tiled(PAIRS)) {
            if (hasHoles(p) == holes) {
                out.add(new TafbmMorpher().plan(p.detailed(), p.generalized()));
            }
        }
        return out;
    }

    /** Prepared plans of one subset. */
    @State(Scope.Thread)
    public static class Subset extends MorphBenchmark.Cursor {
        @Param({"noHoles", "holes"})
        public String subset;

        MorphPlan[] plans;

        @Setup(Level.Trial)
        public void setUp() {
            plans = plans(switch (subset) {
                case "noHoles" -> false;
                case "holes" -> true;
                default -> throw new IllegalArgumentException("subset must be noHoles or holes, not " + subset);
            }).toArray(new MorphPlan[0]);
        }
    }

    /** Shell rings of the regular morphs of the pairs without holes, at every g of the sweep. */
    @State(Scope.Thread)
    public static class Shells extends MorphBenchmark.Cursor {
        Coordinate[][] rings;

        @Setup(Level.Trial)
        public void setUp() {
            List<Coordinate[]> out = new ArrayList<>();
            for (MorphPlan p : plans(false)) {
                for (double g : MorphBenchmark.SWEEP) {
                    Polygon r = p.at(g);
                    out.add(r.getExteriorRing().getCoordinates());
                }
            }
            rings = out.toArray(new Coordinate[0][]);
        }
    }

    /** The morphs of the pairs with holes, at every g of the sweep. */
    @State(Scope.Thread)
    public static class Holed extends MorphBenchmark.Cursor {
        Polygon[] results;

        @Setup(Level.Trial)
        public void setUp() {
            List<Polygon> out = new ArrayList<>();
            for (MorphPlan p : plans(true)) {
                for (double g : MorphBenchmark.SWEEP) {
                    out.add(p.at(g));
                }
            }
            results = out.toArray(new Polygon[0]);
        }
    }

    /** TAFBM at g over one subset. Score: ns per footprint. */
    @Benchmark
    public Polygon at(Subset s) {
        return s.plans[s.nextItem(s.plans.length)].at(s.nextG());
    }

    /** The shell ring scan alone. Score: ns per footprint. */
    @Benchmark
    public boolean shellCheck(Shells s) {
        return Validity.isSimpleCcwRing(s.rings[s.nextItem(s.rings.length)]);
    }

    /** IsValidOp alone on a morph with holes. Score: ns per footprint. */
    @Benchmark
    public boolean polygonCheck(Holed s) {
        return IsValidOp.isValid(s.results[s.nextItem(s.results.length)]);
    }
}
