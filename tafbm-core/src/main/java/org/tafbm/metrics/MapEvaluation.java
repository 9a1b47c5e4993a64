package org.tafbm.metrics;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.EnumMap;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import org.locationtech.jts.algorithm.MinimumAreaRectangle;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.Polygonal;
import org.locationtech.jts.index.strtree.STRtree;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.tafbm.map.FeaturePlan;
import org.tafbm.map.MapFeature;
import org.tafbm.map.MapPlan;
import org.tafbm.map.MapRelation;
import org.tafbm.map.MorphedFeature;
import org.tafbm.map.Relation;

/**
 * What a whole-map morph does to the map, measured at a list of g: the report of {@code tafbm eval} over two
 * layers and the figures the whole-map tests assert. The measures follow the whole-map contract (and the
 * independent checker the project is held to):
 *
 * <ul>
 *   <li><b>ends</b>: at g = 1 each detailed feature drawn once, with its own geometry (an n:1 group: the union
 *       of its members), within {@link #END_TOLERANCE}; at g = 0 each generalized feature once, exactly.</li>
 *   <li><b>pops</b>: a feature drawn at one g and not at its neighbour while larger than 5% of its end's area,
 *       1 m² and 0.5 mm² on paper at that g's scale.</li>
 *   <li><b>steps</b>: per feature between neighbouring g, the boundary Hausdorff distance ({@link MorphJump})
 *       over Δg·H(its two ends) for 1:1; for n:1 the symmetric difference area over Δg·area(U Δ B) (a gap that
 *       closes moves the outline far while the drawn area hardly changes).</li>
 *   <li><b>area step</b>: the area of the symmetric difference of the drawn map (union of all drawn polygons)
 *       between neighbouring g, over Δg times that between g = 1 and g = 0. At g = 0 collapsed buildings count
 *       as the marker squares they morphed into (drawn by the style at their points).</li>
 *   <li><b>rectilinear n:1</b>: the share of intermediate outlines of n:1 groups whose members and block are
 *       rectilinear (corners within 1°) and parallel (main directions within 2°) that are rectilinear within
 *       2° (sides under 5 cm ignored).</li>
 *   <li><b>overlap</b>: the area where different drawn features overlap, beyond the larger of the two end maps'
 *       overlap, over the drawn area at g = 1.</li>
 * </ul>
 * The result is an immutable value; measuring evaluates the plan at every g (the cost of a report, not of a
 * renderer).
 */
public final class MapEvaluation {
    /** How far an end may be from the input (Hausdorff, map units). */
    public static final double END_TOLERANCE = 0.002;
    private static final GeometryFactory FACTORY = new GeometryFactory();
    private static final Rectilinearity INPUT_RECT = Rectilinearity.of(1.0, 0.05);
    private static final Rectilinearity MID_RECT = Rectilinearity.of(2.0, 0.05);

    /**
     * The figures at one g.
     *
     * @param drawn features drawn, per relation
     * @param areaStep drawn-area change to the next g over Δg × the whole change (NaN at the last g)
     * @param overlapExcess overlap beyond the ends over the drawn area at g = 1
     */
    public record Row(double g, double scale, Map<Relation, Integer> drawn, int invalid, int fallbacks,
            double drawnArea, double areaStep, double overlapExcess) {
        public Row {
            drawn = Map.copyOf(drawn);
        }

        /** All features drawn at this g. */
        public int total() {
            return drawn.values().stream().mapToInt(Integer::intValue).sum();
        }
    }

    private final List<Row> rows;
    private final int endsChecked;
    private final int endMisses;
    private final int pops;
    private final List<String> popExamples;
    private final int steps;
    private final int jumps;
    private final double maxStep;
    private final String maxStepFeature;
    private final double maxAreaStep;
    private final int rectilinearChecked;
    private final int rectilinearKept;
    private final double maxOverlapExcess;

