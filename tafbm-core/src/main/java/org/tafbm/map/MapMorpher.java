package org.tafbm.map;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.locationtech.jts.algorithm.MinimumAreaRectangle;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.Polygonal;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.tafbm.morph.MorphInputException;
import org.tafbm.morph.MorphPlan;

/**
 * Morphs a whole detailed building map into its generalized map, whatever became of each building: the map-level
 * plan beside the pair plan.
 *
 * <pre>{@code
 * MapMatching relations = MapMatcher.byOverlap(detailed, generalized);        // or MapMatcher.byKey(...)
 * MapPlan plan = new MapMorpher(MapOptions.defaults()).plan(detailed, generalized, relations);   // once
 * List<MorphedFeature> drawn = plan.evaluateAtScale(30_000);                   // per map request
 * }</pre>
 *
 * <h2>Each relation</h2>
 * <ul>
 *   <li><b>1:1</b>: the pair morph ({@link MapOptions#strategy()}, TAFBM by default). Where it needs one of its
 *       per-g fallbacks at any of 9 plan-time probes (g = 0.1 … 0.9; on the bundled map one pair, 417551080,
 *       whose courtyard is open in one scale and closed in the other through a bent corridor the pair morph's
 *       straight gate slit cannot follow: {@code hole-shrunk}), the pair is drawn by grow and clip instead
 *       (continuous through the topology change, exact, valid, right angles kept where both ends are parallel and
 *       rectilinear) and reported as {@code fallback:grow-clip}.</li>
 *   <li><b>n:1</b> and <b>1:n</b>: grow and clip between the union of one side and the other (see
 *       {@code GrowClipFeature}): the members grow together into their block, drawn as one feature. A courtyard
 *       with several gates (buildings around a yard with gaps between them, generalized into one block with
 *       the yard as its hole) is such a group: the gates close one after the other and the yard, never filled
 *       in, becomes the block's hole once, when the last one closes.</li>
 *   <li><b>1:0 deletion</b> follows legibility: a building of ground area A is legible at 1:M while
 *       A ≥ a_min·M² ({@link MapOptions#minAreaMm2()}), so it goes at L = √(A / a_min) when
 *       2 T_a ≤ L &lt; T_b; those already illegible near T_a (L &lt; 2 T_a) are spread over (T_a, 2 T_a)
 *       smallest first, V = T_a + L/2. It shrinks about a point inside it over a fifth of
 *       {@link MapOptions#fadeWindow()} w in g and is gone at V (it is then about a_min on paper). Buildings still
 *       legible at T_b (L ≥ T_b: deleted by the generalization for density) go smallest first over the whole
 *       range: gone at g = (1 − w)·T_b / L, shrinking over the whole window w above it. Each rule is the
 *       feature's own (no ranking over the map), so every tile of a web map, and tafbm:Morph, agree.</li>
   <li><b>collapse</b>: the footprint morphs (pair morph) into the marker's square on the ground at 1:T_b
 *       ({@link MapOptions#markerSide()}), centred on the point and turned by its azimuth
 *       ({@link MapFeature#withAzimuth}) or else by the building's main direction (its minimum-area rectangle's
 *       longer side); at g = 0 it is the point.</li>
 *   <li><b>0:1 appearance</b> mirrors a density deletion: it grows from a point inside it over g ∈ [0, w] (a 0:1
 *       point: its marker square, then the point at g = 0).</li>
 * </ul>
 *
 * <h2>Promises</h2>
 * Ends exact (g = 1 every detailed feature once with its own geometry, g = 0 the generalized layer); every drawn
 * geometry is valid; a feature leaves or enters the map only at 1% of its area. Relations whose features are not
 * in the lists are an IllegalArgumentException naming them. A pair the pair morph rejects (invalid input, ...)
 * is morphed by the fallback {@link FeaturePlan} describes, and reported. Inputs are not modified.
 *
 * <h2>Known limits</h2>
 * The map morph adds no overlap between features where the two end maps have none, except that growing n:1
 * members, collapsing buildings' squares and 1:1 morphs can reach into a neighbour that the other end map does
 * not have there (measured on the bundled map by the tests). Coordinates must be metric (metres): the legibility
 * and marker sizes are in metres on the ground. A footprint stored as a MultiPolygon of several parts (a courtyard
 * with two gates drawn as one feature) is refused by the pair morph ({@code multipart-detailed}): as a 1:1
 * relation it is drawn by the swap fallback and reported; given as its parts it is an n:1 group and morphs. In an
 * n:1 group, a gap narrower at its mouth than inside is sealed at the mouth first and is a hole until it has
 * filled in, so the hole count can change back and forth (see {@code GrowClipFeature}).
 */
public final class MapMorpher {
    /** Multiple of T_a below which buildings already illegible at T_a are spread out, smallest first. */
    static final double EARLY_SHARE = 2;
    /** Probes of a 1:1 pair morph at plan time: 1/10 apart. */
    static final int PROBES = 10;
    /** The status of a 1:1 pair drawn by grow and clip because the pair morph needed a fallback. */
    static final String REGION_FALLBACK = "fallback:grow-clip";

