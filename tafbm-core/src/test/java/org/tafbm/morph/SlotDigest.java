package org.tafbm.morph;

import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.List;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.PrecisionModel;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.locationtech.jts.io.WKTReader;
import org.tafbm.internal.Rings;
import org.tafbm.testdata.NlsPairs;

/**
 * Speed-work guard for {@link SlotSpike}, not a test: a SHA-256 over what {@link SlotSpike#of} returns (every bit
 * of the spiked ring, the forced vertices and the walls, or that it found none) and over {@link SpikeSteadiness#enough},
 * for the shells and every combination of a's and b's holes of the NLS pairs (and with the argument {@code osm}, of
 * the OSM footprints against OsmWholeDatasetTest's generalization), each as given, with a and b swapped, and
 * turned about a's centroid by a few angles (so that many more slots, and near misses, are searched than the
 * morph's own calls see). It must not change when only the speed of the search changes. EquivalenceHash sees only
 * the spikes the morph keeps; this sees every one found. Run with the test classpath:
 * {@code java -cp ... org.tafbm.morph.SlotDigest [osm]}.
 */
public final class SlotDigest {
    private static final double[] TURNS = {0, 7, 30, 45, 90.3};

    private SlotDigest() {
    }

    public static void main(String[] args) throws Exception {
        List<Polygon[]> pairs = new ArrayList<>();
        for (NlsPairs.Pair p : NlsPairs.all()) {
            pairs.add(new Polygon[] {p.detailed(), p.generalized()});
        }
        report("nls", pairs);
        if (args.length > 0 && args[0].equals("osm")) {
            GeometryFactory f = new GeometryFactory(new PrecisionModel(), 32632);
            WKTReader reader = new WKTReader(f);
            List<Polygon[]> osm = new ArrayList<>();
            try (java.io.Reader r = new java.io.InputStreamReader(
                    SlotDigest.class.getResourceAsStream("/osm-liechtenstein/buildings.csv"),
                    StandardCharsets.UTF_8)) {
                for (String[] row : org.tafbm.io.PairsCsv.readTable(r, "buildings.csv", "osm_id", "wkt")) {
                    Polygon a = (Polygon) reader.read(row[1]);
                    osm.add(new Polygon[] {a, OsmWholeDatasetTest.generalize(a)});
                }
            }
            report("osm", osm);
        }
    }

    private static void report(String name, List<Polygon[]> pairs) throws Exception {
        MessageDigest d = MessageDigest.getInstance("SHA-256");
        long[] counts = new long[3]; // calls, spiked, failed inputs
        long t0 = System.nanoTime();
        for (Polygon[] p : pairs) {
            for (double turn : TURNS) {
                AffineTransformation t = AffineTransformation.rotationInstance(Math.toRadians(turn),
                        p[0].getCentroid().getX(), p[0].getCentroid().getY());
                Polygon a = (Polygon) t.transform(p[0]);
                Polygon b = (Polygon) t.transform(p[1]);
                digest(d, a, b, counts);
                digest(d, b, a, counts);
            }
        }
        System.out.printf("%s calls %d spiked %d skipped %d sha256 %s (%.1f s)%n", name, counts[0], counts[1],
                counts[2], HexFormat.of().formatHex(d.digest()), (System.nanoTime() - t0) / 1e9);
    }

    private static void digest(MessageDigest d, Polygon rawA, Polygon rawB, long[] counts) {
        Polygon a;
        Polygon b;
        try {
            a = MorphInput.forMorph(rawA, "detailed");
            b = MorphInput.forMorph(rawB, "generalized");
        } catch (MorphInputException e) {
            counts[2]++;
            d.update((byte) 'x');
            return;
        }
        GeometryFactory f = a.getFactory();
        one(d, f, Rings.cleanCcw(a.getExteriorRing()), Rings.cleanCcw(b.getExteriorRing()), false, counts);
        for (int i = 0; i < a.getNumInteriorRing(); i++) {
            for (int j = 0; j < b.getNumInteriorRing(); j++) {
                one(d, f, Rings.cleanCcw(a.getInteriorRingN(i)), Rings.cleanCcw(b.getInteriorRingN(j)), true,
                        counts);
            }
        }
    }

    private static void one(MessageDigest d, GeometryFactory f, Coordinate[] a, Coordinate[] b, boolean holes,
            long[] counts) {
        if (a.length < 3 || b.length < 3) {
            counts[2]++;
            d.update((byte) 'd');
            return;
        }
        counts[0]++;
        SlotSpike.Spiked s = SlotSpike.of(f, a, b, holes);
        ByteBuffer buf = ByteBuffer.allocate(8);
        d.update(buf.putDouble(0, SpikeSteadiness.enough(a, b, holes)).array());
        if (s == null) {
            d.update((byte) 'n');
            return;
        }
        counts[1]++;
        for (Coordinate c : s.ring()) {
            d.update(buf.putDouble(0, c.x).array());
            d.update(buf.putDouble(0, c.y).array());
        }
        for (int v : s.forced()) {
            d.update(buf.putInt(0, v).array(), 0, 4);
        }
        for (int[] w : s.walls()) {
            for (int v : w) {
                d.update(buf.putInt(0, v).array(), 0, 4);
            }
            d.update((byte) ';');
        }
    }
}
