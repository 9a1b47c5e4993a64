package org.tafbm.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.algorithm.distance.DiscreteHausdorffDistance;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.locationtech.jts.io.WKTReader;
import org.tafbm.cli.format.Crs;
import org.tafbm.cli.format.Feature;
import org.tafbm.cli.format.GeoJsonFormat;
import org.tafbm.cli.format.GeoPackageFormat;
import org.tafbm.cli.format.Layer;
import org.tafbm.frame.LocalFrame;
import org.tafbm.io.PairsCsv;
import org.tafbm.morph.MorphResult;
import org.tafbm.morph.TafbmMorpher;

/** {@code tafbm morph --detailed --generalized}: the Helsinki GeoPackage, CSV, GeoJSON, geographic data. */
class MorphLayersCommandTest {
    @TempDir
    static Path dir;

    static Layer buildings;
    static Layer generalized;
    static Path out;
    static Cli.Result run;
    static Layer result;

    @BeforeAll
    static void morphTheHelsinkiLayersByOverlap() {
        buildings = GeoPackageFormat.read(Cli.gpkg(), "buildings");
        generalized = GeoPackageFormat.read(Cli.gpkg(), "generalized_50k");
        out = dir.resolve("helsinki-morph.gpkg");
        run = Cli.run("morph", "--detailed", Cli.gpkg().toString(), "--detailed-layer", "buildings",
                "--generalized", Cli.gpkg().toString(), "--generalized-layer", "generalized_50k", "--match", "overlap",
                "--scale", "20000,40000", "--out", out.toString());
        result = run.code() == 0 ? GeoPackageFormat.read(out, null) : null;
    }

    @Test
    void everyDetailedFeatureIsInTheOutput_atEveryScale_withItsAttributes() {
        assertThat(run.code()).as(run.err()).isZero();
        assertThat(buildings.size()).isEqualTo(2328);
        assertThat(result.size()).isEqualTo(2 * buildings.size());
        assertThat(result.columns()).extracting(c -> c.name())
                .containsExactly("mtk_id", "kayttotarkoitus", "kerrosluku", "g", "scale", "status", "match");
        assertThat(result.column("kerrosluku").declaredType()).isEqualTo("MEDIUMINT");
        for (int i = 0; i < buildings.size(); i++) {
            Feature a = buildings.features().get(i);
            for (int k = 0; k < 2; k++) {
                Feature f = result.features().get(2 * i + k);
                assertThat(f.attribute("mtk_id")).isEqualTo(a.attribute("mtk_id"));
                assertThat(f.attribute("kerrosluku")).isEqualTo(a.attribute("kerrosluku"));
                assertThat(f.attribute("scale")).isEqualTo(k == 0 ? 20000.0 : 40000.0);
                assertThat((Double) f.attribute("g")).isEqualTo(k == 0 ? 0.75 : 0.25, org.assertj.core.data.Offset.offset(1e-12));
                String status = (String) f.attribute("status");
                assertThat(status).matches("ok|fallback:[a-z0-9-]+|error:[a-z0-9-]+|passthrough:(deleted|merged|collapsed)-in-b");
                if (status.startsWith("passthrough") || status.startsWith("error")) {
                    assertThat(f.geometry().equalsExact(a.geometry())).as("passed through unchanged").isTrue();
                } else {
                    assertThat(f.geometry()).isInstanceOf(Polygon.class);
                    assertThat(f.geometry().isValid()).isTrue();
                }
                if (status.equals("passthrough:deleted-in-b")) {
                    assertThat(f.attribute("match")).isEqualTo("");
                } else {
                    assertThat((String) f.attribute("match")).isNotEmpty();
                }
            }
        }
    }

    @Test
    void theCrsIsCarriedThrough() throws SQLException {
        assertThat(result.crs().srsId()).isEqualTo(3067);
        assertThat(result.crs().label()).isEqualTo("EPSG:3067");
        assertThat(result.crs().definition()).isEqualTo(buildings.crs().definition()).startsWith("PROJCS[");
        try (Connection c = DriverManager.getConnection("jdbc:sqlite:" + out);
                Statement s = c.createStatement()) {
            try (ResultSet rs = s.executeQuery("PRAGMA application_id")) {
                assertThat(rs.getInt(1)).isEqualTo(0x47504B47);
            }
            try (ResultSet rs = s.executeQuery("SELECT geometry_type_name, srs_id FROM gpkg_geometry_columns")) {
                assertThat(rs.getString(1)).isEqualTo("POLYGON");
                assertThat(rs.getInt(2)).isEqualTo(3067);
            }
            try (ResultSet rs = s.executeQuery("SELECT min_x, max_y, srs_id FROM gpkg_contents")) {
                assertThat(rs.getDouble(1)).isBetween(385000.0, 387000.0);
                assertThat(rs.getDouble(2)).isBetween(6675000.0, 6676000.0);
            }
        }
    }

