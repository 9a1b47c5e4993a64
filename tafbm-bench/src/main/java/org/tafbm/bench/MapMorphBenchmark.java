package org.tafbm.bench;

import java.util.List;
import java.util.Optional;
import java.util.stream.Collectors;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.tafbm.bench.internal.NlsMap;
import org.tafbm.map.FeaturePlan;
import org.tafbm.map.MapFeature;
import org.tafbm.map.MapMatcher;
import org.tafbm.map.MapMatching;
import org.tafbm.map.MapMorpher;
import org.tafbm.map.MapPlan;
import org.tafbm.map.MorphedFeature;
import org.tafbm.map.Relation;

/**
 * The whole-map morph on the bundled NLS Helsinki map (2,328 detailed buildings, the 1:50,000 layer), in the
 * same run as {@link MorphBenchmark}:
 *
 * <ul>
 *   <li>{@link #plan}: {@code MapMorpher.plan} of the whole map from its relations (matching excluded: it is a
 *       one-off join a map server does when it loads the layers), reported per detailed building (× 1,000 for
 *       the cost per 1,000 buildings).</li>
 *   <li>{@link #match}: {@code MapMatcher.byOverlap} of the two layers, per detailed building.</li>
 *   <li>{@link #at}: one map feature's plan evaluated at g, cycling through the map's 2,219 features and the
 *       g sweep of {@link MorphBenchmark} (0.05 … 0.95): the cost per map feature drawn or skipped, to set against
 *       {@code MorphBenchmark.at}.</li>
 *   <li>{@link #atKind}: the same, over the features of one relation kind only (its code: 1:1, n:1, 1:0,
 *       collapse, 0:1), for the split of {@link #at}'s time: kind's score × its share of the features.</li>
 * </ul>
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 5, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(value = 1, jvmArgsAppend = {"-Xms3g", "-Xmx3g"})
public class MapMorphBenchmark {
    /** Detailed buildings of the bundled map. */
    static final int BUILDINGS = 2328;

    /** The two layers and their relations. */
    @State(Scope.Benchmark)
    public static class Layers {
        List<MapFeature> detailed;
        List<MapFeature> generalized;
        MapMatching matching;
        MapPlan plan;

        @Setup
        public void load() {
            detailed = NlsMap.detailed();
            generalized = NlsMap.generalized();
            if (detailed.size() != BUILDINGS) {
                throw new IllegalStateException("the bundled map has " + detailed.size() + " buildings");
            }
            matching = MapMatcher.byOverlap(detailed, generalized);
            plan = new MapMorpher().plan(detailed, generalized, matching);
        }
    }

    /** The map's feature plans of one relation kind. */
    @State(Scope.Benchmark)
    public static class Kind {
        @Param({"1:1", "n:1", "1:0", "collapse", "0:1"})
        public String relation;

        List<FeaturePlan> features;

        @Setup
        public void load() {
            Relation kind = Relation.ofCode(relation);
            List<MapFeature> detailed = NlsMap.detailed();
            List<MapFeature> generalized = NlsMap.generalized();
            MapPlan plan = new MapMorpher().plan(detailed, generalized, MapMatcher.byOverlap(detailed, generalized));
            features = plan.features().stream().filter(f -> f.relation().relation() == kind)
                    .collect(Collectors.toList());
        }
    }

    /** A cursor over the map's features and the g sweep (the benchmarks are single threaded). */
    @State(Scope.Thread)
    public static class Cursor extends MorphBenchmark.Cursor {
    }

    @Benchmark
    @OperationsPerInvocation(BUILDINGS)
    public MapPlan plan(Layers layers) {
        return new MapMorpher().plan(layers.detailed, layers.generalized, layers.matching);
    }

    @Benchmark
    @OperationsPerInvocation(BUILDINGS)
    public MapMatching match(Layers layers) {
        return MapMatcher.byOverlap(layers.detailed, layers.generalized);
    }

    @Benchmark
    @OutputTimeUnit(TimeUnit.NANOSECONDS)
    public Optional<MorphedFeature> at(Layers layers, Cursor cursor) {
        List<FeaturePlan> features = layers.plan.features();
        return features.get(cursor.nextItem(features.size())).evaluate(cursor.nextG());
    }

    @Benchmark
    @OutputTimeUnit(TimeUnit.NANOSECONDS)
    public Optional<MorphedFeature> atKind(Kind kind, Cursor cursor) {
        List<FeaturePlan> features = kind.features;
        return features.get(cursor.nextItem(features.size())).evaluate(cursor.nextG());
    }
}