    private MapEvaluation(Builder b) {
        this.rows = List.copyOf(b.rows);
        this.endsChecked = b.endsChecked;
        this.endMisses = b.endMisses;
        this.pops = b.pops;
        this.popExamples = List.copyOf(b.popExamples);
        this.steps = b.steps;
        this.jumps = b.jumps;
        this.maxStep = b.maxStep;
        this.maxStepFeature = b.maxStepFeature;
        this.maxAreaStep = b.rows.stream().mapToDouble(Row::areaStep).filter(v -> !Double.isNaN(v)).max().orElse(0);
        this.rectilinearChecked = b.rectChecked;
        this.rectilinearKept = b.rectKept;
        this.maxOverlapExcess = b.rows.stream().mapToDouble(Row::overlapExcess).max().orElse(0);
    }

    /**
     * Evaluates the plan at each g (sorted, duplicates removed) and measures it.
     *
     * @param detailed the detailed features the plan was made from (for the ends and the references)
     * @param generalized the generalized features
     * @throws IllegalArgumentException if no g is given or one is outside [0, 1]
     */
    public static MapEvaluation of(MapPlan plan, List<MapFeature> detailed, List<MapFeature> generalized,
            double... gs) {
        Objects.requireNonNull(plan, "plan");
        double[] sorted = Arrays.stream(gs).map(FeaturePlan::checkG).sorted().distinct().toArray();
        if (sorted.length == 0) {
            throw new IllegalArgumentException("no g to evaluate at");
        }
        return new Builder(plan, detailed, generalized, sorted).run();
    }

    public List<Row> rows() {
        return rows;
    }

    /** Ends compared (detailed features at g = 1 plus generalized features at g = 0, where those g were given). */
    public int endsChecked() {
        return endsChecked;
    }

    /** Ends that are missing, repeated or not the input. */
    public int endMisses() {
        return endMisses;
    }

    public int pops() {
        return pops;
    }

    /** Up to five pops, as "relation ids between g and g". */
    public List<String> popExamples() {
        return popExamples;
    }

    /** Feature steps measured (1:1 and n:1 features drawn at both neighbouring g). */
    public int steps() {
        return steps;
    }

    /**
     * Feature steps that jump: for 1:1 a Hausdorff step beyond ¼ of the ends' distance + Δg + 5 cm, for n:1 a
     * symmetric difference beyond 5·Δg·area(U Δ B) + 1 m².
     */
    public int jumps() {
        return jumps;
    }

    /**
     * The largest feature step relative to Δg × its ends' difference (see the class doc), over the features whose
     * ends' difference (a Hausdorff distance for 1:1, a symmetric difference area for n:1) exceeds
     * {@link #END_TOLERANCE}.
     */
    public double maxStep() {
        return maxStep;
    }

    /** Which feature took {@link #maxStep()}. */
    public String maxStepFeature() {
        return maxStepFeature;
    }

    /** The largest drawn-area step relative to Δg × the whole change. */
    public double maxAreaStep() {
        return maxAreaStep;
    }

    /** Intermediate outlines of rectilinear, parallel n:1 groups measured. */
    public int rectilinearChecked() {
        return rectilinearChecked;
    }

    /** The share of those that are rectilinear (NaN when none were measured). */
    public double rectilinearShare() {
        return rectilinearChecked == 0 ? Double.NaN : rectilinearKept / (double) rectilinearChecked;
    }

    /** The largest overlap beyond the ends, over the drawn area at g = 1. */
    public double maxOverlapExcess() {
        return maxOverlapExcess;
    }

