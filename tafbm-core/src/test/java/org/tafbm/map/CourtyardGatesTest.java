package org.tafbm.map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.IntStream;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.locationtech.jts.io.ParseException;
import org.locationtech.jts.io.WKTReader;
import org.locationtech.jts.operation.overlayng.OverlayNG;
import org.locationtech.jts.operation.overlayng.OverlayNGRobust;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.tafbm.metrics.MapEvaluation;
import org.tafbm.morph.MorphInputException;
import org.tafbm.morph.TafbmMorpher;
import org.tafbm.testdata.NlsMap;

/**
 * Courtyards with more than one gate (issue 12): a courtyard with two gates cannot be one polygon (a ring cut
 * twice is two pieces), so it is several buildings around a yard with gaps (gates) between them, generalized into
 * one block whose hole is the yard: an n:1 group of the map morph (grow and clip). Swept from the detailed end
 * (g = 1) to the block (g = 0), the courtyard stays a courtyard: the share of the block's hole left open never
 * falls, the members join one gate after the other, the yard is enclosed once the last gate closes (before
 * g = 0) and stays so, the hole count changes once; every result valid, the ends exact, the drawn area changes
 * evenly (MapEvaluation's n:1 step). The bundled NLS map has no such courtyard: its 12 blocks with a courtyard
 * are all built of members that already enclose it; those are checked too. At the pair level a two-part
 * footprint is refused with a reason.
 */
class CourtyardGatesTest {
    private static final GeometryFactory F = new GeometryFactory();
    /** A 20 × 15 m yard, wings 10 m deep; the block 1 m wider outside and reaching 1 m into the yard. */
    private static final String BLOCK = "POLYGON ((-11 -11, 31 -11, 31 26, -11 26, -11 -11),"
            + " (1 1, 1 14, 19 14, 19 1, 1 1))";
    /** Turned by 30° and moved into EPSG:3067 (Helsinki), where the bundled map's coordinates are. */
    private static final AffineTransformation PLACE = AffineTransformation
            .rotationInstance(Math.toRadians(30)).translate(385_000, 6_672_000);
    private static final double STEP = 0.001;

    private static Geometry wkt(String text) {
        try {
            return new WKTReader(F).read(text);
        } catch (ParseException e) {
            throw new IllegalArgumentException(e);
        }
    }

    private static List<MapFeature> features(String... idsAndWkt) {
        List<MapFeature> out = new ArrayList<>();
        for (int i = 0; i < idsAndWkt.length; i += 2) {
            out.add(MapFeature.of(idsAndWkt[i], wkt(idsAndWkt[i + 1])));
        }
        return out;
    }

    private static List<MapFeature> placed(List<MapFeature> fs) {
        return fs.stream().map(f -> MapFeature.of(f.id(), PLACE.transform(f.geometry()))).toList();
    }

    /** Two facing U-shaped buildings 3.5 m apart around the yard: gates at the middle of the north and south. */
    private static List<MapFeature> twoUs() {
        return features("west", "POLYGON ((-10 -10, 8.25 -10, 8.25 0, 0 0, 0 15, 8.25 15, 8.25 25, -10 25,"
                + " -10 -10))", "east", "POLYGON ((11.75 -10, 30 -10, 30 25, 11.75 25, 11.75 15, 20 15, 20 0,"
                + " 11.75 0, 11.75 -10))");
    }

    /** Two facing L-shaped buildings: 3.5 m gates at the yard's north-west and south-east corners. */
    private static List<MapFeature> twoLs() {
        return features("southwest", "POLYGON ((-10 -10, 16.5 -10, 16.5 0, 0 0, 0 25, -10 25, -10 -10))",
                "northeast", "POLYGON ((20 -10, 30 -10, 30 25, 3.5 25, 3.5 15, 20 15, 20 -10))");
    }

