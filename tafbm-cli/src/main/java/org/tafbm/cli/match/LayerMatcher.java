package org.tafbm.cli.match;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygonal;
import org.locationtech.jts.geom.prep.PreparedGeometry;
import org.locationtech.jts.geom.prep.PreparedGeometryFactory;
import org.locationtech.jts.index.strtree.STRtree;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.tafbm.cli.format.Feature;
import org.tafbm.cli.format.Layer;
import org.tafbm.cli.format.Values;

/**
 * Pairs each feature of a detailed layer (a) with the feature of a generalized layer (b) it became, and says
 * what cannot be morphed one-to-one.
 *
 * <ul>
 *   <li>{@link #byOverlap}: each a goes to the polygonal b of largest intersection area (candidates from an
 *       STRtree of b's envelopes; ties to the earlier b). A b chosen by one a is a 1:1 pair; by several, they are
 *       n:1 (merged in b, aggregation). An a that overlaps no polygonal b is 1:0: <em>collapsed</em> when a
 *       point or line of b lies on it (a building drawn as a point at the small scale), else <em>deleted</em>.
 *       A b chosen by no a is 0:1.</li>
 *   <li>{@link #byAttribute}: a and b are paired when an attribute's text is equal. One b for one a: 1:1; one b
 *       for several a: n:1; several b for one key: 1:n (split in b); no b or no key: 1:0; a b whose geometry
 *       is a point or line: collapsed.</li>
 * </ul>
 *
 * <p>Every detailed feature gets exactly one {@link Match}, in input order: nothing is dropped. A feature
 * without a geometry cannot overlap anything (1:0 for overlap matching). Inputs are not modified.
 */
public final class LayerMatcher {

    /** What became of a detailed feature in b. */
    public enum Kind {
        /** 1:1, morphed. */
        ONE_TO_ONE("1:1", null),
        /** n:1, several a aggregated into one b. */
        MERGED("n:1", "passthrough:merged-in-b"),
        /** 1:n, one a split into several b (attribute matching only). */
        SPLIT("1:n", "passthrough:split-in-b"),
        /** 1:0, drawn as a point or line in b. */
        COLLAPSED("1:0", "passthrough:collapsed-in-b"),
        /** 1:0, not in b at all. */
        DELETED("1:0", "passthrough:deleted-in-b");

        private final String cardinality;
        private final String status;

        Kind(String cardinality, String status) {
            this.cardinality = cardinality;
            this.status = status;
        }

        /** {@code 1:1}, {@code n:1}, {@code 1:n} or {@code 1:0}. */
        public String cardinality() {
            return cardinality;
        }

        /** The status a pass-through row gets ({@code null} for 1:1, which is morphed). */
        public String passthroughStatus() {
            return status;
        }
    }

    /**
     * The fate of one detailed feature.
     *
     * @param generalized the b it went to (for 1:1, n:1, collapsed), or {@code null}
     * @param matchId the text for the output's {@code match} column: b's id (ids joined by {@code ;} for 1:n),
     *     empty for deleted
     */
    public record Match(Feature detailed, Kind kind, Feature generalized, String matchId) {
        public Match {
            Objects.requireNonNull(detailed, "detailed");
            Objects.requireNonNull(kind, "kind");
            matchId = matchId == null ? "" : matchId;
        }
    }

    /**
     * All matches in detailed order and the counts. {@code onlyInB} counts the b features no a went to (0:1);
     * {@code merged} counts a features (not b features) in n:1 groups, {@code mergedTargets} the b features.
     */
    public record Result(List<Match> matches, int oneToOne, int merged, int mergedTargets, int split,
            int collapsed, int deleted, int onlyInB) {
        public Result {
            matches = List.copyOf(matches);
        }

        /** One line for the user: the counts by cardinality. */
        public String summary() {
            return matches.size() + " detailed features: 1:1 " + oneToOne + ", n:1 (merged in b) " + merged
                    + " into " + mergedTargets + ", " + (split > 0 ? "1:n (split in b) " + split + ", " : "")
                    + "1:0 " + (collapsed + deleted) + " (" + deleted + " deleted in b, " + collapsed
                    + " collapsed to points or lines), 0:1 (only in b) " + onlyInB;
        }
    }