    /** Each detailed building goes to the generalized feature of largest overlap: checked by brute force. */
    @Test
    void overlapMatchingAgreesWithABruteForceLargestOverlap() {
        Map<String, Integer> choosers = new HashMap<>();
        List<String> best = new ArrayList<>();
        for (Feature a : buildings.features()) {
            String bestId = "";
            double bestArea = 0;
            for (Feature b : generalized.features()) {
                if (b.geometry() == null || b.geometry().getDimension() < 2
                        || !a.geometry().getEnvelopeInternal().intersects(b.geometry().getEnvelopeInternal())) {
                    continue;
                }
                double area = a.geometry().intersection(b.geometry()).getArea();
                if (area > bestArea) {
                    bestArea = area;
                    bestId = b.id();
                }
            }
            best.add(bestId);
            if (!bestId.isEmpty()) {
                choosers.merge(bestId, 1, Integer::sum);
            }
        }
        int one = 0;
        int merged = 0;
        for (int i = 0; i < buildings.size(); i++) {
            Feature f = result.features().get(2 * i);
            String status = (String) f.attribute("status");
            String want = best.get(i);
            if (want.isEmpty()) {
                assertThat(status).isIn("passthrough:deleted-in-b", "passthrough:collapsed-in-b");
            } else {
                assertThat(f.attribute("match")).isEqualTo(want);
                if (choosers.get(want) == 1) {
                    assertThat(status).doesNotStartWith("passthrough");
                    one++;
                } else {
                    assertThat(status).isEqualTo("passthrough:merged-in-b");
                    merged++;
                }
            }
        }
        assertThat(run.out()).contains("1:1 " + one + ",").contains("n:1 (merged in b) " + merged + " ");
    }

    /** The 574 curated one-to-one pairs of pairs-50k.csv all go to their generalized feature. */
    @Test
    void theCuratedPairsGoToTheirGeneralizedFeature() {
        Map<String, String> fidToMtk = new HashMap<>();
        for (Feature b : generalized.features()) {
            fidToMtk.put(b.id(), String.valueOf(b.attribute("mtk_id")));
        }
        Map<String, Feature> byMtk = new HashMap<>();
        for (Feature f : result.features()) {
            byMtk.putIfAbsent(String.valueOf(f.attribute("mtk_id")), f);
        }
        int oneToOne = 0;
        for (PairsCsv.Row pair : Cli.pairRows()) {
            Feature f = byMtk.get(pair.id());
            assertThat(f).as("pair %s", pair.id()).isNotNull();
            assertThat(fidToMtk.get((String) f.attribute("match"))).isEqualTo(pair.columns().get("generalized_id"));
            if (!((String) f.attribute("status")).startsWith("passthrough")) {
                oneToOne++;
            }
        }
        // the rest are n:1 under the largest-overlap rule: a neighbour's largest overlap is the same b
        assertThat(oneToOne).isGreaterThan(500);
    }

