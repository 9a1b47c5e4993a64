package org.tafbm.geotools;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.Map;
import java.util.TreeMap;
import java.util.logging.Logger;
import org.geotools.api.feature.simple.SimpleFeature;
import org.geotools.data.simple.SimpleFeatureCollection;
import org.geotools.data.simple.SimpleFeatureIterator;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.geotools.internal.BoundedCache;
import org.tafbm.geotools.internal.OnceLog;
import org.tafbm.morph.TafbmMorpher;

/**
 * Equivalence guard for speed work on tafbm:Morph's pair path (test-scope tool, run by hand): SHA-256 of every
 * output feature of a 1,000-feature tiled NLS layer ({@link TiledLayer}, decorated: some features carry user data,
 * some a's an SRID and geometry user data) at g = 0:0.01:1, once with a cold plan cache and once warm (2 × 101 ×
 * 1,000 = 202,000 features). Per feature: the id, the feature type's name, every attribute (geometries by class,
 * SRID, user data, part/ring structure and the bits of every x and y; other values by class and text) and the
 * feature's user data (sorted by key). Prints the cold, warm and overall hashes; cold and warm must agree.
 *
 * <p>Run: {@code java -cp tafbm-geotools/target/test-classes:tafbm-geotools/target/classes:<test class path>
 * org.tafbm.geotools.WarmOutputDigest}
 */
public final class WarmOutputDigest {
    private static final int FEATURES = 1000;
    private static final double TA = 10_000;
    private static final double TB = 50_000;

    private static long withUserData;
    private static long withGeometryUserData;

    private WarmOutputDigest() {
    }

    /** Prints the hashes (see the class doc). */
    public static void main(String[] args) throws NoSuchAlgorithmException {
        SimpleFeatureCollection layer = TiledLayer.layer(FEATURES, true);
        MorphProcess process = new MorphProcess(TafbmMorpher::new, new BoundedCache<>(10_000),
                new OnceLog(Logger.getLogger("WarmOutputDigest"), 10_000));
        MessageDigest all = MessageDigest.getInstance("SHA-256");
        String[] passes = {"cold", "warm"};
        long features = 0;
        for (String pass : passes) {
            MessageDigest md = MessageDigest.getInstance("SHA-256");
            for (int k = 0; k <= 100; k++) {
                // linear mapping: g = (T_b - T) / (T_b - T_a), so T = T_b - g (T_b - T_a); k * 400 is exact
                String scale = Double.toString(TB - k * (TB - TA) / 100);
                SimpleFeatureCollection out = process.execute(layer, NlsLayer.B, null, scale, TA, TB, "linear",
                        null, null);
                try (SimpleFeatureIterator it = out.features()) {
                    while (it.hasNext()) {
                        feature(md, it.next());
                        features++;
                    }
                }
            }
            byte[] h = md.digest();
            all.update(h);
            System.out.println(pass + " " + HexFormat.of().formatHex(h));
        }
        System.out.println("features " + features + " (" + withUserData + " with user data, " + withGeometryUserData
                + " with geometry user data) all " + HexFormat.of().formatHex(all.digest()));
    }

    private static void feature(MessageDigest md, SimpleFeature f) {
        text(md, "F" + f.getID() + "|" + f.getFeatureType().getTypeName());
        for (Object v : f.getAttributes()) {
            if (v instanceof Geometry g) {
                geometry(md, g);
            } else {
                text(md, v == null ? "null" : v.getClass().getName() + ":" + v);
            }
        }
        text(md, "U" + new TreeMap<>(stringKeys(f.getUserData())));
        withUserData += f.getUserData().isEmpty() ? 0 : 1;
        withGeometryUserData += ((Geometry) f.getDefaultGeometry()).getUserData() == null ? 0 : 1;
    }

    private static Map<String, Object> stringKeys(Map<Object, Object> m) {
        Map<String, Object> out = new TreeMap<>();
        m.forEach((k, v) -> out.put(String.valueOf(k), v));
        return out;
    }

    private static void geometry(MessageDigest md, Geometry g) {
        text(md, "G" + g.getClass().getName() + "|" + g.getSRID() + "|" + g.getUserData() + "|"
                + g.getNumGeometries());
        for (int i = 0; i < g.getNumGeometries(); i++) {
            Geometry part = g.getGeometryN(i);
            if (part instanceof Polygon p) {
                text(md, "P" + p.getNumInteriorRing());
                ring(md, p.getExteriorRing().getCoordinates());
                for (int j = 0; j < p.getNumInteriorRing(); j++) {
                    ring(md, p.getInteriorRingN(j).getCoordinates());
                }
            } else {
                text(md, "?" + part.toText());
            }
        }
    }

    private static void ring(MessageDigest md, Coordinate[] cs) {
        text(md, "R" + cs.length);
        byte[] b = new byte[16];
        for (Coordinate c : cs) {
            put(b, 0, Double.doubleToLongBits(c.x));
            put(b, 8, Double.doubleToLongBits(c.y));
            md.update(b);
        }
    }

    private static void put(byte[] b, int at, long v) {
        for (int i = 0; i < 8; i++) {
            b[at + i] = (byte) (v >>> (8 * i));
        }
    }

    private static void text(MessageDigest md, String s) {
        md.update(s.getBytes(StandardCharsets.UTF_8));
        md.update((byte) 0);
    }
}