    /** The report as a text table, one column per g, and a summary line. */
    public String table() {
        StringBuilder s = new StringBuilder();
        line(s, "g", r -> String.format(Locale.ROOT, "%.2f", r.g()));
        line(s, "1/T", r -> String.format(Locale.ROOT, "%,.0f", r.scale()));
        for (Relation rel : Relation.values()) {
            if (rows.stream().anyMatch(r -> r.drawn().getOrDefault(rel, 0) > 0)) {
                line(s, "drawn " + rel.code(), r -> Integer.toString(r.drawn().getOrDefault(rel, 0)));
            }
        }
        line(s, "drawn", r -> Integer.toString(r.total()));
        line(s, "invalid", r -> Integer.toString(r.invalid()));
        line(s, "fallbacks", r -> Integer.toString(r.fallbacks()));
        line(s, "area_step", r -> Double.isNaN(r.areaStep()) ? "-" : String.format(Locale.ROOT, "%.2f", r.areaStep()));
        line(s, "overlap+", r -> String.format(Locale.ROOT, "%.4f", r.overlapExcess()));
        s.append(String.format(Locale.ROOT, "ends %d of %d exact; pops %d; jumps %d of %d feature steps "
                + "(largest %.2f x: %s); largest area step %.2f x; rectilinear n:1 %.3f (of %d); "
                + "overlap beyond the ends at most %.4f of the drawn area%n",
                endsChecked - endMisses, endsChecked, pops, jumps, steps, maxStep, maxStepFeature, maxAreaStep,
                rectilinearShare(), rectilinearChecked, maxOverlapExcess));
        return s.toString();
    }

    private void line(StringBuilder s, String label, java.util.function.Function<Row, String> cell) {
        s.append(String.format(Locale.ROOT, "%-16s", label));
        for (Row r : rows) {
            s.append(String.format(Locale.ROOT, " %9s", cell.apply(r)));
        }
        s.append(System.lineSeparator());
    }

    /** The measuring, in one pass over the g values. */
    private static final class Builder {
        private final MapPlan plan;
        private final Map<String, Geometry> detailed = new HashMap<>();
        private final Map<String, Geometry> generalized = new HashMap<>();
        private final double[] gs;
        private final List<Row> rows = new ArrayList<>();
        private final List<String> popExamples = new ArrayList<>();
        private int endsChecked;
        private int endMisses;
        private int pops;
        private int steps;
        private int jumps;
        private double maxStep;
        private String maxStepFeature = "-";
        private int rectChecked;
        private int rectKept;

        Builder(MapPlan plan, List<MapFeature> detailed, List<MapFeature> generalized, double[] gs) {
            this.plan = plan;
            detailed.forEach(f -> this.detailed.putIfAbsent(f.id(), f.geometry()));
            generalized.forEach(f -> this.generalized.putIfAbsent(f.id(), f.geometry()));
            this.gs = gs;
        }

        MapEvaluation run() {
            List<FeaturePlan> features = plan.features();
            Geometry[][] drawn = new Geometry[gs.length][features.size()];
            String[][] status = new String[gs.length][features.size()];
            for (int k = 0; k < gs.length; k++) {
                for (int i = 0; i < features.size(); i++) {
                    MorphedFeature m = features.get(i).evaluate(gs[k]).orElse(null);
                    drawn[k][i] = m == null ? null : m.geometry();
                    status[k][i] = m == null ? null : m.status();
                }
            }
            ends(features, drawn);
            perFeature(features, drawn);
            mapWide(features, drawn, status);
            return new MapEvaluation(this);
        }

        private Geometry reference(MapRelation r, boolean detailedSide) {
            List<String> ids = detailedSide ? r.detailedIds() : r.generalizedIds();
            Map<String, Geometry> from = detailedSide ? detailed : generalized;
            if (ids.isEmpty()) {
                return null;
            }
            List<Geometry> parts = new ArrayList<>();
            ids.forEach(id -> parts.add(from.get(id)));
            return parts.size() == 1 ? parts.get(0) : OverlayNGRobust.union(FACTORY.buildGeometry(parts));
        }

        private void ends(List<FeaturePlan> features, Geometry[][] drawn) {
            for (int k : new int[] {gs.length - 1, 0}) {
                boolean atOne = gs[k] == 1;
                if (!atOne && gs[k] != 0) {
                    continue;
                }
                for (int i = 0; i < features.size(); i++) {
                    Geometry ref = reference(features.get(i).relation(), atOne);
                    if (ref == null) {
                        if (drawn[k][i] != null) {
                            endMisses++; // something drawn where that end map has nothing
                        }
                        continue;
                    }
                    endsChecked++;
                    if (drawn[k][i] == null || MorphJump.hausdorff(drawn[k][i], ref) > END_TOLERANCE
                            || !drawn[k][i].getGeometryType().equals(ref.getGeometryType()) && !atOne) {
                        endMisses++;
                    }
                }
                if (gs.length == 1) {
                    break;
                }
            }
        }

