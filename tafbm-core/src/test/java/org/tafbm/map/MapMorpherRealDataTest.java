package org.tafbm.map;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.IntStream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.MultiPolygon;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygon;
import org.tafbm.metrics.MapEvaluation;
import org.tafbm.testdata.NlsMap;

/**
 * The whole bundled NLS Helsinki map (2,328 detailed buildings, NLS's own 1:50,000 layer of 624 polygons and 496
 * points) morphed with the defaults, measured at g = 0, 0.05, …, 1 against the whole-map contract: ends exact,
 * nothing pops, no jumps, the drawn area smooth, n:1 rectilinear, no overlap beyond the ends.
 */
class MapMorpherRealDataTest {
    private static MapMatching matching;
    private static MapPlan plan;
    private static MapEvaluation report;
    private static final double[] GS = IntStream.rangeClosed(0, 20).mapToDouble(i -> i / 20.0).toArray();

    @BeforeAll
    static void morphTheMap() {
        matching = MapMatcher.byOverlap(NlsMap.detailed(), NlsMap.generalized());
        plan = new MapMorpher().plan(NlsMap.detailed(), NlsMap.generalized(), matching);
        report = MapEvaluation.of(plan, NlsMap.detailed(), NlsMap.generalized(), GS);
        System.out.print(report.table());
    }

    @Test
    void relationsByLargestOverlapAreThoseOfTheData() {
        // docs: 558 1:1, 175 buildings merged into 66 blocks, 1,110 deleted, 485 collapsed, 11 polygons 0:1
        assertThat(matching.features(Relation.ONE_TO_ONE)).isEqualTo(558);
        assertThat(matching.features(Relation.AGGREGATION)).isEqualTo(66);
        assertThat(matching.detailedFeatures(Relation.AGGREGATION)).isEqualTo(175);
        assertThat(matching.features(Relation.DELETION)).isEqualTo(1110);
        assertThat(matching.features(Relation.COLLAPSE)).isEqualTo(485);
        assertThat(matching.features(Relation.APPEARANCE)).isEqualTo(11);
        assertThat(matching.notes()).isEmpty();
    }

    @Test
    void endsAreTheTwoMapsExactly() {
        assertThat(report.endsChecked()).isEqualTo(2328 - 175 + 66 + 624 + 496 - 11 + 11);
        assertThat(report.endMisses()).isZero();
        // g = 1: each detailed feature once with its own geometry
        Map<String, Geometry> detailed = new HashMap<>();
        NlsMap.detailed().forEach(f -> detailed.put(f.id(), f.geometry()));
        List<String> seen = new ArrayList<>();
        for (MorphedFeature f : plan.evaluate(1)) {
            seen.addAll(f.relation().detailedIds());
            if (f.relation().detailedIds().size() == 1) {
                assertThat(f.geometry().equalsExact(detailed.get(f.relation().detailedIds().get(0))))
                        .as(f.relation().detailedKey()).isTrue();
            }
        }
        assertThat(seen).hasSize(2328).doesNotHaveDuplicates();
        // g = 0: every generalized polygon exactly, every point as that point, nothing else
        Map<String, Geometry> generalized = new HashMap<>();
        NlsMap.generalized().forEach(f -> generalized.put(f.id(), f.geometry()));
        List<MorphedFeature> atZero = plan.evaluate(0);
        assertThat(atZero).hasSize(1120);
        for (MorphedFeature f : atZero) {
            Geometry b = generalized.get(f.relation().generalizedKey());
            assertThat(f.geometry().equalsExact(b)).as(f.relation().generalizedKey()).isTrue();
        }
    }

    @Test
    void nothingPopsNothingJumpsEverythingValid() {
        assertThat(report.pops()).as("pops %s", report.popExamples()).isZero();
        assertThat(report.rows()).allSatisfy(r -> assertThat(r.invalid()).isZero());
        // the contract: at most 0.2% of feature steps jump; measured 11 of 12,480 (the step g = 0 -> 0.05 of 1:1 pairs:
        // 3 gates that shut, 7 slots' cracks cut away, 1 courtyard b drops)
        assertThat(report.jumps()).isLessThanOrEqualTo(report.steps() / 500);
        assertThat(report.steps()).isEqualTo((558 + 66) * 20);
    }

    /**
     * The largest feature step is ranked over features whose ends differ: 417449182 is the same building at both
     * scales (ends 6e-11 m apart), and a rounding-size step over that was reported as the map's largest, 655 x.
     * Measured 22.5 x: 416821229's slot crack, cut away below g = 1/256.
     */
    @Test
    void theLargestStepIsOfAFeatureThatChanges() {
        assertThat(report.maxStepFeature()).doesNotContain("417449182");
        assertThat(report.maxStep()).isLessThan(25);
    }

    @Test
    void drawnAreaChangesEvenly() {
        // no step changes the drawn map by more than 3 x the even rate (measured at most 1.23 x)
        assertThat(report.maxAreaStep()).isLessThan(1.5);
    }

    @Test
    void aggregatesKeepRightAngles() {
        assertThat(report.rectilinearChecked()).isPositive();
        assertThat(report.rectilinearShare()).isGreaterThanOrEqualTo(0.95);
    }

    @Test
    void noOverlapBeyondTheEnds() {
        assertThat(report.maxOverlapExcess()).isLessThan(0.001);
    }

    /**
     * Every 1:1 feature is morphed by the pair morph: the four courtyards open in a and closed in b (417551476,
     * 416820577, 416819782, and 417551080 behind a bent corridor) close their gate through a slit, and no pair
     * falls back to grow and clip (417551080 did until its slit could bend).
     */
    @Test
    void noOneToOneFeatureIsDrawnByTheRegionFallback() {
        List<String> fallbacks = plan.features().stream()
                .filter(f -> f.relation().relation() == Relation.ONE_TO_ONE && f.fallback().isPresent())
                .map(f -> f.relation().detailedKey() + " " + f.fallback().get()).toList();
        assertThat(fallbacks).isEmpty();
    }