    /**
     * Three buildings and three gates of different widths (2.5 m south, 3.5 m north, 4.5 m west); the east one
     * has a 4 × 2.5 m stair tower standing 1.5 m into the block's hole, which the block leaves out.
     */
    private static List<MapFeature> threeBuildings() {
        return features("northwest", "POLYGON ((-10 9.5, 0 9.5, 0 15, 12 15, 12 25, -10 25, -10 9.5))",
                "east", "POLYGON ((15.5 15, 20 15, 20 10, 17.5 10, 17.5 6, 20 6, 20 0, 10.5 0, 10.5 -10,"
                + " 30 -10, 30 25, 15.5 25, 15.5 15))",
                "southwest", "POLYGON ((-10 -10, 8 -10, 8 0, 0 0, 0 5, -10 5, -10 -10))");
    }

    /** What one sweep from g = 1 to g = 0 saw. */
    record Sweep(List<Double> gs, List<Geometry> shapes, FeaturePlan plan) {
        /** The first g (going down from 1) at which the block's hole is enclosed by the result. */
        double enclosedFrom(Polygon hole) {
            for (int k = 0; k < gs.size(); k++) {
                if (encloses(shapes.get(k), hole)) {
                    return gs.get(k);
                }
            }
            return Double.NaN;
        }
    }

    /**
     * Plans the group and sweeps g = 1, 0.999, …, 0, asserting what every courtyard must keep: valid, no fallback,
     * ends exact, the open share of each of the block's holes never falling, the parts only joining, the yard
     * enclosed from some g on and then at every g.
     */
    static Sweep keepsItsCourtyard(String name, List<MapFeature> members, MapFeature block) {
        return keepsItsCourtyard(name, members, block, STEP);
    }

    /** As above, at g = 1, 1 − step, …, 0. */
    static Sweep keepsItsCourtyard(String name, List<MapFeature> members, MapFeature block, double step) {
        List<String> ids = members.stream().map(MapFeature::id).toList();
        MapRelation rel = new MapRelation(Relation.AGGREGATION, ids, List.of(block.id()));
        FeaturePlan plan = new MapMorpher().planFeature(rel, members, List.of(block));
        Polygon b = (Polygon) block.geometry();
        Geometry a = F.buildGeometry(members.stream().map(MapFeature::geometry).toList());
        assertThat(plan.evaluate(1).orElseThrow().geometry().norm().equalsExact(a.norm())).as(name).isTrue();
        assertThat(plan.evaluate(0).orElseThrow().geometry().equalsExact(b)).as(name).isTrue();
        List<Double> gs = new ArrayList<>();
        List<Geometry> shapes = new ArrayList<>();
        double[] open = new double[b.getNumInteriorRing()];
        int parts = Integer.MAX_VALUE;
        boolean enclosed = false;
        long steps = Math.round(1 / step);
        for (long k = steps; k >= 0; k--) {
            double g = k == steps ? 1 : k * step;
            MorphedFeature m = plan.evaluate(g).orElseThrow();
            Geometry r = m.geometry();
            String at = name + " at g=" + g;
            assertThat(m.status()).as(at).isEqualTo("ok");
            assertThat(IsValidOp.isValid(r)).as(at).isTrue();
            for (int h = 0; h < open.length; h++) {
                Polygon hole = hole(b, h);
                double share = OverlayNGRobust.overlay(hole, r, OverlayNG.DIFFERENCE).getArea() / hole.getArea();
                if (k < steps) {
                    assertThat(share).as(at + " open share of hole " + h).isGreaterThanOrEqualTo(open[h] - 1e-3);
                }
                open[h] = share;
            }
            assertThat(r.getNumGeometries()).as(at + ": parts only join").isLessThanOrEqualTo(parts);
            parts = r.getNumGeometries();
            boolean now = IntStream.range(0, open.length).allMatch(h -> encloses(r, hole(b, h)));
            assertThat(now || !enclosed).as(at + ": the yard, once enclosed, stays so").isTrue();
            enclosed = now;
            gs.add(g);
            shapes.add(r);
        }
        assertThat(enclosed).as(name).isTrue();
        continuous(name, plan, members, block);
        return new Sweep(gs, shapes, plan);
    }