    @Test
    void attributeMatching_csvAndGeoJson_countsMergedSplitAndDeleted() throws IOException {
        List<PairsCsv.Row> pairs = Cli.pairRows().subList(0, 12);
        StringBuilder csv = new StringBuilder("id,key,wkt\n");
        StringBuilder json = new StringBuilder("{\"type\":\"FeatureCollection\",\"crs\":{\"type\":\"name\","
                + "\"properties\":{\"name\":\"urn:ogc:def:crs:EPSG::3067\"}},\"features\":[");
        WKTReader wkt = new WKTReader();
        for (int i = 0; i < pairs.size(); i++) {
            PairsCsv.Row p = pairs.get(i);
            String key = i == 1 ? pairs.get(0).columns().get("generalized_id") // merged with pair 0
                    : i == 2 ? "nowhere" // deleted
                    : p.columns().get("generalized_id");
            csv.append(p.id()).append(',').append(key).append(",\"").append(p.wktDetailed()).append("\"\n");
            if (i == 1 || i == 2) {
                continue;
            }
            try {
                json.append(i == 0 ? "" : ",").append("{\"type\":\"Feature\",\"properties\":{\"gid\":\"")
                        .append(p.columns().get("generalized_id")).append("\"},\"geometry\":")
                        .append(new org.locationtech.jts.io.geojson.GeoJsonWriter(12) {
                            {
                                setEncodeCRS(false);
                            }
                        }.write(wkt.read(p.wktGeneralized()))).append('}');
                if (i == 3) { // split: a second generalized feature with the same key
                    json.append(",{\"type\":\"Feature\",\"properties\":{\"gid\":\"")
                            .append(p.columns().get("generalized_id")).append("\"},\"geometry\":")
                            .append("{\"type\":\"Point\",\"coordinates\":[388000,6674000]}}");
                }
            } catch (org.locationtech.jts.io.ParseException e) {
                throw new AssertionError(e);
            }
        }
        json.append(",{\"type\":\"Feature\",\"properties\":{\"gid\":\"lonely\"},\"geometry\":"
                + "{\"type\":\"Polygon\",\"coordinates\":[[[388000,6674000],[388010,6674000],[388010,6674010],"
                + "[388000,6674000]]]}}]}");
        Path a = dir.resolve("detailed.csv");
        Path b = dir.resolve("generalized.geojson");
        Files.writeString(a, csv, StandardCharsets.UTF_8);
        Files.writeString(b, json, StandardCharsets.UTF_8);
        Path o = dir.resolve("by-key.geojson");
        Cli.Result r = Cli.run("morph", "--detailed", a.toString(), "--generalized", b.toString(), "--match-by",
                "key=gid", "--crs", "EPSG:3067", "--g", "0.5", "--out", o.toString());
        assertThat(r.code()).as(r.err()).isZero();
        Layer l = GeoJsonFormat.read(o, null);
        assertThat(l.crs().label()).isEqualTo("EPSG:3067");
        assertThat(l.features()).hasSize(12);
        assertThat(l.features()).extracting(f -> f.attribute("status")).startsWith("passthrough:merged-in-b",
                "passthrough:merged-in-b", "passthrough:deleted-in-b", "passthrough:split-in-b");
        for (int i = 4; i < 12; i++) {
            assertThat((String) l.features().get(i).attribute("status")).matches("ok|fallback:.*");
        }
        assertThat(r.out()).contains("1:1 8,").contains("n:1 (merged in b) 2 into 1").contains("1:n (split in b) 1")
                .contains("1 deleted in b").contains("0:1 (only in b) 1");
        assertThat(r.err()).contains("not RFC 7946");
        assertThat(Files.readString(o)).contains("\"crs\"").contains("urn:ogc:def:crs:EPSG::3067");
    }

