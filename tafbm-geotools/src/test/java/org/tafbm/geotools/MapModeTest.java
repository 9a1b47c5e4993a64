package org.tafbm.geotools;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.InputStream;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.logging.Logger;
import javax.xml.parsers.DocumentBuilderFactory;
import org.geotools.api.data.Query;
import org.geotools.api.feature.simple.SimpleFeature;
import org.geotools.api.feature.simple.SimpleFeatureType;
import org.geotools.data.memory.MemoryDataStore;
import org.geotools.data.simple.SimpleFeatureCollection;
import org.geotools.data.simple.SimpleFeatureIterator;
import org.geotools.feature.simple.SimpleFeatureBuilder;
import org.geotools.filter.function.EnvFunction;
import org.geotools.geometry.jts.ReferencedEnvelope;
import org.geotools.process.ProcessException;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.io.WKTReader;
import org.tafbm.geotools.internal.BoundedCache;
import org.tafbm.geotools.internal.MapPlanKey;
import org.tafbm.geotools.internal.OnceLog;
import org.tafbm.morph.TafbmMorpher;
import org.w3c.dom.Document;
import org.w3c.dom.Element;

/** The whole-map mode's contract on small, hand-made layers: tiles and groupMargin, the cache key, bad input. */
class MapModeTest {
    private static final WKTReader WKT = new WKTReader();

    @AfterEach
    void clearEnv() {
        EnvFunction.clearLocalValues();
    }

    private static Geometry wkt(String s) {
        try {
            return WKT.read(s);
        } catch (Exception e) {
            throw new IllegalStateException(e);
        }
    }

    private static MemoryDataStore store(Object[][] rows) {
        SimpleFeatureType type = NlsMapLayer.type(NlsLayer.epsg("EPSG:3067", false));
        MemoryDataStore store = new MemoryDataStore(type);
        SimpleFeatureBuilder fb = new SimpleFeatureBuilder(type);
        for (Object[] r : rows) {
            fb.set(NlsMapLayer.A, r[1] == null ? null : wkt((String) r[1]));
            fb.set(NlsMapLayer.B, r[2] == null ? null : wkt((String) r[2]));
            fb.set(NlsMapLayer.ID, r[3]);
            fb.set("main_angle", r.length > 4 ? r[4] : null);
            store.addFeature(fb.buildFeature("map." + r[0]));
        }
        return store;
    }

    private static Map<String, SimpleFeature> list(SimpleFeatureCollection c) {
        Map<String, SimpleFeature> out = new LinkedHashMap<>();
        try (SimpleFeatureIterator it = c.features()) {
            while (it.hasNext()) {
                SimpleFeature f = it.next();
                out.put(f.getID(), f);
            }
        }
        return out;
    }

    private static MorphProcess process() {
        return new MorphProcess(TafbmMorpher::new, new BoundedCache<>(100), new BoundedCache<>(100),
                new OnceLog(Logger.getLogger("test.map"), 100));
    }

    private static SimpleFeatureCollection run(MorphProcess p, MemoryDataStore store, Query q, double margin,
            String scale) throws Exception {
        Query inverted = p.invertQuery(NlsMapLayer.B, null, NlsMapLayer.ID, margin, q, null);
        return p.execute(store.getFeatureSource(NlsMapLayer.TYPE).getFeatures(inverted), NlsMapLayer.B, null,
                scale, 10_000.0, 50_000.0, null, null, null, NlsMapLayer.ID, null, null, null, null, margin);
    }

