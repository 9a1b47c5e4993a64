package org.tafbm.geotools;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.geotools.api.data.SimpleFeatureSource;
import org.geotools.api.feature.simple.SimpleFeature;
import org.geotools.api.filter.expression.Expression;
import org.geotools.filter.function.EnvFunction;
import org.geotools.geometry.jts.ReferencedEnvelope;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Point;
import org.tafbm.map.MapFeature;
import org.tafbm.map.MapMorpher;
import org.tafbm.map.MapOptions;
import org.tafbm.map.MapPlan;
import org.tafbm.map.MapRelation;
import org.tafbm.map.MorphedFeature;
import org.tafbm.map.Relation;
import org.tafbm.scale.ScaleMapping;

/**
 * The whole bundled NLS map through tafbm:Morph's whole-map mode, on GeoTools 33.1's rendering path (the SLD
 * tafbm-morph-map-sld10.sld parsed as SLDParser parses a Transformation, then invertQuery, mixQueries,
 * getFeatures and evaluate as gt-render runs them; see {@link NlsLayer}): the layer is the FULL JOIN view of
 * docs/geoserver.md ({@link NlsMapLayer}). The output is the core's {@link MapPlan} at the same g, map feature
 * by map feature; tiles agree; threads do not change it. GeoTools' path, not a running GeoServer.
 */
class MapRenderingPathTest {
    private static final String SLD = "/sld/tafbm-morph-map-sld10.sld";
    private static final ScaleMapping LINEAR = ScaleMapping.linear(10_000, 50_000);
    private static SimpleFeatureSource source;
    private static ReferencedEnvelope view;
    private static Expression tx;
    private static MapPlan core;

    @BeforeAll
    static void layer() {
        source = NlsMapLayer.source(NlsMapLayer.store());
        view = NlsLayer.view(NlsMapLayer.extent(), source.getSchema().getCoordinateReferenceSystem());
        tx = NlsLayer.transformation(SLD);
        // the SLD's parameters are the core's defaults: minArea 0.16, markerSize 0.5, fadeWindow 0.25, TAFBM
        core = new MapMorpher(MapOptions.defaults()).plan(NlsMapLayer.detailed(), NlsMapLayer.generalized(),
                NlsMapLayer.matching());
    }

    @AfterEach
    void clearEnv() {
        EnvFunction.clearLocalValues();
    }

    private static Map<String, MorphedFeature> expected(double g) {
        Map<String, MorphedFeature> out = new LinkedHashMap<>();
        for (MorphedFeature m : core.evaluate(g)) {
            out.put(NlsMapLayer.fid(m.relation()), m);
        }
        return out;
    }

    private static Map<Relation, Integer> counts(Map<String, SimpleFeature> out) {
        Map<Relation, Integer> n = new EnumMap<>(Relation.class);
        out.values().forEach(f -> n.merge(Relation.ofCode((String) f.getAttribute("relation")), 1, Integer::sum));
        return n;
    }

    @ParameterizedTest(name = "1:{0}")
    @ValueSource(doubles = {5_000, 10_000, 18_000, 30_000, 42_000, 46_000, 50_000, 120_000})
    void outputIsTheCoreMapPlanAtTheSameG(double scale) {
        double g = LINEAR.g(scale);
        Map<String, SimpleFeature> out = NlsMapLayer.render(tx, source, view, scale);
        Map<String, MorphedFeature> expected = expected(g);

        // one feature per drawn map feature, vanished ones absent
        assertThat(out.keySet()).containsExactlyInAnyOrderElementsOf(expected.keySet());
        Map<Relation, Integer> coreCounts = new EnumMap<>(Relation.class);
        for (Map.Entry<String, MorphedFeature> e : expected.entrySet()) {
            SimpleFeature f = out.get(e.getKey());
            MapRelation r = e.getValue().relation();
            coreCounts.merge(r.relation(), 1, Integer::sum);
            assertThat(f.getAttribute("relation")).as(e.getKey()).isEqualTo(r.relation().code());
            Geometry actual = (Geometry) f.getDefaultGeometry();
            assertThat(actual.equalsExact(e.getValue().geometry()))
                    .as("%s (%s) at g=%s: %s vs core %s", e.getKey(), r.relation().code(), g, actual,
                            e.getValue().geometry()).isTrue();
            assertThat(actual.isValid()).as(e.getKey()).isTrue();
            String building = r.detailedIds().isEmpty() ? null : e.getKey().substring(NlsMapLayer.TYPE.length() + 1);
            assertThat(f.getAttribute("building_id")).isEqualTo(building);
        }
        assertThat(counts(out)).isEqualTo(coreCounts);
        if (g == 1) {
            // the detailed map: every building once (an n:1 group as the union of its 175 members in 66 blocks)
            assertThat(counts(out)).containsExactlyInAnyOrderEntriesOf(Map.of(Relation.ONE_TO_ONE, 558,
                    Relation.AGGREGATION, 66, Relation.COLLAPSE, 485, Relation.DELETION, 1110));
        }
        if (g == 0) {
            // the 1:50,000 map: 624 polygons (558 + 66 minus... every generalized polygon once) and 496 points
            assertThat(counts(out)).containsExactlyInAnyOrderEntriesOf(Map.of(Relation.ONE_TO_ONE, 558,
                    Relation.AGGREGATION, 66, Relation.COLLAPSE, 485, Relation.APPEARANCE, 11));
            Map<String, MapFeature> bs = new HashMap<>();
            NlsMapLayer.generalized().forEach(b -> bs.put(b.id(), b));
            int points = 0;
            for (MorphedFeature m : expected.values()) {
                Geometry actual = (Geometry) out.get(NlsMapLayer.fid(m.relation())).getDefaultGeometry();
                Geometry b = bs.get(m.relation().generalizedIds().get(0)).geometry();
                assertThat(actual.equalsExact(b)).as(m.relation().generalizedKey()).isTrue();
                points += actual instanceof Point ? 1 : 0;
            }
            assertThat(points).isEqualTo(496);
        }
        if (g > 0 && g < 1) {
            assertThat(counts(out).getOrDefault(Relation.DELETION, 0)).isLessThan(1110);
        }
    }