    /**
     * Geographic data is morphed in a local metric frame: the pairs, turned into longitude/latitude, give the
     * morph of the metric pairs (to GeoJSON's 8 decimals of a degree, about a millimetre). Morphing raw degrees
     * would shear every footprint by cos(latitude) = 0.5 and miss by metres.
     */
    @Test
    void geographicDataIsMorphedInALocalMetricFrame() throws Exception {
        List<PairsCsv.Row> pairs = Cli.pairRows().subList(0, 40);
        WKTReader wkt = new WKTReader();
        StringBuilder da = new StringBuilder("{\"type\":\"FeatureCollection\",\"features\":[");
        StringBuilder db = new StringBuilder(da);
        List<LocalFrame> frames = new ArrayList<>();
        List<Coordinate> centres = new ArrayList<>();
        for (int i = 0; i < pairs.size(); i++) {
            Geometry a = wkt.read(pairs.get(i).wktDetailed());
            Geometry b = wkt.read(pairs.get(i).wktGeneralized());
            Coordinate c = a.getEnvelopeInternal().centre();
            LocalFrame frame = LocalFrame.about(24.0 + (c.x - 380000) / 55500.0, 60.0 + (c.y - 6670000) / 111000.0);
            AffineTransformation shift = AffineTransformation.translationInstance(-c.x, -c.y);
            frames.add(frame);
            centres.add(c);
            da.append(i == 0 ? "" : ",").append(feature(pairs.get(i).id(), frame.toGeographic(shift.transform(a))));
            db.append(i == 0 ? "" : ",").append(feature(pairs.get(i).id(), frame.toGeographic(shift.transform(b))));
        }
        Path a = dir.resolve("geo-a.geojson");
        Path b = dir.resolve("geo-b.geojson");
        Files.writeString(a, da.append("]}"));
        Files.writeString(b, db.append("]}"));
        Path o = dir.resolve("geo-out.geojson");
        Cli.Result r = Cli.run("morph", "--detailed", a.toString(), "--generalized", b.toString(), "--match-by",
                "pid", "--g", "0.3,0.7", "--out", o.toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.err()).as("WGS 84 output is plain RFC 7946").doesNotContain("RFC 7946");
        String text = Files.readString(o);
        assertThat(text).doesNotContain("\"crs\"");
        Layer l = GeoJsonFormat.read(o, null);
        assertThat(l.crs().isWgs84()).isTrue();
        assertThat(l.features()).hasSize(80);
        TafbmMorpher tafbm = new TafbmMorpher();
        int compared = 0;
        for (int i = 0; i < pairs.size(); i++) {
            var plan = tafbm.plan(wkt.read(pairs.get(i).wktDetailed()), wkt.read(pairs.get(i).wktGeneralized()));
            for (int k = 0; k < 2; k++) {
                Feature f = l.features().get(2 * i + k);
                MorphResult expected = plan.evaluate(k == 0 ? 0.3 : 0.7);
                assertThat(f.attribute("status")).isEqualTo(expected.status());
                Polygon got = (Polygon) f.geometry();
                assertThat(Orientation.isCCW(got.getExteriorRing().getCoordinateSequence()))
                        .as("RFC 7946 exterior rings are counter-clockwise").isTrue();
                Coordinate c = centres.get(i);
                Geometry metric = AffineTransformation.translationInstance(c.x, c.y)
                        .transform(frames.get(i).toLocal(got));
                assertThat(DiscreteHausdorffDistance.distance(metric, expected.geometry()))
                        .as("pair %s g index %d", pairs.get(i).id(), k).isLessThan(0.005);
                compared++;
            }
        }
        assertThat(compared).isEqualTo(80);
    }

    private static String feature(String id, Geometry g) {
        return "{\"type\":\"Feature\",\"properties\":{\"pid\":\"" + id + "\"},\"geometry\":"
                + new org.locationtech.jts.io.geojson.GeoJsonWriter(15) {
                    {
                        setEncodeCRS(false);
                    }
                }.write(g) + "}";
    }