    private final MapOptions options;

    /** A map morpher with {@link MapOptions#defaults()}. */
    public MapMorpher() {
        this(MapOptions.defaults());
    }

    /** @throws NullPointerException if options is null */
    public MapMorpher(MapOptions options) {
        this.options = Objects.requireNonNull(options, "options");
    }

    /** The whole map with defaults, related by largest overlap. */
    public static MapPlan morph(List<MapFeature> detailed, List<MapFeature> generalized) {
        return new MapMorpher().plan(detailed, generalized, MapMatcher.byOverlap(detailed, generalized));
    }

    public MapOptions options() {
        return options;
    }

    /**
     * The plan of a whole map.
     *
     * @throws IllegalArgumentException if a relation names an id that is not in its list
     */
    public MapPlan plan(List<MapFeature> detailed, List<MapFeature> generalized, MapMatching matching) {
        Map<String, MapFeature> as = byId(detailed);
        Map<String, MapFeature> bs = byId(generalized);
        List<FeaturePlan> plans = new ArrayList<>(matching.relations().size());
        for (MapRelation r : matching.relations()) {
            plans.add(planFeature(r, lookUp(r.detailedIds(), as, "detailed"),
                    lookUp(r.generalizedIds(), bs, "generalized")));
        }
        return new MapPlan(plans, matching, options);
    }

    static Map<String, MapFeature> byId(List<MapFeature> features) {
        Map<String, MapFeature> out = new HashMap<>(features.size() * 2);
        for (MapFeature f : features) {
            out.putIfAbsent(f.id(), f);
        }
        return out;
    }

    static List<MapFeature> lookUp(List<String> ids, Map<String, MapFeature> features, String side) {
        List<MapFeature> out = new ArrayList<>(ids.size());
        for (String id : ids) {
            MapFeature f = features.get(id);
            if (f == null) {
                throw new IllegalArgumentException("the relations name " + side + " feature " + id
                        + ", which is not in the " + side + " features");
            }
            out.add(f);
        }
        return out;
    }

    /**
     * The plan of one map feature from its own features only (what tafbm:Morph needs per group): the same
     * relation and features give the same plan whatever else is on the map.
     *
     * @param detailed the relation's detailed features, in its order (their geometries polygonal)
     * @param generalized its generalized features (polygonal, or one point for a collapse or a 0:1 point)
     * @throws IllegalArgumentException if the features do not fit the relation (count, geometry type, emptiness)
     */
    public FeaturePlan planFeature(MapRelation relation, List<MapFeature> detailed, List<MapFeature> generalized) {
        Objects.requireNonNull(relation, "relation");
        checkFeatures(relation, detailed, generalized);
        return switch (relation.relation()) {
            case ONE_TO_ONE -> pair(relation, detailed.get(0).geometry(), generalized.get(0).geometry(), null);
            case COLLAPSE -> collapse(relation, detailed.get(0), generalized.get(0));
            case AGGREGATION -> new GrowClipFeature(relation, union(detailed), generalized.get(0).geometry().copy(),
                    "ok");
            case SPLIT -> new GrowClipFeature(relation, detailed.get(0).geometry().copy(), union(generalized), "ok");
            case DELETION -> deletion(relation, detailed.get(0).geometry().copy(), "ok");
            case APPEARANCE -> appearance(relation, generalized.get(0), "ok");
        };
    }

    static void checkFeatures(MapRelation r, List<MapFeature> detailed, List<MapFeature> generalized) {
        if (detailed.size() != r.detailedIds().size() || generalized.size() != r.generalizedIds().size()) {
            throw new IllegalArgumentException(r.relation().code() + " " + r.detailedKey() + "/"
                    + r.generalizedKey() + ": got " + detailed.size() + " detailed and " + generalized.size()
                    + " generalized features");
        }
        for (MapFeature f : detailed) {
            if (f.isEmpty() || !(f.geometry() instanceof Polygonal)) {
                throw new IllegalArgumentException("detailed feature " + f.id() + " of " + r.relation().code()
                        + ": not a non-empty polygon");
            }
        }
        boolean point = r.relation() == Relation.COLLAPSE || r.relation() == Relation.APPEARANCE;
        for (MapFeature f : generalized) {
            boolean polygon = f.geometry() instanceof Polygonal;
            if (f.isEmpty() || !(polygon || point && f.geometry() instanceof Point)) {
                throw new IllegalArgumentException("generalized feature " + f.id() + " of " + r.relation().code()
                        + ": not a non-empty " + (point ? "polygon or point" : "polygon"));
            }
        }
    }

