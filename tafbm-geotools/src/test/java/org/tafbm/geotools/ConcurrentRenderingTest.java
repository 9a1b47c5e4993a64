package org.tafbm.geotools;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.logging.Logger;
import org.geotools.api.data.SimpleFeatureSource;
import org.geotools.api.feature.simple.SimpleFeature;
import org.geotools.api.filter.expression.Expression;
import org.geotools.data.memory.MemoryDataStore;
import org.geotools.data.simple.SimpleFeatureCollection;
import org.geotools.data.simple.SimpleFeatureIterator;
import org.geotools.filter.function.EnvFunction;
import org.geotools.geometry.jts.ReferencedEnvelope;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.tafbm.geotools.internal.BoundedCache;
import org.tafbm.geotools.internal.FeatureMorpher;
import org.tafbm.geotools.internal.OnceLog;
import org.tafbm.geotools.internal.PlanKey;
import org.tafbm.morph.TafbmMorpher;
import org.tafbm.scale.ScaleMapping;

/**
 * GeoServer renders many maps at once with one process instance and one parsed style: results must not depend
 * on what other threads render, and the shared plan cache must stay bounded and never serve a stale plan.
 */
class ConcurrentRenderingTest {
    private static final double[] SCALES = {12_000, 18_000, 25_000, 30_000, 37_000, 42_000, 46_000, 49_000};

    @AfterEach
    void clearEnv() {
        EnvFunction.clearLocalValues();
    }

    private static Map<String, Geometry> geometries(Map<String, SimpleFeature> features) {
        Map<String, Geometry> out = new LinkedHashMap<>();
        features.forEach((id, f) -> out.put(id, (Geometry) f.getDefaultGeometry()));
        return out;
    }

    @Test
    void eightThreadsAtDifferentScalesGetWhatOneThreadGets() throws Exception {
        SimpleFeatureSource source = NlsLayer.source(NlsLayer.store());
        ReferencedEnvelope view = NlsLayer.view(NlsLayer.extent(), source.getSchema().getCoordinateReferenceSystem());
        Expression tx = NlsLayer.transformation("/sld/tafbm-morph-sld10.sld"); // one parsed style for all threads

        MorphProcess.sharedPlans().clear();
        List<Map<String, Geometry>> expected = new ArrayList<>();
        for (double s : SCALES) {
            expected.add(geometries(NlsLayer.render(tx, source, view, s)));
        }

        MorphProcess.sharedPlans().clear(); // the threads race to fill it
        int total = ParallelRenders.eightThreads(expected, SCALES, 3,
                i -> geometries(NlsLayer.render(tx, source, view, SCALES[i])), 120);
        assertThat(total).isEqualTo(8 * 3 * NlsLayer.pairs().size());
        assertThat(MorphProcess.sharedPlans().size()).isLessThanOrEqualTo(MorphProcess.sharedPlans().capacity());
    }

    private static List<SimpleFeature> list(SimpleFeatureCollection c) {
        List<SimpleFeature> out = new ArrayList<>();
        try (SimpleFeatureIterator it = c.features()) {
            while (it.hasNext()) {
                out.add(it.next());
            }
        }
        return out;
    }

    @Test
    void aSmallCacheStaysBoundedUnderConcurrentUseAndResultsDoNotDependOnEviction() throws Exception {
        BoundedCache<PlanKey, FeatureMorpher.PlanEntry> cache = new BoundedCache<>(16);
        MorphProcess small = new MorphProcess(TafbmMorpher::new, cache,
                new OnceLog(Logger.getLogger("test.small"), 100));
        MemoryDataStore store = NlsLayer.store();
        SimpleFeatureCollection data = NlsLayer.source(store).getFeatures();
        ScaleMapping mapping = ScaleMapping.linear(10_000, 50_000);
        ExecutorService pool = Executors.newFixedThreadPool(8);
        try {
            List<Future<?>> jobs = new ArrayList<>();
            for (int t = 0; t < 8; t++) {
                double scale = SCALES[t];
                jobs.add(pool.submit(() -> {
                    double g = mapping.g(scale);
                    List<SimpleFeature> out = list(small.execute(data, "geom_50k", null, Double.toString(scale),
                            10_000.0, 50_000.0, null, null, null));
                    assertThat(out).hasSize(NlsLayer.pairs().size());
                    for (int i = 0; i < out.size(); i += 23) { // a sample; every pair is checked elsewhere
                        NlsLayer.Pair p = NlsLayer.pairs().get(i);
                        Geometry expected = new TafbmMorpher().plan(p.a(), p.b()).at(g);
                        assertThat(((Geometry) out.get(i).getDefaultGeometry()).equalsExact(expected)).isTrue();
                    }
                    assertThat(cache.size()).isLessThanOrEqualTo(16);
                    return null;
                }));
            }
            for (Future<?> f : jobs) {
                f.get(120, TimeUnit.SECONDS);
            }
        } finally {
            pool.shutdownNow();
        }
        assertThat(cache.size()).isBetween(1, 16);
    }

