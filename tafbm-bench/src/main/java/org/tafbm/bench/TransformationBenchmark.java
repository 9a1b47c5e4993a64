package org.tafbm.bench;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.Arrays;
import java.util.Locale;
import java.util.concurrent.TimeUnit;
import org.geotools.api.feature.simple.SimpleFeatureType;
import org.geotools.api.referencing.FactoryException;
import org.geotools.data.memory.MemoryDataStore;
import org.geotools.data.simple.SimpleFeatureCollection;
import org.geotools.data.simple.SimpleFeatureIterator;
import org.geotools.feature.simple.SimpleFeatureBuilder;
import org.geotools.feature.simple.SimpleFeatureTypeBuilder;
import org.geotools.referencing.CRS;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;
import org.openjdk.jmh.annotations.AuxCounters;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import org.tafbm.bench.internal.MapCanvas;
import org.tafbm.bench.internal.NlsMap;
import org.tafbm.bench.internal.NlsMapView;
import org.tafbm.bench.internal.NlsPairs;
import org.tafbm.geotools.MorphProcess;
import org.tafbm.map.MapMatcher;

/**
 * The GeoTools process {@code tafbm:Morph} ({@link MorphProcess#execute}) over a layer of {@value #FEATURES}
 * NLS pairs (the first {@value #FEATURES} of {@link NlsPairs#tiled}), as the renderer uses it: one
 * {@code execute} per map request at the request's scale denominator, then one pass over the returned collection
 * reading every feature's default geometry. Scores are per feature.
 *
 * <ul>
 *   <li>{@link #plainIteration}: the same pass over the input collection itself, no process: what drawing the
 *       layer unmorphed costs before any rendering.</li>
 *   <li>{@link #morphWarm}: the process with every plan already in its (shared, bounded) plan cache, as on a
 *       map that is panned and zoomed over the same buildings.</li>
 *   <li>{@link #morphCold}: the process where no plan is in the cache: the benchmark cycles through
 *       {@value #COLD_SETS} layers of different buildings ({@value #COLD_SETS} × {@value #FEATURES} pairs, more than
 *       the {@value MorphProcess#DEFAULT_CACHE_SIZE}-plan cache holds, and the cache drops a plan not used
 *       since its clock hand last passed it, about a cache's worth of insertions earlier), so every feature of a
 *       pass was evicted long before it comes round again. Each feature costs a plan, a cache insertion and an
 *       evaluation: the first view of an area.</li>
 * </ul>
 *
 * <p>Context, not issue 13's contract (whose verdict is {@link #morphWarm} against {@link #plainIteration}): a map
 * request draws every feature, whose vertices {@link #plainIteration} never reads. Two benchmarks draw the same
 * layer as a WMS GetMap draws a polygon symbolizer ({@link MapCanvas}: a new transparent {@code TYPE_4BYTE_ABGR}
 * image per request covering the layer's extent at the request's scale with OGC's 0.28 mm pixel, each geometry
 * thinned by 0.8 px as StreamingRenderer thins it, converted by JTS's {@code ShapeWriter}, filled and outlined
 * with antialiasing on). One invocation is a whole sweep, one request at each of its {@value #SWEEP_REQUESTS}
 * scales, so that both do the same mix of scales in every invocation (a request's cost grows with its image and
 * its footprints' pixel area, 16-fold over the sweep):
 *
 * <ul>
 *   <li>{@link #plainDraw}: the input layer drawn at each scale (its default geometry, the detailed footprint):
 *       the unmorphed layer's draw.</li>
 *   <li>{@link #morphWarmDraw}: {@link #morphWarm}'s request (plans cached) at each scale, each output geometry
 *       drawn: the morphed layer's draw. The difference to {@link #plainDraw} is what the morph adds to a request
 *       that draws: the morph, plus drawing its output instead of the detailed footprint (about as many vertices,
 *       a pixel area between a's and b's).</li>
 * </ul>
 *
 * The image is made per request because a request makes one (GeoServer allocates and clears a new image per
 * GetMap); it is the same for both, a fixed cost per request that dilutes the ratio but not the difference, and
 * most of the bytes the two allocate per feature. The layer's extent (detailed and generalized footprints) is
 * 8,833 × 2,603 m, so the image is 2,631 × 777 px (2.0 Mpx, about a 1920 × 1080 screen's pixels) at 1:12,000
 * and 660 × 196 px at 1:48,000, the ends of the sweep (1 px margin each side): it covers the whole layer and no
 * feature is clipped (TransformationDrawTest, at every scale of the sweep). An approximation of a real
 * renderer's work, not GeoServer's own: no labels, no reprojection, no style evaluation, no PNG encoding, not
 * GeoTools' {@code StreamingRenderer} (not in the geotools-wrapper bundle the project builds against).
 *
 * <p>The layer is a GeoTools {@link MemoryDataStore} feature collection in EPSG:3067 with the detailed footprint
 * {@code geom} as default geometry, the generalized one {@code geom_50k} and an id attribute, the way a database
 * view joining the two tables presents them. The scale denominator cycles per request through the g sweep of
 * {@link MorphBenchmark} between T_a = 10,000 and T_b = 50,000 (linear mapping).
 *
 * <p>The whole map, in the process's whole-map mode ({@code generalizedId}), over the bundled NLS map as the FULL
 * JOIN view of docs/geoserver.md ({@link NlsMapView}: one row per relation member, 2,328 detailed buildings and
 * the 1:50k layer), at the same scales:
 *
 * <ul>
 *   <li>{@link #mapPlainIteration}: one pass over the view's rows, no process.</li>
 *   <li>{@link #mapMorphWarm}: the process with every map feature's plan in its cache (the set-up requests the
 *       whole sweep once), and one pass over its output: one feature per drawn map feature.</li>
 * </ul>
 *
 * Their primary score is per request (the whole layer); the {@link MapCounts} counters give JMH's time per row
 * of the view ({@code rows}) and per drawn map feature ({@code drawn}), which varies with g as deleted buildings
 * leave: the secondary scores are the request time over the rows, or the drawn features, of the iteration.
 *
 * <p>The process is called directly, not through the GeoTools process registry or an SLD: those add a fixed cost
 * per request (reflection, parameter conversion), not per feature.
 */
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 8, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(value = 1, jvmArgsAppend = {"-Xms2g", "-Xmx2g"})
public class TransformationBenchmark {
    /** Features per layer (per map request). */
    public static final int FEATURES = 1000;
    /** Layers of distinct buildings that {@link #morphCold} cycles through. */
    public static final int COLD_SETS = 30;
    static final double DETAILED_SCALE = 10_000;
    static final double GENERALIZED_SCALE = 50_000;
    static final String TYPE = "buildings";
    static final String A = "geom";
    static final String B = "geom_50k";