    /** MapEvaluation on the one-feature map at g = 0, 0.01, …, 1: ends exact, no jump, even steps. */
    private static void continuous(String name, FeaturePlan plan, List<MapFeature> members, MapFeature block) {
        MapPlan map = new MapPlan(List.of(plan), new MapMatching(List.of(plan.relation()), List.of()),
                MapOptions.defaults());
        double[] gs = IntStream.rangeClosed(0, 100).mapToDouble(k -> k / 100.0).toArray();
        MapEvaluation e = MapEvaluation.of(map, members, List.of(block), gs);
        assertThat(e.endMisses()).as(name).isZero();
        assertThat(e.steps()).as(name).isEqualTo(100);
        assertThat(e.jumps()).as(name).isZero();
        // the step as a multiple of the even rate Δg · area(U Δ B); the contract calls 5 × a jump
        assertThat(e.maxStep()).as(name).isLessThan(3);
        assertThat(e.rows()).allSatisfy(r -> assertThat(r.invalid() + r.fallbacks()).isZero());
    }

    private static Polygon hole(Polygon b, int h) {
        return F.createPolygon(b.getInteriorRingN(h).getCoordinates());
    }

    /** Whether the open part of the hole lies inside the shell of one of r's polygons (in a hole of r). */
    static boolean encloses(Geometry r, Polygon hole) {
        Geometry open = OverlayNGRobust.overlay(hole, r, OverlayNG.DIFFERENCE);
        if (open.isEmpty()) {
            return false; // filled in: not a courtyard any more
        }
        Point p = open.getInteriorPoint();
        for (int i = 0; i < r.getNumGeometries(); i++) {
            Polygon part = (Polygon) r.getGeometryN(i);
            if (F.createPolygon(part.getExteriorRing().getCoordinates()).contains(p)) {
                return true;
            }
        }
        return false;
    }

    static int holes(Geometry r) {
        int n = 0;
        for (int i = 0; i < r.getNumGeometries(); i++) {
            n += ((Polygon) r.getGeometryN(i)).getNumInteriorRing();
        }
        return n;
    }

    /** How often the hole count changes over the sweep. */
    static int holeCountChanges(Sweep s) {
        int changes = 0;
        for (int k = 1; k < s.shapes().size(); k++) {
            changes += holes(s.shapes().get(k)) != holes(s.shapes().get(k - 1)) ? 1 : 0;
        }
        return changes;
    }

    @Test
    void twoFacingUBuildingsCloseBothGatesAroundTheBlocksCourtyard() {
        MapFeature block = MapFeature.of("block", wkt(BLOCK));
        Sweep s = keepsItsCourtyard("two Us", twoUs(), block);
        Polygon hole = hole((Polygon) block.geometry(), 0);
        double closed = s.enclosedFrom(hole);
        assertThat(closed).isGreaterThan(0); // the gates close during the morph, not by the swap to b at g = 0
        for (int k = 0; k < s.gs().size(); k++) {
            Geometry r = s.shapes().get(k);
            // both gates are alike: the members are two parts while the gates are open, one polygon with the
            // block's courtyard as its one hole from the g they close
            boolean open = s.gs().get(k) > closed;
            assertThat(r.getNumGeometries()).as("g=" + s.gs().get(k)).isEqualTo(open ? 2 : 1);
            assertThat(holes(r)).as("g=" + s.gs().get(k)).isEqualTo(open ? 0 : 1);
        }
        assertThat(holeCountChanges(s)).isEqualTo(1);
    }

    @Test
    void twoFacingLBuildingsTurnedAndPlacedInHelsinkiCloseTheirCornerGates() {
        MapFeature block = MapFeature.of("block", PLACE.transform(wkt(BLOCK)));
        Sweep s = keepsItsCourtyard("two Ls", placed(twoLs()), block);
        assertThat(s.enclosedFrom(hole((Polygon) block.geometry(), 0))).isGreaterThan(0);
        assertThat(holeCountChanges(s)).isEqualTo(1);
        assertThat(s.shapes().get(0).getNumGeometries()).isEqualTo(2);
    }