    private LayerMatcher() {
    }

    /** Pairs by largest overlap; see the class doc. */
    public static Result byOverlap(Layer detailed, Layer generalized) {
        List<Feature> bs = generalized.features();
        STRtree areas = new STRtree();
        STRtree others = new STRtree();
        for (int j = 0; j < bs.size(); j++) {
            Geometry g = bs.get(j).geometry();
            if (g == null || g.isEmpty()) {
                continue;
            }
            (g instanceof Polygonal ? areas : others).insert(g.getEnvelopeInternal(), j);
        }
        List<Feature> as = detailed.features();
        int[] chosen = new int[as.size()];
        int[] collapsedTo = new int[as.size()];
        int[] choosers = new int[bs.size()];
        boolean[] touchedPoint = new boolean[bs.size()];
        for (int i = 0; i < as.size(); i++) {
            chosen[i] = -1;
            collapsedTo[i] = -1;
            Geometry a = as.get(i).geometry();
            if (a == null || a.isEmpty()) {
                continue;
            }
            PreparedGeometry pa = PreparedGeometryFactory.prepare(a);
            double best = 0;
            for (Object o : areas.query(a.getEnvelopeInternal())) {
                int j = (Integer) o;
                Geometry b = bs.get(j).geometry();
                if (!pa.intersects(b)) {
                    continue;
                }
                double area = overlapArea(a, b);
                if (area > best || (area == best && area > 0 && j < chosen[i])) {
                    best = area;
                    chosen[i] = j;
                }
            }
            if (chosen[i] >= 0) {
                choosers[chosen[i]]++;
                continue;
            }
            for (Object o : others.query(a.getEnvelopeInternal())) {
                int j = (Integer) o;
                if (pa.intersects(bs.get(j).geometry()) && (collapsedTo[i] < 0 || j < collapsedTo[i])) {
                    collapsedTo[i] = j;
                }
            }
            if (collapsedTo[i] >= 0) {
                touchedPoint[collapsedTo[i]] = true;
            }
        }
        List<Match> matches = new ArrayList<>(as.size());
        int one = 0;
        int merged = 0;
        int collapsed = 0;
        int deleted = 0;
        for (int i = 0; i < as.size(); i++) {
            Feature a = as.get(i);
            if (chosen[i] >= 0) {
                Feature b = bs.get(chosen[i]);
                if (choosers[chosen[i]] == 1) {
                    matches.add(new Match(a, Kind.ONE_TO_ONE, b, b.id()));
                    one++;
                } else {
                    matches.add(new Match(a, Kind.MERGED, b, b.id()));
                    merged++;
                }
            } else if (collapsedTo[i] >= 0) {
                Feature b = bs.get(collapsedTo[i]);
                matches.add(new Match(a, Kind.COLLAPSED, b, b.id()));
                collapsed++;
            } else {
                matches.add(new Match(a, Kind.DELETED, null, ""));
                deleted++;
            }
        }
        int targets = 0;
        int onlyInB = 0;
        for (int j = 0; j < bs.size(); j++) {
            if (choosers[j] > 1) {
                targets++;
            } else if (choosers[j] == 0 && !touchedPoint[j]) {
                onlyInB++;
            }
        }
        return new Result(matches, one, merged, targets, 0, collapsed, deleted, onlyInB);
    }