    private FeaturePlan pair(MapRelation relation, Geometry a, Geometry b, Point point) {
        try {
            MorphPlan plan = options.strategy().plan(a, b);
            if (point == null && fallsBack(plan)) {
                return new GrowClipFeature(relation, a.copy(), b.copy(), REGION_FALLBACK);
            }
            return new PairFeature(relation, plan, point);
        } catch (MorphInputException e) {
            String status = "fallback:" + e.reason();
            double w = window();
            return new SwapFeature(relation, new FadeFeature(relation, a.copy(), null, 0.5, 0.5 + w, status),
                    new FadeFeature(relation, b.copy(), point, 0.5, 0.5 - w, status), status);
        }
    }

    /** Whether the pair morph needs a per-g fallback at any of the probes g = 0.1, 0.2, …, 0.9. */
    private static boolean fallsBack(MorphPlan plan) {
        for (int k = 1; k < PROBES; k++) {
            if (plan.evaluate(k / (double) PROBES).isFallback()) {
                return true;
            }
        }
        return false;
    }

    private FeaturePlan collapse(MapRelation relation, MapFeature building, MapFeature marker) {
        Point p = (Point) marker.geometry();
        double turn = Double.isNaN(marker.azimuth()) ? mainDirection(building.geometry())
                : Math.toRadians(90 - marker.azimuth());
        return pair(relation, building.geometry(), square(p.getCoordinate(), options.markerSide(), turn), p);
    }

    private FeaturePlan deletion(MapRelation relation, Geometry shape, String status) {
        double legible = legibleUpTo(shape.getArea());
        double tb = options.scales().generalizedScale();
        if (legible >= tb) {
            // deleted for density, still legible at T_b: smallest first, over the whole window
            double gone = (1 - window()) * tb / legible;
            return new FadeFeature(relation, shape, null, gone, gone + window(), status);
        }
        // deleted for legibility: about a_min on paper when it goes, so a short window is enough
        double gone = Math.min(options.scales().g(vanishingScale(legible)), 1 - 1e-9);
        return new FadeFeature(relation, shape, null, gone, Math.min(1, gone + window() / 5), status);
    }

    private FeaturePlan appearance(MapRelation relation, MapFeature f, String status) {
        Geometry g = f.geometry();
        if (g instanceof Point p) {
            Polygon sq = square(p.getCoordinate(), options.markerSide(),
                    Double.isNaN(f.azimuth()) ? 0 : Math.toRadians(90 - f.azimuth()));
            return new FadeFeature(relation, sq, (Point) p.copy(), window(), 0, status);
        }
        return new FadeFeature(relation, g.copy(), null, window(), 0, status);
    }

    private double window() {
        return options.fadeWindow();
    }

    /** L = √(A / a_min): the largest scale denominator at which a building of ground area A is legible. */
    double legibleUpTo(double area) {
        return Math.sqrt(area / (options.minAreaMm2() * 1e-6));
    }

    /**
     * The scale at which a building deleted for legibility (L &lt; T_b) leaves the map: L itself, except that
     * L &lt; 2 T_a (already illegible near T_a) is spread over (T_a, 2 T_a) smallest first, V = T_a + L/2.
     * Monotone and continuous in L.
     */
    double vanishingScale(double legible) {
        double ta = options.scales().detailedScale();
        return legible < EARLY_SHARE * ta ? ta + (EARLY_SHARE - 1) / EARLY_SHARE * legible : legible;
    }

    /** The direction (radians from east) of the longer side of the minimum-area rectangle. */
    static double mainDirection(Geometry g) {
        Geometry r = MinimumAreaRectangle.getMinimumRectangle(g);
        Coordinate[] c = r.getCoordinates();
        if (c.length < 4) {
            return 0;
        }
        double l1 = c[0].distance(c[1]);
        double l2 = c[1].distance(c[2]);
        Coordinate p = l1 >= l2 ? c[0] : c[1];
        Coordinate q = l1 >= l2 ? c[1] : c[2];
        return Math.atan2(q.y - p.y, q.x - p.x);
    }

    /** A square of this side centred on c, turned by the angle (radians), counter-clockwise. */
    static Polygon square(Coordinate c, double side, double angle) {
        double h = side / 2;
        double cos = Math.cos(angle) * h;
        double sin = Math.sin(angle) * h;
        Coordinate[] ring = {
            new Coordinate(c.x + cos - sin, c.y + sin + cos), new Coordinate(c.x - cos - sin, c.y - sin + cos),
            new Coordinate(c.x - cos + sin, c.y - sin - cos), new Coordinate(c.x + cos + sin, c.y + sin - cos),
            null};
        ring[4] = ring[0].copy();
        return GrowClipFeature.FACTORY.createPolygon(ring);
    }

    static Geometry union(List<MapFeature> parts) {
        List<Geometry> gs = new ArrayList<>(parts.size());
        for (MapFeature f : parts) {
            gs.add(f.geometry());
        }
        return GrowClipFeature.polygonal(OverlayNGRobust.union(GrowClipFeature.FACTORY.buildGeometry(gs)));
    }
}
