package org.tafbm.morph;

import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.util.HexFormat;
import java.util.List;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.PrecisionModel;
import org.locationtech.jts.io.WKTReader;
import org.tafbm.io.PairsCsv;
import org.tafbm.testdata.NlsPairs;

/**
 * Equivalence guard (throwaway, not a test): SHA-256 over every NLS pair's plan (matchRadius, angleTolerance, the
 * plan's counts) and its results at g = 0, 0.01, ..., 1 (exact coordinate bits of every ring, status and reason);
 * and, as a second hash, the OSM Liechtenstein footprints at g = 0, 0.05, ..., 1.
 */
public final class PlanHashMain {
    public static void main(String[] args) throws Exception {
        MessageDigest nls = MessageDigest.getInstance("SHA-256");
        TafbmMorpher m = new TafbmMorpher();
        int results = 0;
        for (NlsPairs.Pair p : NlsPairs.all()) {
            add(nls, p.id());
            results += plan(nls, m.plan(p.detailed(), p.generalized()), 100);
        }
        System.out.println("NLS pairs=" + NlsPairs.all().size() + " results=" + results + " sha256="
                + HexFormat.of().formatHex(nls.digest()));
        if (args.length > 0 && args[0].equals("nls")) {
            return;
        }
        MessageDigest osm = MessageDigest.getInstance("SHA-256");
        GeometryFactory f = new GeometryFactory(new PrecisionModel(), 32632);
        WKTReader reader = new WKTReader(f);
        List<String[]> rows;
        try (java.io.Reader r = new InputStreamReader(
                PlanHashMain.class.getResourceAsStream("/osm-liechtenstein/buildings.csv"), StandardCharsets.UTF_8)) {
            rows = PairsCsv.readTable(r, "/osm-liechtenstein/buildings.csv", "osm_id", "wkt");
        }
        results = 0;
        for (String[] row : rows) {
            Polygon a = (Polygon) reader.read(row[1]);
            Polygon b = OsmWholeDatasetTest.generalize(a);
            add(osm, row[0]);
            results += plan(osm, m.plan(a, b), 20);
        }
        System.out.println("OSM footprints=" + rows.size() + " results=" + results + " sha256="
                + HexFormat.of().formatHex(osm.digest()));
    }

    private static int plan(MessageDigest d, TafbmPlan plan, int steps) {
        add(d, Double.toString(plan.matchRadius()) + " " + plan.angleTolerance() + " " + plan.shellHomogeneousSides()
                + " " + plan.matchedHoles() + " " + plan.unmatchedHoles() + " " + plan.closingGates() + " "
                + plan.openingGates());
        for (int k = 0; k <= steps; k++) {
            double g = k == steps ? 1.0 : k / (double) steps;
            MorphResult r = plan.evaluate(g);
            add(d, r.status() + " " + r.reason() + " " + r.g());
            Polygon poly = r.geometry();
            ring(d, poly.getExteriorRing().getCoordinates());
            for (int h = 0; h < poly.getNumInteriorRing(); h++) {
                ring(d, poly.getInteriorRingN(h).getCoordinates());
            }
        }
        return steps + 1;
    }

    private static void ring(MessageDigest d, Coordinate[] c) {
        add(d, "ring " + c.length);
        java.nio.ByteBuffer b = java.nio.ByteBuffer.allocate(16 * c.length);
        for (Coordinate x : c) {
            b.putLong(Double.doubleToLongBits(x.x)).putLong(Double.doubleToLongBits(x.y));
        }
        d.update(b.array());
    }

    private static void add(MessageDigest d, String s) {
        d.update((s + "\n").getBytes(StandardCharsets.UTF_8));
    }
}