    /**
     * The intersection area, with OverlayNG's robust noding (JTS's {@code OverlayNGRobust} falls back through
     * snapping strategies before it gives up). Invalid input can still fail: then the inputs are cleaned with
     * {@code buffer(0)} once; if that fails too the overlap counts as zero.
     */
    static double overlapArea(Geometry a, Geometry b) {
        try {
            return OverlayNGRobust.overlay(a, b, OverlayNG.INTERSECTION).getArea();
        } catch (RuntimeException e) {
            try {
                return OverlayNGRobust.overlay(a.buffer(0), b.buffer(0), OverlayNG.INTERSECTION).getArea();
            } catch (RuntimeException e2) {
                return 0;
            }
        }
    }

    /**
     * Pairs by equal attribute text; see the class doc.
     *
     * @param detailedAttribute the key column of the detailed layer
     * @param generalizedAttribute the key column of the generalized layer
     * @throws IllegalArgumentException if a layer has no such column (the message names it and the columns
     *     there are)
     */
    public static Result byAttribute(Layer detailed, String detailedAttribute, Layer generalized,
            String generalizedAttribute) {
        checkColumn(detailed, detailedAttribute);
        checkColumn(generalized, generalizedAttribute);
        Map<String, List<Feature>> byKey = new LinkedHashMap<>();
        for (Feature b : generalized.features()) {
            String key = Values.text(b.attribute(generalizedAttribute));
            if (!key.isEmpty()) {
                byKey.computeIfAbsent(key, k -> new ArrayList<>()).add(b);
            }
        }
        Map<String, Integer> choosers = new HashMap<>();
        for (Feature a : detailed.features()) {
            String key = Values.text(a.attribute(detailedAttribute));
            if (!key.isEmpty() && byKey.containsKey(key)) {
                choosers.merge(key, 1, Integer::sum);
            }
        }
        List<Match> matches = new ArrayList<>();
        int one = 0;
        int merged = 0;
        int split = 0;
        int collapsed = 0;
        int deleted = 0;
        for (Feature a : detailed.features()) {
            String key = Values.text(a.attribute(detailedAttribute));
            List<Feature> targets = key.isEmpty() ? null : byKey.get(key);
            if (targets == null) {
                matches.add(new Match(a, Kind.DELETED, null, ""));
                deleted++;
            } else if (targets.size() > 1) {
                StringBuilder ids = new StringBuilder();
                for (Feature b : targets) {
                    ids.append(ids.length() == 0 ? "" : ";").append(b.id());
                }
                matches.add(new Match(a, Kind.SPLIT, null, ids.toString()));
                split++;
            } else {
                Feature b = targets.get(0);
                if (b.geometry() != null && !b.geometry().isEmpty() && !(b.geometry() instanceof Polygonal)) {
                    matches.add(new Match(a, Kind.COLLAPSED, b, b.id()));
                    collapsed++;
                } else if (choosers.get(key) == 1) {
                    matches.add(new Match(a, Kind.ONE_TO_ONE, b, b.id()));
                    one++;
                } else {
                    matches.add(new Match(a, Kind.MERGED, b, b.id()));
                    merged++;
                }
            }
        }
        int targets = 0;
        int onlyInB = 0;
        for (Map.Entry<String, List<Feature>> e : byKey.entrySet()) {
            int n = choosers.getOrDefault(e.getKey(), 0);
            if (n == 0) {
                onlyInB += e.getValue().size();
            } else if (n > 1 && e.getValue().size() == 1) {
                targets++;
            }
        }
        for (Feature b : generalized.features()) {
            if (Values.text(b.attribute(generalizedAttribute)).isEmpty()) {
                onlyInB++;
            }
        }
        return new Result(matches, one, merged, targets, split, collapsed, deleted, onlyInB);
    }

    private static void checkColumn(Layer layer, String name) {
        if (layer.column(name) == null) {
            List<String> names = new ArrayList<>();
            layer.columns().forEach(c -> names.add(c.name()));
            throw new IllegalArgumentException("layer " + layer.name() + " has no attribute '" + name
                    + "' (it has: " + (names.isEmpty() ? "none" : String.join(", ", names)) + ")");
        }
    }
}
