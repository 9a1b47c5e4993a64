package org.tafbm.morph;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.util.HexFormat;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.PrecisionModel;
import org.locationtech.jts.io.WKTReader;
import org.tafbm.testdata.NlsPairs;

/**
 * Speed-work guard, not a test: a SHA-256 over every result (exact coordinate bits of every ring in order, each
 * sequence's dimension and measures, the status and reason) of every bundled NLS pair at g = 0, 0.01, …, 1, and,
 * with the argument {@code osm}, of every OSM Liechtenstein footprint against OsmWholeDatasetTest's
 * generalization at the same g. The hash must not change when only the speed of evaluation changes. Run with the
 * test classpath: {@code java -cp ... org.tafbm.morph.EquivalenceHash [osm]}.
 */
public final class EquivalenceHash {
    private EquivalenceHash() {
    }

    public static void main(String[] args) throws Exception {
        MessageDigest nls = MessageDigest.getInstance("SHA-256");
        TafbmMorpher morpher = new TafbmMorpher();
        long results = 0;
        long fallbacks = 0;
        for (NlsPairs.Pair p : NlsPairs.all()) {
            MorphPlan plan = morpher.plan(p.detailed(), p.generalized());
            nls.update(p.id().getBytes(StandardCharsets.UTF_8));
            for (int k = 0; k <= 100; k++) {
                fallbacks += hash(nls, plan.evaluate(k / 100.0)) ? 1 : 0;
                results++;
            }
        }
        System.out.println("nls results " + results + " fallbacks " + fallbacks + " sha256 "
                + HexFormat.of().formatHex(nls.digest()));
        if (args.length > 0 && args[0].equals("osm")) {
            osm(morpher);
        }
    }

    private static void osm(TafbmMorpher morpher) throws Exception {
        MessageDigest osm = MessageDigest.getInstance("SHA-256");
        GeometryFactory f = new GeometryFactory(new PrecisionModel(), 32632);
        WKTReader reader = new WKTReader(f);
        long results = 0;
        long fallbacks = 0;
        try (java.io.Reader r = new java.io.InputStreamReader(
                EquivalenceHash.class.getResourceAsStream("/osm-liechtenstein/buildings.csv"),
                StandardCharsets.UTF_8)) {
            for (String[] row : org.tafbm.io.PairsCsv.readTable(r, "buildings.csv", "osm_id", "wkt")) {
                Polygon a = (Polygon) reader.read(row[1]);
                MorphPlan plan = morpher.plan(a, OsmWholeDatasetTest.generalize(a));
                osm.update(row[0].getBytes(StandardCharsets.UTF_8));
                for (int k = 0; k <= 100; k++) {
                    fallbacks += hash(osm, plan.evaluate(k / 100.0)) ? 1 : 0;
                    results++;
                }
            }
        }
        System.out.println("osm results " + results + " fallbacks " + fallbacks + " sha256 "
                + HexFormat.of().formatHex(osm.digest()));
    }

    /** Adds one result to the digest; returns whether it is a fallback. */
    private static boolean hash(MessageDigest d, MorphResult r) {
        Polygon p = r.geometry();
        d.update(r.status().getBytes(StandardCharsets.UTF_8));
        d.update(String.valueOf(r.reason()).getBytes(StandardCharsets.UTF_8));
        ring(d, p.getExteriorRing());
        for (int i = 0; i < p.getNumInteriorRing(); i++) {
            ring(d, p.getInteriorRingN(i));
        }
        return r.isFallback();
    }

    private static void ring(MessageDigest d, LineString ring) {
        CoordinateSequence s = ring.getCoordinateSequence();
        java.nio.ByteBuffer b = java.nio.ByteBuffer.allocate(12 + 16 * s.size());
        b.putInt(s.size());
        b.putInt(s.getDimension());
        b.putInt(s.getMeasures());
        for (int i = 0; i < s.size(); i++) {
            b.putLong(Double.doubleToLongBits(s.getX(i)));
            b.putLong(Double.doubleToLongBits(s.getY(i)));
        }
        d.update(b.array());
    }
}