    /**
     * Three gates of 2.5, 3.5 and 4.5 m: the members join one gate after the other, narrowest first (3 parts,
     * 2, one polygon still open through the widest gate, then the yard enclosed); the stair tower standing in
     * the block's hole recedes, so the hole's open share rises from 0.974 (a's) to 1.
     */
    @Test
    void threeBuildingsCloseThreeGatesNarrowestFirst() {
        MapFeature block = MapFeature.of("block", PLACE.transform(wkt(BLOCK)));
        Sweep s = keepsItsCourtyard("three", placed(threeBuildings()), block);
        Polygon hole = hole((Polygon) block.geometry(), 0);
        List<String> states = new ArrayList<>();
        for (Geometry r : s.shapes()) {
            String state = r.getNumGeometries() + " parts " + holes(r) + " holes";
            if (states.isEmpty() || !states.get(states.size() - 1).equals(state)) {
                states.add(state);
            }
        }
        assertThat(states).containsExactly("3 parts 0 holes", "2 parts 0 holes", "1 parts 0 holes",
                "1 parts 1 holes");
        assertThat(s.enclosedFrom(hole)).isGreaterThan(0);
        double atA = OverlayNGRobust.overlay(hole, s.shapes().get(0), OverlayNG.DIFFERENCE).getArea()
                / hole.getArea();
        assertThat(atA).isLessThan(0.98); // the tower covers 6 of the hole's 234 m² at g = 1
        // the 2.5 m gate closes first: while 2 parts, the south-west and east buildings are joined
        for (int k = 0; k < s.gs().size(); k++) {
            if (s.shapes().get(k).getNumGeometries() == 2) {
                Geometry r = s.shapes().get(k);
                Geometry sw = PLACE.transform(wkt("POINT (-5 -5)"));
                Geometry east = PLACE.transform(wkt("POINT (25 0)"));
                assertThat(IntStream.range(0, 2).anyMatch(i -> r.getGeometryN(i).contains(sw)
                        && r.getGeometryN(i).contains(east))).as("g=" + s.gs().get(k)).isTrue();
            }
        }
    }

    /**
     * A known limit, pinned so that it is seen: the two Us with 0.3 m pilasters at every corner of their gates,
     * so each gate is 2.9 m wide at its ends and 3.5 m inside. Growth seals both ends first, and the gate's middle
     * is a hole (a pocket) until it fills 0.3 m of growth later. The courtyard itself keeps its promises (valid,
     * open share, enclosed once); the extra holes lie in the gates only and are gone at the end.
     */
    @Test
    void gatesNarrowerAtTheirEndsLeaveAPocketForAWhile() {
        List<MapFeature> members = features("west", "POLYGON ((-10 -10, 8.55 -10, 8.55 -9, 8.25 -9, 8.25 -1,"
                + " 8.55 -1, 8.55 0, 0 0, 0 15, 8.55 15, 8.55 16, 8.25 16, 8.25 24, 8.55 24, 8.55 25, -10 25,"
                + " -10 -10))", "east", "POLYGON ((11.45 -10, 30 -10, 30 25, 11.45 25, 11.45 24, 11.75 24,"
                + " 11.75 16, 11.45 16, 11.45 15, 20 15, 20 0, 11.45 0, 11.45 -1, 11.75 -1, 11.75 -9, 11.45 -9,"
                + " 11.45 -10))");
        MapFeature block = MapFeature.of("block", wkt(BLOCK));
        Sweep s = keepsItsCourtyard("pilasters", members, block);
        Polygon yard = hole((Polygon) block.geometry(), 0);
        Geometry gates = wkt("MULTIPOLYGON (((8.25 -11, 11.75 -11, 11.75 1, 8.25 1, 8.25 -11)),"
                + " ((8.25 14, 11.75 14, 11.75 26, 8.25 26, 8.25 14)))");
        int pockets = 0;
        for (Geometry r : s.shapes()) {
            for (int i = 0; i < r.getNumGeometries(); i++) {
                Polygon part = (Polygon) r.getGeometryN(i);
                for (int h = 0; h < part.getNumInteriorRing(); h++) {
                    Polygon hole = hole(part, h);
                    if (!hole.intersects(yard)) {
                        pockets++;
                        assertThat(gates.covers(hole)).as(hole.toText()).isTrue();
                    }
                }
            }
        }
        assertThat(pockets).isPositive();
        assertThat(holeCountChanges(s)).isGreaterThan(1);
        assertThat(holes(s.shapes().get(s.shapes().size() - 1))).isEqualTo(1);
    }