    @Test
    void anEditedBuildingWithTheSameIdIsPlannedAfresh() throws Exception {
        BoundedCache<PlanKey, FeatureMorpher.PlanEntry> cache = new BoundedCache<>(100);
        MorphProcess process = new MorphProcess(TafbmMorpher::new, cache,
                new OnceLog(Logger.getLogger("test.edit"), 100));
        NlsLayer.Pair p = NlsLayer.pairs().get(7);
        // the same feature id, the detailed footprint edited: turned by 3 degrees about its centroid
        Polygon edited = (Polygon) AffineTransformation.rotationInstance(Math.toRadians(3),
                p.a().getCentroid().getX(), p.a().getCentroid().getY()).transform(p.a());
        var type = NlsLayer.type(NlsLayer.epsg("EPSG:3067", false), Polygon.class, true);
        MemoryDataStore before = new MemoryDataStore(type);
        before.addFeature(NlsLayer.feature(type, p.fid(), p.a(), p.b(), p.id(), p.iou()));
        MemoryDataStore after = new MemoryDataStore(type);
        after.addFeature(NlsLayer.feature(type, p.fid(), edited, p.b(), p.id(), p.iou()));

        Geometry first = (Geometry) list(process.execute(before.getFeatureSource(NlsLayer.TYPE).getFeatures(),
                "geom_50k", null, "30000", 10_000.0, 50_000.0, null, null, null)).get(0).getDefaultGeometry();
        Geometry second = (Geometry) list(process.execute(after.getFeatureSource(NlsLayer.TYPE).getFeatures(),
                "geom_50k", null, "30000", 10_000.0, 50_000.0, null, null, null)).get(0).getDefaultGeometry();

        assertThat(first.equalsExact(new TafbmMorpher().plan(p.a(), p.b()).at(0.5))).isTrue();
        assertThat(second.equalsExact(new TafbmMorpher().plan(edited, p.b()).at(0.5))).isTrue();
        assertThat(second.equalsExact(first)).isFalse();
        assertThat(cache.size()).isEqualTo(2);

        // and the same pair under another id shares the plan
        MemoryDataStore copy = new MemoryDataStore(type);
        copy.addFeature(NlsLayer.feature(type, "buildings.other", p.a(), p.b(), p.id(), p.iou()));
        list(process.execute(copy.getFeatureSource(NlsLayer.TYPE).getFeatures(), "geom_50k", null, "30000",
                10_000.0, 50_000.0, null, null, null));
        assertThat(cache.size()).isEqualTo(2);
        // other options: another plan
        list(process.execute(copy.getFeatureSource(NlsLayer.TYPE).getFeatures(), "geom_50k", null, "30000",
                10_000.0, 50_000.0, null, 10.0, null));
        assertThat(cache.size()).isEqualTo(3);
    }

    @Test
    void aHashCollisionNeverDrawsAnotherBuilding() throws Exception {
        BoundedCache<PlanKey, FeatureMorpher.PlanEntry> cache = new BoundedCache<>(100);
        MorphProcess process = new MorphProcess(TafbmMorpher::new, cache,
                new OnceLog(Logger.getLogger("test.collision"), 100));
        NlsLayer.Pair p = NlsLayer.pairs().get(7);
        // a second building whose footprint has the same key hash: vertex 1's x changed in mantissa bits 0 and 32
        // (Double.hashCode xors the two words), 2^32 ulps away
        Coordinate[] c = p.a().getCoordinates();
        c[1] = new Coordinate(Double.longBitsToDouble(Double.doubleToLongBits(c[1].x) ^ (1L << 32 | 1L)), c[1].y);
        Polygon twin = p.a().getFactory().createPolygon(c);
        assertThat(twin.isValid()).isTrue();
        assertThat(twin.equalsExact(p.a())).isFalse();
        assertThat(new PlanKey(twin, p.b(), "ctx").hashCode()).isEqualTo(new PlanKey(p.a(), p.b(), "ctx").hashCode());
        var type = NlsLayer.type(NlsLayer.epsg("EPSG:3067", false), Polygon.class, true);
        MemoryDataStore store = new MemoryDataStore(type);
        store.addFeature(NlsLayer.feature(type, "buildings.first", p.a(), p.b(), p.id(), p.iou()));
        store.addFeature(NlsLayer.feature(type, "buildings.twin", twin, p.b(), p.id(), p.iou()));

        for (int request = 0; request < 2; request++) { // the second request is served from the cache
            List<SimpleFeature> out = list(process.execute(store.getFeatureSource(NlsLayer.TYPE).getFeatures(),
                    "geom_50k", null, "30000", 10_000.0, 50_000.0, null, null, null));
            Geometry first = (Geometry) out.get(0).getDefaultGeometry();
            Geometry second = (Geometry) out.get(1).getDefaultGeometry();
            assertThat(first.equalsExact(new TafbmMorpher().plan(p.a(), p.b()).at(0.5))).isTrue();
            assertThat(second.equalsExact(new TafbmMorpher().plan(twin, p.b()).at(0.5))).isTrue();
            assertThat(second.equalsExact(first)).isFalse();
            assertThat(cache.size()).isEqualTo(2);
        }
    }
}