    @Test
    void layerProblemsAreOneLine() throws IOException {
        String gpkg = Cli.gpkg().toString();
        String o = dir.resolve("e.gpkg").toString();
        Cli.Result r = Cli.run("morph", "--detailed", gpkg, "--generalized", gpkg, "--generalized-layer",
                "generalized_50k", "--match", "overlap", "--g", "0.5", "--out", o);
        assertThat(r.code()).isEqualTo(1);
        assertThat(r.errLines()).hasSize(1);
        assertThat(r.errLines().get(0)).contains(gpkg).contains("buildings, generalized_50k")
                .contains("--detailed-layer");

        r = Cli.run("morph", "--detailed", gpkg, "--detailed-layer", "roads", "--generalized", gpkg,
                "--generalized-layer", "generalized_50k", "--match", "overlap", "--g", "0.5", "--out", o);
        assertThat(r.code()).isEqualTo(1);
        assertThat(r.errLines()).singleElement().asString().contains("no feature table 'roads'");

        r = Cli.run("morph", "--detailed", gpkg, "--detailed-layer", "buildings", "--generalized", gpkg,
                "--generalized-layer", "generalized_50k", "--match-by", "usage", "--g", "0.5", "--out", o);
        assertThat(r.code()).isEqualTo(1);
        assertThat(r.errLines()).singleElement().asString().contains("no attribute 'usage'")
                .contains("mtk_id, kayttotarkoitus, kerrosluku");

        Path notGpkg = dir.resolve("fake.gpkg");
        Files.writeString(notGpkg, "id,wkt\n");
        r = Cli.run("morph", "--detailed", notGpkg.toString(), "--generalized", gpkg, "--generalized-layer",
                "generalized_50k", "--match", "overlap", "--g", "0.5", "--out", o);
        assertThat(r.code()).isEqualTo(1);
        assertThat(r.errLines()).singleElement().asString().contains(notGpkg.toString()).contains("not a GeoPackage");

        Path wgs = dir.resolve("wgs.geojson");
        Files.writeString(wgs, "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":\"Feature\",\"properties\":{},"
                + "\"geometry\":{\"type\":\"Polygon\",\"coordinates\":[[[24,60],[24.001,60],[24.001,60.001],[24,60]]]}}]}");
        r = Cli.run("morph", "--detailed", wgs.toString(), "--generalized", gpkg, "--generalized-layer",
                "generalized_50k", "--match", "overlap", "--g", "0.5", "--out", o);
        assertThat(r.code()).isEqualTo(1);
        assertThat(r.errLines()).singleElement().asString().contains("different CRS").contains("EPSG:4326")
                .contains("EPSG:3067");

        Path metric = dir.resolve("metric.geojson");
        Files.writeString(metric, "{\"type\":\"FeatureCollection\",\"features\":[\n{\"type\":\"Feature\","
                + "\"properties\":{},\"geometry\":{\"type\":\"Polygon\",\"coordinates\":[[[388000,6674000],"
                + "[388010,6674000],[388010,6674010],[388000,6674000]]]}}]}");
        r = Cli.run("morph", "--detailed", metric.toString(), "--generalized", gpkg, "--generalized-layer",
                "generalized_50k", "--match", "overlap", "--g", "0.5", "--out", o);
        assertThat(r.code()).isEqualTo(1);
        assertThat(r.errLines()).singleElement().asString().contains(metric.toString()).contains("--crs");

        Path broken = dir.resolve("broken.geojson");
        Files.writeString(broken, "{\"type\":\"FeatureCollection\",\n\"features\":[\n{\"type\": }]}");
        r = Cli.run("morph", "--detailed", broken.toString(), "--generalized", gpkg, "--generalized-layer",
                "generalized_50k", "--match", "overlap", "--g", "0.5", "--out", o);
        assertThat(r.code()).isEqualTo(1);
        assertThat(r.errLines()).singleElement().asString().contains(broken.toString()).contains("line 3")
                .contains("not valid JSON");

        r = Cli.run("morph", "--detailed", gpkg, "--detailed-layer", "buildings", "--generalized", gpkg,
                "--generalized-layer", "generalized_50k", "--match", "overlap", "--match-by", "mtk_id", "--g", "0.5",
                "--out", o);
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.errLines()).hasSize(1);
    }

    @Test
    void unreadableDetailedGeometriesAreErrorRows_notDropped() throws IOException {
        Path a = dir.resolve("a-bad.csv");
        PairsCsv.Row p = Cli.pairRows().get(5);
        Files.writeString(a, "id,wkt\n1,\"" + p.wktDetailed() + "\"\n2,\"POLYGON ((1 1,\"\n3,\n");
        Path o = dir.resolve("a-bad-out.csv");
        Cli.Result r = Cli.run("morph", "--detailed", a.toString(), "--generalized", Cli.gpkg().toString(),
                "--generalized-layer", "generalized_50k", "--match", "overlap", "--crs", "EPSG:3067", "--g", "0,1",
                "--out", o.toString());
        assertThat(r.code()).as(r.err()).isZero();
        List<String> lines = Files.readAllLines(o);
        assertThat(lines).hasSize(7);
        assertThat(lines.get(0)).isEqualTo("id,g,status,match,wkt");
        assertThat(lines.get(3)).startsWith("2,0,error:unparsable-detailed,,");
        assertThat(lines.get(5)).startsWith("3,0,error:null-detailed,,");
        assertThat(lines.get(1).toLowerCase(Locale.ROOT)).startsWith("1,0,").contains("polygon");
    }

    @Test
    void crsLabelsParse() {
        assertThat(Crs.parse("EPSG:3067").srsId()).isEqualTo(3067);
        assertThat(Crs.parse("urn:ogc:def:crs:EPSG::4326").isGeographic()).isTrue();
        assertThat(Crs.parse("urn:ogc:def:crs:OGC:1.3:CRS84").isWgs84()).isTrue();
        assertThat(Crs.parse("EPSG:4258").isGeographic()).isTrue();
        assertThat(Crs.parse("EPSG:3067").isGeographic()).isFalse();
        assertThat(buildings.crs().isGeographic()).isFalse();
    }
}
