package org.tafbm.morph;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.algorithm.MinimumAreaRectangle;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.PrecisionModel;
import org.locationtech.jts.io.WKTReader;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.locationtech.jts.simplify.TopologyPreservingSimplifier;
import org.tafbm.io.PairsCsv;

/**
 * All 17,717 OpenStreetMap footprints of Liechtenstein (data/osm-liechtenstein, ODbL, see its ATTRIBUTION.md),
 * each paired with a generalization derived here: JTS's TopologyPreservingSimplifier at 2 m (about what 1:50,000
 * can still show), or, where that leaves no valid polygon with area, the minimum-area rectangle. Every footprint
 * is morphed at g = 0, 0.05, …, 1: no exception, no invalid result, fallbacks counted.
 */
class OsmWholeDatasetTest {
    static Polygon generalize(Polygon a) {
        Geometry s = TopologyPreservingSimplifier.simplify(a, 2.0);
        if (s instanceof Polygon p && !p.isEmpty() && p.isValid() && p.getArea() > 0) {
            return p;
        }
        return (Polygon) MinimumAreaRectangle.getMinimumRectangle(a);
    }

    @Test
    void everyFootprintMorphsValidly() throws Exception {
        GeometryFactory f = new GeometryFactory(new PrecisionModel(), 32632);
        WKTReader reader = new WKTReader(f);
        java.util.List<String[]> rows = readBuildings();
        TafbmMorpher morpher = new TafbmMorpher();
        int footprints = 0;
        int results = 0;
        int invalid = 0;
        Map<String, Integer> fallbacks = new TreeMap<>();
        for (String[] row : rows) {
            Polygon a = (Polygon) reader.read(row[1]);
            Polygon b = generalize(a);
            MorphPlan plan = morpher.plan(a, b);
            footprints++;
            for (int k = 0; k <= 20; k++) {
                MorphResult r = plan.evaluate(k / 20.0);
                results++;
                if (!IsValidOp.isValid(r.geometry())) {
                    invalid++;
                }
                if (r.isFallback()) {
                    fallbacks.merge(r.reason() + " (osm " + row[0] + " at g=" + r.g() + ")", 1, Integer::sum);
                }
            }
        }
        assertThat(footprints).isEqualTo(17_717);
        assertThat(results).isEqualTo(17_717 * 21);
        assertThat(invalid).isZero();
        int total = fallbacks.values().stream().mapToInt(Integer::intValue).sum();
        assertThat(total).as("fallbacks " + fallbacks).isLessThanOrEqualTo(OSM_FALLBACKS);
    }

    /**
     * Fallbacks measured on the whole set: none. Regression: osm 980924865 had one at g = 0.05 (from g = 0.01 to
     * 0.07 its 0.7 m protrusion at b's acute corner, shrunk to g times its size, folded over b's next side) until
     * the plan-time probes at g = 0.01 and 0.05 sent such shells to a second match with δ/2.
     */
    static final int OSM_FALLBACKS = 0;

    /** osm_id and wkt of every row of buildings.csv (the same RFC 4180 reader as the pairs files). */
    private static java.util.List<String[]> readBuildings() throws Exception {
        try (java.io.Reader r = new java.io.InputStreamReader(
                OsmWholeDatasetTest.class.getResourceAsStream("/osm-liechtenstein/buildings.csv"),
                java.nio.charset.StandardCharsets.UTF_8)) {
            return PairsCsv.readTable(r, "/osm-liechtenstein/buildings.csv", "osm_id", "wkt");
        }
    }
}