    /** The scale denominators of the g sweep, as the SLD's env function would pass them (text). */
    static final String[] SCALES = scales();
    /** Requests in one invocation of the drawing pair: one per scale of the sweep. */
    static final int SWEEP_REQUESTS = 19;

    private static String[] scales() {
        if (MorphBenchmark.SWEEP.length != SWEEP_REQUESTS) { // an annotation needs the count as a constant
            throw new IllegalStateException("the sweep has " + MorphBenchmark.SWEEP.length + " scales, not "
                    + SWEEP_REQUESTS);
        }
        String[] s = new String[MorphBenchmark.SWEEP.length];
        for (int i = 0; i < s.length; i++) {
            // linear mapping (eq. 14): g = (T_b - T) / (T_b - T_a)
            double t = GENERALIZED_SCALE - MorphBenchmark.SWEEP[i] * (GENERALIZED_SCALE - DETAILED_SCALE);
            s[i] = String.format(Locale.ROOT, "%.1f", t);
        }
        return s;
    }

    /** Layers and a cursor over them and over the scales. */
    abstract static class Layers {
        final MorphProcess process = new MorphProcess(); // GeoServer keeps one instance for all requests
        SimpleFeatureCollection[] layers;
        /** The map extent of the first layer: every detailed and generalized footprint (a request's BBOX). */
        Envelope extent;
        private int layer;
        private int scale;