    @Test
    void aCollapseEndsAsItsMarkerTurnedByMainAngleThenThePoint() {
        // building -2081070421: long side at 51.6° from east, its point's main_angle (azimuth) 38.4°
        FeaturePlan f = feature(Relation.COLLAPSE, "-2081070421");
        MapFeature point = NlsMap.generalized().stream().filter(g -> g.id().equals("-2081070421")).findFirst()
                .orElseThrow();
        assertThat(f.evaluate(0).orElseThrow().geometry().equalsExact(point.geometry())).isTrue();
        Polygon marker = (Polygon) f.evaluate(1e-9).orElseThrow().geometry();
        double side = MapOptions.defaults().markerSide();
        assertThat(side).isEqualTo(25.0);
        assertThat(marker.getArea()).isCloseTo(side * side, org.assertj.core.data.Offset.offset(1e-3));
        assertThat(marker.getCentroid().distance(point.geometry())).isLessThan(1e-4);
        Coordinate[] c = marker.getExteriorRing().getCoordinates();
        double dir = Math.toDegrees(Math.atan2(c[1].y - c[0].y, c[1].x - c[0].x));
        double expected = 90 - point.azimuth();
        double off = ((dir - expected) % 90 + 90) % 90;
        assertThat(Math.min(off, 90 - off)).isLessThan(1e-3);
    }

    @Test
    void anAggregateIsOneFeatureMultiPartWhileApartOnePolygonOnceJoined() {
        // 416819412 and 416819407: two buildings merged into one block
        FeaturePlan f = feature(Relation.AGGREGATION, "416819412");
        assertThat(f.evaluate(1).orElseThrow().geometry()).isInstanceOf(MultiPolygon.class);
        assertThat(f.evaluate(0.5).orElseThrow().geometry()).isInstanceOf(Polygon.class);
        assertThat(f.evaluate(0).orElseThrow().geometry()).isInstanceOf(Polygon.class);
    }

    @Test
    void deletedBuildingsShrinkInsideThemselvesAndTheSmallestGoFirst() {
        Map<String, Geometry> detailed = new HashMap<>();
        NlsMap.detailed().forEach(f -> detailed.put(f.id(), f.geometry()));
        List<FeaturePlan> bySize = new ArrayList<>(plan.features().stream()
                .filter(f -> f.relation().relation() == Relation.DELETION).toList());
        bySize.sort(java.util.Comparator.comparingDouble(f -> detailed.get(f.relation().detailedKey()).getArea()));
        // legible at 1:50,000 from 0.16 mm² x 50,000² = 400 m²: below, deleted for legibility; above, for density
        double legibleAtTb = MapOptions.defaults().minGroundArea(50_000);
        assertThat(legibleAtTb).isCloseTo(400, org.assertj.core.data.Offset.offset(1e-9));
        double[] previousGone = {2, 2};
        int[] family = new int[2];
        for (FeaturePlan f : bySize) {
            Geometry a = detailed.get(f.relation().detailedKey());
            int k = a.getArea() < legibleAtTb ? 0 : 1;
            family[k]++;
            double gone = lastDrawn(f);
            assertThat(gone).as("%s goes before a smaller one", f.relation().detailedKey())
                    .isLessThanOrEqualTo(previousGone[k]);
            previousGone[k] = gone;
            assertThat(gone).isGreaterThan(0).isLessThan(1);
            Geometry mid = f.evaluate(Math.min(1, gone + 0.005)).orElseThrow().geometry();
            assertThat(mid.getArea()).isLessThan(a.getArea());
            assertThat(a.buffer(1e-6).covers(mid)).as(f.relation().detailedKey()).isTrue();
        }
        assertThat(family[0]).isPositive();
        assertThat(family[1]).isPositive();
    }

    /** The smallest g (of 0, 0.005, …, 1) at which the feature is drawn. */
    private static double lastDrawn(FeaturePlan f) {
        for (int k = 0; k <= 200; k++) {
            if (f.evaluate(k / 200.0).isPresent()) {
                return k / 200.0;
            }
        }
        return 1;
    }

    @Test
    void planIsSharedSafelyBetweenThreads() throws Exception {
        List<String> one = wkts(plan.evaluate(0.37));
        List<java.util.concurrent.Future<List<String>>> runs = new ArrayList<>();
        java.util.concurrent.ExecutorService pool = java.util.concurrent.Executors.newFixedThreadPool(4);
        try {
            for (int i = 0; i < 4; i++) {
                runs.add(pool.submit(() -> wkts(plan.evaluate(0.37))));
            }
            for (java.util.concurrent.Future<List<String>> r : runs) {
                assertThat(r.get()).isEqualTo(one);
            }
        } finally {
            pool.shutdown();
        }
    }

    private static List<String> wkts(List<MorphedFeature> features) {
        return features.stream().map(f -> f.geometry().toText()).toList();
    }

    private static FeaturePlan feature(Relation relation, String detailedId) {
        return plan.features().stream().filter(f -> f.relation().relation() == relation
                && f.relation().detailedIds().contains(detailedId)).findFirst().orElseThrow();
    }

    @Test
    void aPointIsNeverDrawnExceptAtZero() {
        for (double g : new double[] {1e-9, 0.1, 0.5, 1}) {
            assertThat(plan.evaluate(g)).noneMatch(f -> f.geometry() instanceof Point);
        }
    }
}