        private void perFeature(List<FeaturePlan> features, Geometry[][] drawn) {
            for (int i = 0; i < features.size(); i++) {
                MapRelation r = features.get(i).relation();
                Geometry a = reference(r, true);
                Geometry b = reference(r, false);
                double endArea = a instanceof Polygonal ? a.getArea() : b instanceof Polygonal ? b.getArea() : 0;
                boolean area = r.relation() == Relation.AGGREGATION || r.relation() == Relation.SPLIT;
                boolean measured = a instanceof Polygonal && b instanceof Polygonal;
                double ends = !measured ? 0 : area ? symDiff(a, b) : MorphJump.hausdorff(a, b);
                boolean rect = r.relation() == Relation.AGGREGATION && rectilinearGroup(r, b);
                for (int k = 0; k + 1 < gs.length; k++) {
                    Geometry m0 = drawn[k][i];
                    Geometry m1 = drawn[k + 1][i];
                    if ((m0 == null) != (m1 == null)) {
                        pop(r, m0 != null ? m0 : m1, m0 != null ? k : k + 1, endArea);
                    } else if (m0 instanceof Polygonal && m1 instanceof Polygonal && measured && ends > 0) {
                        steps++;
                        double d = area ? symDiff(m0, m1) : MorphJump.hausdorff(m0, m1);
                        double dg = gs[k + 1] - gs[k];
                        double rel = d / (dg * ends);
                        // a jump: beyond a quarter of the ends' distance plus a centimetre-scale slack per step
                        // (n:1: beyond 5 x the even rate of area change plus 1 m²), the contract's rule
                        jumps += (area ? d > 5 * dg * ends + 1 : d > 0.25 * ends + dg + 0.05) ? 1 : 0;
                        // ends closer than the end tolerance (the same building at both scales) are not ranked:
                        // a rounding-size step over a distance of nothing is no jump (it was "655 x" on the map)
                        if (ends > END_TOLERANCE && rel > maxStep) {
                            maxStep = rel;
                            maxStepFeature = r.relation().code() + " " + r.detailedKey() + "/" + r.generalizedKey();
                        }
                    }
                }
                if (rect) {
                    for (int k = 0; k < gs.length; k++) {
                        if (gs[k] > 0 && gs[k] < 1 && drawn[k][i] instanceof Polygonal) {
                            rectChecked++;
                            rectKept += rectilinear(drawn[k][i], MID_RECT) ? 1 : 0;
                        }
                    }
                }
            }
        }

        private void pop(MapRelation r, Geometry last, int k, double endArea) {
            double scale = plan.options().scales().scaleDenominator(gs[k]);
            double limit = Math.max(Math.max(0.05 * endArea, 1.0), 0.5e-6 * scale * scale);
            if (last instanceof Polygonal && last.getArea() > limit) {
                pops++;
                if (popExamples.size() < 5) {
                    popExamples.add(r.relation().code() + " " + r.detailedKey() + "/" + r.generalizedKey()
                            + " at g " + gs[k]);
                }
            }
        }

        private boolean rectilinearGroup(MapRelation r, Geometry block) {
            List<Double> dirs = new ArrayList<>();
            for (String id : r.detailedIds()) {
                Geometry m = detailed.get(id);
                if (!rectilinear(m, INPUT_RECT)) {
                    return false;
                }
                dirs.add(mainDirection(m));
            }
            if (!rectilinear(block, INPUT_RECT)) {
                return false;
            }
            dirs.add(mainDirection(block));
            for (double d : dirs) {
                double diff = Math.abs(d - dirs.get(0)) % 90;
                if (Math.min(diff, 90 - diff) > 2.0) {
                    return false;
                }
            }
            return true;
        }