    /**
     * The bundled NLS map: the 12 n:1 groups whose 1:50k block has a courtyard (first members -2079747639,
     * 2030651353, -2126214377, 1893614873, 2030658890, 416819782, 416819682, 416820296, 1974473121, 416821236,
     * 416821472, 2030659010) all have members that touch all round it: the courtyard is closed in the detailed
     * map already, none has a gate. Their courtyards keep their place: valid, the open share never falls, the
     * yard enclosed at every g.
     */
    @Test
    void theBundledBlocksWithACourtyardHaveNoGateAndKeepTheirCourtyard() {
        MapMatching matching = MapMatcher.byOverlap(NlsMap.detailed(), NlsMap.generalized());
        Map<String, MapFeature> gen = new HashMap<>();
        NlsMap.generalized().forEach(f -> gen.put(f.id(), f));
        Map<String, MapFeature> det = new HashMap<>();
        NlsMap.detailed().forEach(f -> det.put(f.id(), f));
        List<String> groups = new ArrayList<>();
        for (MapRelation r : matching.relations()) {
            MapFeature block = r.generalizedIds().isEmpty() ? null : gen.get(r.generalizedIds().get(0));
            if (r.relation() != Relation.AGGREGATION || ((Polygon) block.geometry()).getNumInteriorRing() == 0) {
                continue;
            }
            groups.add(r.detailedIds().get(0));
            List<MapFeature> members = r.detailedIds().stream().map(det::get).toList();
            FeaturePlan plan = new MapMorpher().planFeature(r, members, List.of(block));
            Polygon b = (Polygon) block.geometry();
            for (int h = 0; h < b.getNumInteriorRing(); h++) {
                Polygon hole = hole(b, h);
                double previous = 0;
                for (int k = 100; k >= 0; k--) {
                    Geometry g = plan.evaluate(k / 100.0).orElseThrow().geometry();
                    String at = r.detailedKey() + " hole " + h + " at g=" + k / 100.0;
                    assertThat(IsValidOp.isValid(g)).as(at).isTrue();
                    assertThat(encloses(g, hole)).as(at).isTrue(); // at g = 1: no gate in the detailed map
                    double open = OverlayNGRobust.overlay(hole, g, OverlayNG.DIFFERENCE).getArea() / hole.getArea();
                    assertThat(open).as(at).isGreaterThanOrEqualTo(previous - 1e-3);
                    previous = open;
                }
            }
        }
        assertThat(groups).hasSize(12).contains("416819682", "416820296", "416821236");
    }

    /**
     * A courtyard with two gates in one footprint is a MultiPolygon: the pair morph refuses it with the reason
     * {@code multipart-detailed} (MorphInput; TafbmMorpher's input promise: one polygon on each side), and the map
     * morph, given it as a 1:1 relation, draws it by its swap fallback and reports that. Given as its parts, as
     * the matcher sees them, it is the n:1 group the tests above morph.
     */
    @Test
    void aTwoPartFootprintIsRefusedByThePairMorphAndReported() {
        Geometry twoParts = F.buildGeometry(twoUs().stream().map(MapFeature::geometry).toList());
        Geometry block = wkt(BLOCK);
        assertThat(twoParts.getGeometryType()).isEqualTo("MultiPolygon");
        assertThatThrownBy(() -> new TafbmMorpher().plan(twoParts, block)).isInstanceOf(MorphInputException.class)
                .satisfies(e -> assertThat(((MorphInputException) e).reason()).isEqualTo("multipart-detailed"));
        FeaturePlan oneToOne = new MapMorpher().planFeature(new MapRelation(Relation.ONE_TO_ONE, List.of("a"),
                List.of("b")), List.of(MapFeature.of("a", twoParts)), List.of(MapFeature.of("b", block)));
        assertThat(oneToOne.fallback()).contains("fallback:multipart-detailed");
        assertThat(oneToOne.evaluate(1).orElseThrow().geometry().equalsExact(twoParts)).isTrue();
        assertThat(oneToOne.evaluate(0).orElseThrow().geometry().equalsExact(block)).isTrue();
        MapMatching parts = MapMatcher.byOverlap(twoUs(), List.of(MapFeature.of("b", block)));
        assertThat(parts.relations()).containsExactly(new MapRelation(Relation.AGGREGATION, List.of("west", "east"),
                List.of("b")));
    }
}