    @ParameterizedTest(name = "1:{0}")
    @ValueSource(doubles = {10_000, 30_000, 42_000})
    void tilesAgree(double scale) {
        Map<String, SimpleFeature> whole = NlsMapLayer.render(tx, source, view, scale);
        // 256-pixel tiles of a grid whose origin is not the data's, so that blocks are cut by tile edges
        double side = 256 * 0.00028 * scale;
        Envelope e = NlsMapLayer.extent();
        Map<String, Set<Integer>> tilesOf = new HashMap<>();
        Set<String> seen = new HashSet<>();
        int tile = 0;
        for (double x = e.getMinX() - side / 3; x < e.getMaxX(); x += side) {
            for (double y = e.getMinY() - side / 3; y < e.getMaxY(); y += side, tile++) {
                ReferencedEnvelope box = NlsLayer.view(new Envelope(x, x + side, y, y + side),
                        view.getCoordinateReferenceSystem());
                for (SimpleFeature f : NlsMapLayer.render(tx, source, box, scale).values()) {
                    SimpleFeature w = whole.get(f.getID());
                    assertThat(w).as(f.getID()).isNotNull();
                    assertThat(((Geometry) f.getDefaultGeometry()).equalsExact((Geometry) w.getDefaultGeometry()))
                            .as("%s in tile %d at 1:%s", f.getID(), tile, scale).isTrue();
                    seen.add(f.getID());
                    tilesOf.computeIfAbsent(f.getID(), k -> new HashSet<>()).add(tile);
                }
            }
        }
        assertThat(seen).containsExactlyInAnyOrderElementsOf(whole.keySet());
        // the test means something: groups drawn in several tiles, and groups with members outside a tile
        long groupsInSeveralTiles = whole.values().stream().filter(f -> "n:1".equals(f.getAttribute("relation")))
                .filter(f -> tilesOf.get(f.getID()).size() > 1).count();
        assertThat(groupsInSeveralTiles).isPositive();
    }

    @Test
    void eightThreadsGetWhatOneThreadGets() throws Exception {
        double[] scales = {12_000, 18_000, 25_000, 30_000, 37_000, 42_000, 46_000, 49_000};
        MorphProcess.sharedMapPlans().clear();
        List<Map<String, Geometry>> expected = new ArrayList<>();
        for (double s : scales) {
            expected.add(geometries(NlsMapLayer.render(tx, source, view, s)));
        }
        MorphProcess.sharedMapPlans().clear(); // the threads race to fill it
        int total = ParallelRenders.eightThreads(expected, scales, 2,
                i -> geometries(NlsMapLayer.render(tx, source, view, scales[i])), 300);
        assertThat(total).isPositive();
        assertThat(MorphProcess.sharedMapPlans().size()).isLessThanOrEqualTo(
                MorphProcess.sharedMapPlans().capacity());
    }

    private static Map<String, Geometry> geometries(Map<String, SimpleFeature> features) {
        Map<String, Geometry> out = new LinkedHashMap<>();
        features.forEach((id, f) -> out.put(id, (Geometry) f.getDefaultGeometry()));
        return out;
    }
}