        final void build(int sets) {
            NlsPairs.Pair[] pairs = NlsPairs.tiled(sets * FEATURES);
            extent = NlsPairs.envelope(Arrays.asList(pairs).subList(0, FEATURES));
            SimpleFeatureType type = type();
            layers = new SimpleFeatureCollection[sets];
            for (int s = 0; s < sets; s++) {
                MemoryDataStore store = new MemoryDataStore(type);
                SimpleFeatureBuilder fb = new SimpleFeatureBuilder(type);
                for (int i = s * FEATURES; i < (s + 1) * FEATURES; i++) {
                    fb.set(A, pairs[i].detailed());
                    fb.set(B, pairs[i].generalized());
                    fb.set("nls_id", pairs[i].id());
                    store.addFeature(fb.buildFeature(TYPE + "." + i));
                }
                try {
                    layers[s] = store.getFeatureSource(TYPE).getFeatures();
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            }
        }

        final SimpleFeatureCollection nextLayer() {
            int l = layer;
            layer = l + 1 == layers.length ? 0 : l + 1;
            return layers[l];
        }

        final String nextScale() {
            int s = scale;
            scale = s + 1 == SCALES.length ? 0 : s + 1;
            return SCALES[s];
        }

        final SimpleFeatureCollection morph(SimpleFeatureCollection data, String scaleDenominator) {
            // the public execute with every whole-map parameter null: the pair layer
            return process.execute(data, B, null, scaleDenominator, DETAILED_SCALE, GENERALIZED_SCALE, "linear",
                    null, null, null, null, null, null, null, null);
        }
    }

    /**
     * One layer, its plans in the cache: input of {@link #plainIteration}, {@link #morphWarm} and the drawing pair
     * {@link #plainDraw}, {@link #morphWarmDraw}.
     */
    @State(Scope.Thread)
    public static class Layer extends Layers {
        @Setup(Level.Trial)
        public void setUp() {
            build(1);
            // fill the cache: one request plans every feature
            long points = drain(morph(layers[0], SCALES[0]));
            if (points == 0) {
                throw new IllegalStateException("the warm-up request returned no geometry");
            }
        }
    }

    /** {@value #COLD_SETS} layers of distinct buildings, none planned yet: input of {@link #morphCold}. */
    @State(Scope.Thread)
    public static class ColdLayers extends Layers {
        @Setup(Level.Trial)
        public void setUp() {
            build(COLD_SETS);
        }
    }

    /** The bundled whole map as the FULL JOIN view, its map plans in the process's cache. */
    @State(Scope.Thread)
    public static class MapLayer {
        final MorphProcess process = new MorphProcess();
        SimpleFeatureCollection view;
        int rows;
        private int scale;

        @Setup(Level.Trial)
        public void setUp() {
            view = NlsMapView.rows(NlsMap.detailed(), NlsMap.generalized(),
                    MapMatcher.byOverlap(NlsMap.detailed(), NlsMap.generalized()));
            rows = view.size();
            for (String t : SCALES) { // fill the cache at every scale of the sweep
                if (drain(morph(t)) == 0) {
                    throw new IllegalStateException("the whole-map request at 1:" + t + " drew nothing");
                }
            }
        }

        final String nextScale() {
            int s = scale;
            scale = s + 1 == SCALES.length ? 0 : s + 1;
            return SCALES[s];
        }

        final SimpleFeatureCollection morph(String scaleDenominator) {
            return process.execute(view, NlsMapView.B, null, scaleDenominator, DETAILED_SCALE, GENERALIZED_SCALE,
                    "linear", null, null, NlsMapView.ID, null, null, null, null, null);
        }
    }

    /**
     * JMH auxiliary counters (operations): the rows read and the map features drawn in an iteration, so that JMH
     * reports the time per row and per drawn feature beside the time per request.
     */
    @State(Scope.Thread)
    @AuxCounters(AuxCounters.Type.OPERATIONS)
    public static class MapCounts {
        /** Rows of the view read (input features). */
        public long rows;
        /** Features drawn (output features). */
        public long drawn;

        @Setup(Level.Iteration)
        public void reset() {
            rows = 0;
            drawn = 0;
        }
    }

    /** One pass over the whole map's view, reading each default geometry. Score: ns per request. */
    @Benchmark
    public long mapPlainIteration(MapLayer s, MapCounts n) {
        n.rows += s.rows;
        n.drawn += s.rows;
        return drain(s.view);
    }

