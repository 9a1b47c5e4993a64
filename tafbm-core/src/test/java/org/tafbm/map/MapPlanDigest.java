package org.tafbm.map;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.EnumMap;
import java.util.HexFormat;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.tafbm.testdata.NlsMap;

/**
 * Equivalence guard for speed work on the whole-map evaluation (not a test: a tool run by hand before and after
 * a change): evaluates every feature plan of the bundled NLS map at g = 0, 0.05, …, 1 (and, second digest,
 * g = 0, 0.01, …, 1) and hashes, per feature and g, the relation, the status, the geometry's WKT and the exact
 * bits of every ordinate. Prints one SHA-256 over the whole map and one per relation kind.
 *
 * <p>Run: {@code java -cp tafbm-core/target/classes:tafbm-core/target/test-classes:<jts-core.jar>
 * org.tafbm.map.MapPlanDigest}
 */
public final class MapPlanDigest {
    private MapPlanDigest() {
    }

    public static void main(String[] args) throws NoSuchAlgorithmException {
        MapMatching matching = MapMatcher.byOverlap(NlsMap.detailed(), NlsMap.generalized());
        MapPlan plan = new MapMorpher().plan(NlsMap.detailed(), NlsMap.generalized(), matching);
        for (int steps : new int[] {20, 100}) {
            long start = System.nanoTime();
            MessageDigest all = MessageDigest.getInstance("SHA-256");
            Map<Relation, MessageDigest> kinds = new EnumMap<>(Relation.class);
            int drawn = 0;
            for (int k = 0; k <= steps; k++) {
                double g = k / (double) steps;
                List<FeaturePlan> features = plan.features();
                for (int i = 0; i < features.size(); i++) {
                    FeaturePlan f = features.get(i);
                    Optional<MorphedFeature> m = f.evaluate(g);
                    byte[] record = record(i, g, f, m).getBytes(StandardCharsets.UTF_8);
                    all.update(record);
                    Relation kind = f.relation().relation();
                    if (!kinds.containsKey(kind)) {
                        kinds.put(kind, MessageDigest.getInstance("SHA-256"));
                    }
                    kinds.get(kind).update(record);
                    drawn += m.isPresent() ? 1 : 0;
                }
            }
            double seconds = (System.nanoTime() - start) / 1e9;
            System.out.printf("g step 1/%d: %d features, %d drawn, sha256 %s (%.2f s)%n", steps,
                    plan.features().size(), drawn, hex(all), seconds);
            for (Map.Entry<Relation, MessageDigest> e : kinds.entrySet()) {
                System.out.printf("  %-9s %s%n", e.getKey().code(), hex(e.getValue()));
            }
        }
    }

    private static String record(int i, double g, FeaturePlan f, Optional<MorphedFeature> m) {
        StringBuilder s = new StringBuilder();
        s.append(i).append('|').append(g).append('|').append(f.relation()).append('|').append(f.fallback());
        if (m.isEmpty()) {
            return s.append("|none\n").toString();
        }
        MorphedFeature r = m.get();
        s.append('|').append(r.relation()).append('|').append(r.g()).append('|').append(r.status());
        Geometry geometry = r.geometry();
        s.append('|').append(geometry.toText()).append('|');
        for (Coordinate c : geometry.getCoordinates()) {
            s.append(Long.toHexString(Double.doubleToRawLongBits(c.x))).append(',')
                    .append(Long.toHexString(Double.doubleToRawLongBits(c.y))).append(';');
        }
        return s.append('\n').toString();
    }

    private static String hex(MessageDigest d) {
        return HexFormat.of().formatHex(d.digest());
    }
}