    /** A group whose second member lies 290 m beyond its block (linked by key, not overlap). */
    private static final Object[][] FAR_MEMBER = {
        {"near", "POLYGON ((0 0, 8 0, 8 8, 0 8, 0 0))", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))", "b1"},
        {"far", "POLYGON ((300 0, 310 0, 310 8, 300 8, 300 0))", "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))", "b1"},
    };

    @Test
    void aTileTouchingOneMemberDrawsTheWholeGroupOnlyWhenTheGroupMarginCoversIt() throws Exception {
        MemoryDataStore store = store(FAR_MEMBER);
        MorphProcess p = process();
        Query all = new Query(NlsMapLayer.TYPE);
        Geometry whole = (Geometry) list(run(p, store, all, 500, "30000")).get("map.far").getDefaultGeometry();
        // a view around the far member only: its b lies 290 m away
        ReferencedEnvelope box = new ReferencedEnvelope(295, 315, -5, 15, null);
        Query tileQuery = new Query(NlsMapLayer.TYPE, NlsLayer.FF.bbox(NlsLayer.FF.property(NlsMapLayer.A), box));
        Map<String, SimpleFeature> covered = list(run(p, store, tileQuery, 300, "30000"));
        assertThat(((Geometry) covered.get("map.far").getDefaultGeometry()).equalsExact(whole)).isTrue();
        assertThat(covered.get("map.far").getAttribute("relation")).isEqualTo("n:1");
        // groupMargin below the member's reach: the tile sees a 1:1 of the far member alone, not the group
        Map<String, SimpleFeature> short_ = list(run(p, store, tileQuery, 100, "30000"));
        assertThat(short_.get("map.far").getAttribute("relation")).isEqualTo("1:1");
        assertThat(((Geometry) short_.get("map.far").getDefaultGeometry()).equalsExact(whole)).isFalse();
    }

    @Test
    void theMapQueryFetchesAllPropertiesAndWidensTheBlockBoxByTheGroupMargin() {
        ReferencedEnvelope box = new ReferencedEnvelope(0, 1000, 0, 500, NlsLayer.epsg("EPSG:3067", false));
        Query target = new Query(NlsMapLayer.TYPE, NlsLayer.FF.bbox(NlsLayer.FF.property(NlsMapLayer.A), box),
                List.of(NlsLayer.FF.property(NlsMapLayer.A)));
        Query q = process().invertQuery(NlsMapLayer.B, null, NlsMapLayer.ID, null, target, null);
        assertThat(q.retrieveAllProperties()).isTrue();
        // E' = the box widened by 5 % of 1000 m = 50 m; the block box by 500 m more
        assertThat(q.getFilter().toString()).contains("geom_50k").contains("-550.0").contains("1550.0")
                .contains("-50.0").contains("1050.0");
        assertThat(target.getProperties()).hasSize(1); // the given query is not changed
    }

    @Test
    void cacheKeysCompareEveryCoordinate() {
        Geometry a = wkt("POLYGON ((0 0, 8 0, 8 8, 0 8, 0 0))");
        Geometry b = wkt("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))");
        Geometry a2 = wkt("POLYGON ((0 0, 8 0, 8 8.000000001, 0 8, 0 0))");
        MapPlanKey k = new MapPlanKey("1:1", List.of(a), b, Double.NaN, "ctx");
        assertThat(k).isEqualTo(new MapPlanKey("1:1", List.of(a.copy()), b.copy(), Double.NaN, "ctx"));
        assertThat(k).isEqualTo(k.detached()).hasSameHashCodeAs(k.detached());
        assertThat(k).isNotEqualTo(new MapPlanKey("1:1", List.of(a2), b, Double.NaN, "ctx"));
        assertThat(k).isNotEqualTo(new MapPlanKey("n:1", List.of(a), b, Double.NaN, "ctx"));
        assertThat(k).isNotEqualTo(new MapPlanKey("1:1", List.of(a), b, 10, "ctx"));
        assertThat(k).isNotEqualTo(new MapPlanKey("1:1", List.of(a), b, Double.NaN, "other options"));
        assertThat(k).isNotEqualTo(new MapPlanKey("1:1", List.of(a), null, Double.NaN, "ctx"));
        // the stored key is a copy: changing the caller's geometry afterwards cannot change it
        MapPlanKey stored = k.detached();
        a.getCoordinates()[2].y = 9;
        a.geometryChanged();
        assertThat(stored).isEqualTo(new MapPlanKey("1:1", List.of(wkt("POLYGON ((0 0, 8 0, 8 8, 0 8, 0 0))")), b,
                Double.NaN, "ctx"));
    }

    @Test
    void cacheKeysHashAFewVerticesAndCompareThemAll() {
        // 9 coordinates: the hash reads 0, 2, 4 and 6; vertex 1 moved by 1 nm is the same hash, another key
        Geometry a = wkt("POLYGON ((0 0, 4 0, 8 0, 8 4, 8 8, 4 8, 0 8, 0 4, 0 0))");
        Geometry moved = wkt("POLYGON ((0 0, 4.000000001 0, 8 0, 8 4, 8 8, 4 8, 0 8, 0 4, 0 0))");
        Geometry b = wkt("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))");
        MapPlanKey k = new MapPlanKey("1:1", List.of(a), b, Double.NaN, "ctx");
        MapPlanKey k2 = new MapPlanKey("1:1", List.of(moved), b, Double.NaN, "ctx");
        assertThat(k2).hasSameHashCodeAs(k).isNotEqualTo(k).isNotEqualTo(k.detached());
        BoundedCache<MapPlanKey, String> cache = new BoundedCache<>(16);
        cache.putIfAbsent(k.detached(), "plan of a");
        assertThat(cache.getIfPresent(k2)).isNull();
        assertThat(cache.getIfPresent(new MapPlanKey("1:1", List.of(a.copy()), b.copy(), Double.NaN, "ctx")))
                .isEqualTo("plan of a");
        // equalsExact takes -0.0 as 0.0: so must the hash, or an equal key would be missed
        Coordinate[] c = a.getCoordinates().clone();
        c[0] = new Coordinate(0, -0.0);
        c[8] = new Coordinate(0, -0.0);
        Geometry negativeZero = a.getFactory().createPolygon(c);
        assertThat(1 / negativeZero.getCoordinates()[0].y).isNegative();
        MapPlanKey k3 = new MapPlanKey("1:1", List.of(negativeZero), b, Double.NaN, "ctx");
        assertThat(k3).isEqualTo(k).hasSameHashCodeAs(k);
        // the structure counts: the same rings as one polygon with a hole, or as two parts
        Geometry holed = wkt("POLYGON ((0 0, 30 0, 30 30, 0 30, 0 0), (10 10, 10 20, 20 20, 20 10, 10 10))");
        Geometry parts = wkt("MULTIPOLYGON (((0 0, 30 0, 30 30, 0 30, 0 0)), ((10 10, 10 20, 20 20, 20 10, 10 10)))");
        assertThat(new MapPlanKey("1:1", List.of(holed), b, Double.NaN, "ctx"))
                .isNotEqualTo(new MapPlanKey("1:1", List.of(parts), b, Double.NaN, "ctx"));
    }

    @Test
    void badRowsAreReportedNotFatalAndBadParametersFail() throws Exception {
        MemoryDataStore store = store(new Object[][] {
            {"nothing", null, null, null},
            {"line", "POLYGON ((0 0, 8 0, 8 8, 0 8, 0 0))", "LINESTRING (0 0, 10 10)", "x"},
            {"point", "POLYGON ((100 0, 130 0, 130 20, 100 20, 100 0))", "POINT (115 10)", "p", 30.0},
        });
        MorphProcess p = process();
        Map<String, SimpleFeature> out = list(run(p, store, new Query(NlsMapLayer.TYPE), 500, "30000"));
        assertThat(out).doesNotContainKey("map.nothing");
        // a LineString b fits no relation: drawn unmorphed (a at g >= 1/2), reported
        assertThat(((Geometry) out.get("map.line").getDefaultGeometry()).equalsExact(
                wkt("POLYGON ((0 0, 8 0, 8 8, 0 8, 0 0))"))).isTrue();
        assertThat(out.get("map.point").getAttribute("relation")).isEqualTo("collapse");
        Map<String, SimpleFeature> small = list(run(p, store, new Query(NlsMapLayer.TYPE), 500, "50000"));
        assertThat(small.get("map.point").getDefaultGeometry()).isInstanceOf(Point.class);
        SimpleFeatureCollection data = store.getFeatureSource(NlsMapLayer.TYPE).getFeatures();
        assertThatThrownBy(() -> p.execute(data, NlsMapLayer.B, null, "30000", 10_000.0, 50_000.0, null, null, null,
                "no_such", null, null, null, null, null)).isInstanceOf(ProcessException.class)
                .hasMessageContaining("parameter generalizedId names the attribute 'no_such'");
        assertThatThrownBy(() -> p.execute(data, NlsMapLayer.B, null, "30000", 10_000.0, 50_000.0, null, null, null,
                NlsMapLayer.ID, null, -1.0, null, null, null)).isInstanceOf(ProcessException.class)
                .hasMessageContaining("parameter minArea");
        assertThatThrownBy(() -> p.execute(data, NlsMapLayer.B, null, "30000", 10_000.0, 50_000.0, null, null, null,
                NlsMapLayer.ID, null, null, null, 0.9, null)).isInstanceOf(ProcessException.class)
                .hasMessageContaining("parameter fadeWindow");
    }

    @Test
    void theMapSldDrawsPointsAsASquareTurnedByMainAngle() throws Exception {
        try (InputStream in = MapModeTest.class.getResourceAsStream("/sld/tafbm-morph-map-sld10.sld")) {
            DocumentBuilderFactory dbf = DocumentBuilderFactory.newInstance();
            dbf.setNamespaceAware(true);
            Document dom = dbf.newDocumentBuilder().parse(in);
            Element mark = (Element) dom.getElementsByTagNameNS("*", "WellKnownName").item(0);
            assertThat(mark.getTextContent().trim()).isEqualTo("square");
            Element rotation = (Element) dom.getElementsByTagNameNS("*", "Rotation").item(0);
            assertThat(rotation.getElementsByTagNameNS("*", "PropertyName").item(0).getTextContent().trim())
                    .isEqualTo("main_angle");
            double size = Double.parseDouble(dom.getElementsByTagNameNS("*", "Size").item(0).getTextContent());
            assertThat(size).isCloseTo(0.5 / 0.28, org.assertj.core.data.Offset.offset(0.01));
            assertThat(dom.getElementsByTagNameNS("*", "PolygonSymbolizer").getLength()).isEqualTo(1);
        }
        assertThat(NlsLayer.transformation("/sld/tafbm-morph-map-sld10.sld"))
                .isInstanceOf(org.geotools.filter.function.RenderingTransformation.class);
    }

    /** The true azimuth, degrees clockwise from north, of EPSG:3067's grid north at the point. */
    static double gridNorthAzimuth(Geometry at, org.geotools.api.referencing.operation.MathTransform toGeo)
            throws Exception {
        org.locationtech.jts.geom.Coordinate c = at.getCentroid().getCoordinate();
        double[] p = new double[4];
        toGeo.transform(new double[] {c.x, c.y, c.x, c.y + 10}, 0, p, 0, 2);
        org.tafbm.frame.LocalFrame f = org.tafbm.frame.LocalFrame.about(p[0], p[1]);
        return Math.toDegrees(Math.atan2(f.easting(p[2]), f.northing(p[3])));
    }

    /**
     * The bundled map reprojected to EPSG:4326 (longitude first): each map feature is morphed in its own local
     * metric frame; the ends are the input geometries exactly, and in between the shapes, brought back to
     * EPSG:3067, are those of the map morphed in EPSG:3067 to within centimetres (main_angle turned from grid
     * north to true north, 1.8° at Helsinki in TM35FIN).
     */
    @Test
    void geographicMapFeaturesAreMorphedInALocalMetricFrame() throws Exception {
        var lonLat = NlsLayer.epsg("EPSG:4326", true);
        var toGeo = org.geotools.referencing.CRS.findMathTransform(NlsLayer.epsg("EPSG:3067", false), lonLat, true);
        var toUtm = toGeo.inverse();
        SimpleFeatureType type = NlsMapLayer.type(lonLat);
        MemoryDataStore geo = new MemoryDataStore(type);
        Map<String, Geometry> inputA = new LinkedHashMap<>();
        SimpleFeatureBuilder fb = new SimpleFeatureBuilder(type);
        for (SimpleFeature r : NlsMapLayer.rows(NlsMapLayer.type(NlsLayer.epsg("EPSG:3067", false)))) {
            fb.init(r);
            for (String g : List.of(NlsMapLayer.A, NlsMapLayer.B)) {
                Geometry v = (Geometry) r.getAttribute(g);
                fb.set(g, v == null ? null : org.geotools.geometry.jts.JTS.transform(v, toGeo));
            }
            Geometry b = (Geometry) r.getAttribute(NlsMapLayer.B);
            if (r.getAttribute("main_angle") != null) {
                // main_angle is from grid north of EPSG:3067; on the ground north is true north
                fb.set("main_angle", (Double) r.getAttribute("main_angle") + gridNorthAzimuth(b, toGeo));
            }
            SimpleFeature f = fb.buildFeature(r.getID());
            inputA.put(f.getID(), (Geometry) f.getAttribute(NlsMapLayer.A));
            geo.addFeature(f);
        }
        MemoryDataStore utm = NlsMapLayer.store();
        MorphProcess p = process();
        Map<String, SimpleFeature> detailedEnd = list(run(p, geo, new Query(NlsMapLayer.TYPE), 500, "10000"));
        int ones = 0;
        for (SimpleFeature f : detailedEnd.values()) {
            if (!"n:1".equals(f.getAttribute("relation"))) {
                assertThat(((Geometry) f.getDefaultGeometry()).equalsExact(inputA.get(f.getID()))).isTrue();
                ones++;
            }
        }
        assertThat(ones).isEqualTo(558 + 485 + 1110);
        Map<String, SimpleFeature> mid = list(run(p, geo, new Query(NlsMapLayer.TYPE), 500, "30000"));
        Map<String, SimpleFeature> midUtm = list(run(p, utm, new Query(NlsMapLayer.TYPE), 500, "30000"));
        assertThat(mid.keySet()).containsExactlyInAnyOrderElementsOf(midUtm.keySet());
        List<Double> far = new java.util.ArrayList<>();
        List<Double> all = new java.util.ArrayList<>();
        for (Map.Entry<String, SimpleFeature> e : midUtm.entrySet()) {
            Geometry back = org.geotools.geometry.jts.JTS.transform(
                    (Geometry) mid.get(e.getKey()).getDefaultGeometry(), toUtm);
            Geometry expected = (Geometry) e.getValue().getDefaultGeometry();
            double d = org.locationtech.jts.algorithm.distance.DiscreteHausdorffDistance.distance(back, expected);
            all.add(d);
            if (d > 0.1) {
                far.add(d);
            }
        }
        java.util.Collections.sort(all);
        // measured on the 1,218 features drawn at 1:30,000: median 6 mm, 99th percentile 4 cm, 2 features over
        // 10 cm (a 1:1 at 14 cm, a 1:0 at 22 cm: EPSG:3067's scale factor is not 1, so legibility and shrink
        // differ slightly); a morph in degrees would put the 25 m marker square 25 degrees wide
        assertThat(all.get(all.size() / 2)).isLessThan(0.01);
        assertThat(all.get(all.size() - 1)).isLessThan(0.3);
        assertThat(far).hasSizeLessThanOrEqualTo(2);
    }
}