        private void mapWide(List<FeaturePlan> features, Geometry[][] drawn, String[][] status) {
            Geometry[] union = new Geometry[gs.length];
            double[] overlap = new double[gs.length];
            List<Geometry> markers = new ArrayList<>();
            if (gs.length > 1 && gs[0] == 0) {
                for (int i = 0; i < features.size(); i++) {
                    boolean collapse = features.get(i).relation().relation() == Relation.COLLAPSE;
                    if (collapse && drawn[1][i] instanceof Polygonal) {
                        markers.add(drawn[1][i]);
                    }
                }
            }
            for (int k = 0; k < gs.length; k++) {
                List<Geometry> polys = new ArrayList<>();
                for (Geometry g : drawn[k]) {
                    if (g instanceof Polygonal) {
                        polys.add(g);
                    }
                }
                if (k == 0 && gs[0] == 0) {
                    polys.addAll(markers);
                }
                union[k] = OverlayNGRobust.union(FACTORY.buildGeometry(polys));
                overlap[k] = overlapArea(polys);
            }
            double total = symDiff(union[gs.length - 1], union[0]);
            double endsOverlap = Math.max(overlap[0], overlap[gs.length - 1]);
            double areaAtOne = Math.max(union[gs.length - 1].getArea(), 1.0);
            for (int k = 0; k < gs.length; k++) {
                Map<Relation, Integer> counts = new EnumMap<>(Relation.class);
                int invalid = 0;
                int fallbacks = 0;
                for (int i = 0; i < features.size(); i++) {
                    if (drawn[k][i] != null) {
                        counts.merge(features.get(i).relation().relation(), 1, Integer::sum);
                        invalid += IsValidOp.isValid(drawn[k][i]) ? 0 : 1;
                        fallbacks += status[k][i].equals("ok") ? 0 : 1;
                    }
                }
                double step = k + 1 < gs.length && total > 0
                        ? symDiff(union[k], union[k + 1]) / ((gs[k + 1] - gs[k]) * total) : Double.NaN;
                rows.add(new Row(gs[k], plan.options().scales().scaleDenominator(gs[k]), counts, invalid, fallbacks,
                        union[k].getArea(), step, Math.max(0, overlap[k] - endsOverlap) / areaAtOne));
            }
        }
    }

    static double symDiff(Geometry a, Geometry b) {
        return OverlayNGRobust.overlay(a, b, OverlayNG.SYMDIFFERENCE).getArea();
    }

    /** The area where two different geometries of the list overlap (each pair once). */
    static double overlapArea(List<Geometry> polys) {
        STRtree tree = new STRtree();
        for (int i = 0; i < polys.size(); i++) {
            tree.insert(polys.get(i).getEnvelopeInternal(), i);
        }
        double sum = 0;
        for (int i = 0; i < polys.size(); i++) {
            for (Object o : tree.query(polys.get(i).getEnvelopeInternal())) {
                int j = (Integer) o;
                if (j > i && polys.get(i).intersects(polys.get(j))) {
                    sum += OverlayNGRobust.overlay(polys.get(i), polys.get(j), OverlayNG.INTERSECTION).getArea();
                }
            }
        }
        return sum;
    }

    static boolean rectilinear(Geometry g, Rectilinearity rule) {
        for (int i = 0; i < g.getNumGeometries(); i++) {
            if (!(g.getGeometryN(i) instanceof Polygon p) || !rule.test(p)) {
                return false;
            }
        }
        return true;
    }

    /** Direction (degrees mod 90) of the longer side of the minimum-area rectangle. */
    static double mainDirection(Geometry g) {
        Coordinate[] c = MinimumAreaRectangle.getMinimumRectangle(g).getCoordinates();
        if (c.length < 3) {
            return 0;
        }
        boolean first = c[0].distance(c[1]) >= c[1].distance(c[2]);
        Coordinate p = first ? c[0] : c[1];
        Coordinate q = first ? c[1] : c[2];
        double deg = Math.toDegrees(Math.atan2(q.y - p.y, q.x - p.x)) % 90;
        return deg < 0 ? deg + 90 : deg;
    }
}