    /** tafbm:Morph in whole-map mode at the next scale, all plans cached, one pass over the output. */
    @Benchmark
    public long mapMorphWarm(MapLayer s, MapCounts n) {
        SimpleFeatureCollection out = s.morph(s.nextScale());
        long points = 0;
        long drawn = 0;
        try (SimpleFeatureIterator it = out.features()) {
            while (it.hasNext()) {
                Geometry g = (Geometry) it.next().getDefaultGeometry();
                points += g == null ? 0 : g.getNumPoints();
                drawn++;
            }
        }
        n.rows += s.rows;
        n.drawn += drawn;
        return points;
    }

    /** One pass over the input layer, reading each default geometry. Score: ns per feature. */
    @Benchmark
    @OperationsPerInvocation(FEATURES)
    public long plainIteration(Layer s) {
        return drain(s.nextLayer());
    }

    /** tafbm:Morph at the next scale, all plans cached, and one pass over its output. Score: ns per feature. */
    @Benchmark
    @OperationsPerInvocation(FEATURES)
    public long morphWarm(Layer s) {
        return drain(s.morph(s.nextLayer(), s.nextScale()));
    }

    /**
     * Context: the input layer drawn at every scale of the sweep, one request (a new image) per scale, every
     * default geometry filled and outlined. Score: ns per feature drawn.
     */
    @Benchmark
    @OperationsPerInvocation(SWEEP_REQUESTS * FEATURES)
    public long plainDraw(Layer s) {
        long sum = 0;
        for (String scale : SCALES) {
            sum += draw(s.layers[0], s.extent, scale);
        }
        return sum;
    }

    /**
     * Context: tafbm:Morph at every scale of the sweep, all plans cached, each request's output drawn as
     * {@link #plainDraw} draws the input. Score: ns per feature drawn.
     */
    @Benchmark
    @OperationsPerInvocation(SWEEP_REQUESTS * FEATURES)
    public long morphWarmDraw(Layer s) {
        long sum = 0;
        for (String scale : SCALES) {
            sum += draw(s.morph(s.layers[0], scale), s.extent, scale);
        }
        return sum;
    }

    /** tafbm:Morph at the next scale over a layer none of whose plans is cached. Score: ns per feature. */
    @Benchmark
    @OperationsPerInvocation(FEATURES)
    public long morphCold(ColdLayers s) {
        return drain(s.morph(s.nextLayer(), s.nextScale()));
    }

    /** Reads every feature's default geometry; the total vertex count is the result, so nothing is dead code. */
    static long drain(SimpleFeatureCollection c) {
        long points = 0;
        try (SimpleFeatureIterator it = c.features()) {
            while (it.hasNext()) {
                Geometry g = (Geometry) it.next().getDefaultGeometry();
                points += g == null ? 0 : g.getNumPoints();
            }
        }
        return points;
    }

    /**
     * Draws every feature's default geometry into a new request canvas over {@code extent} at 1:{@code scale};
     * the canvas's checksum (vertices drawn, a pixel's value) is the result.
     */
    static long draw(SimpleFeatureCollection c, Envelope extent, String scale) {
        MapCanvas canvas = MapCanvas.open(extent, Double.parseDouble(scale));
        try (SimpleFeatureIterator it = c.features()) {
            while (it.hasNext()) {
                canvas.draw((Geometry) it.next().getDefaultGeometry());
            }
        } finally {
            canvas.dispose();
        }
        return canvas.checksum();
    }

    private static SimpleFeatureType type() {
        SimpleFeatureTypeBuilder tb = new SimpleFeatureTypeBuilder();
        tb.setName(TYPE);
        try {
            tb.setCRS(CRS.decode("EPSG:3067"));
        } catch (FactoryException e) {
            throw new IllegalStateException("EPSG:3067 is not available: " + e.getMessage(), e);
        }
        tb.add(A, Polygon.class);
        tb.add(B, Polygon.class);
        tb.add("nls_id", String.class);
        tb.setDefaultGeometry(A);
        return tb.buildFeatureType();
    }
}
