package org.tafbm.morph;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.algorithm.distance.DiscreteHausdorffDistance;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.tafbm.testdata.NlsPairs;
import org.tafbm.testdata.Shapes;

/**
 * TAFBM on every one of the 574 real NLS Helsinki 1:50k pairs (data/nls-helsinki), at g = 0, 0.01, …, 1.
 * The sweep runs once; each test reads what it needs from it.
 */
class TafbmRealDataTest {
    private static final int STEPS = 100;
    private static final List<Sweep> SWEEPS = new ArrayList<>();

    /** One pair's results at every g. */
    record Sweep(NlsPairs.Pair pair, TafbmPlan plan, MorphResult[] results) {
    }

    @BeforeAll
    static void sweep() {
        TafbmMorpher morpher = new TafbmMorpher();
        for (NlsPairs.Pair p : NlsPairs.all()) {
            TafbmPlan plan = morpher.plan(p.detailed(), p.generalized());
            MorphResult[] r = new MorphResult[STEPS + 1];
            for (int k = 0; k <= STEPS; k++) {
                r[k] = plan.evaluate(k / (double) STEPS);
            }
            SWEEPS.add(new Sweep(p, plan, r));
        }
    }

    @Test
    void everyPairPlansAndTheSweepCoversTheWholeSet() {
        assertThat(SWEEPS).hasSize(574);
    }

    @Test
    void everyResultIsAValidPolygon() {
        List<String> invalid = new ArrayList<>();
        for (Sweep s : SWEEPS) {
            for (MorphResult r : s.results()) {
                if (!IsValidOp.isValid(r.geometry()) || r.geometry().isEmpty()) {
                    invalid.add(s.pair().id() + " at g=" + r.g());
                }
            }
        }
        assertThat(invalid).isEmpty();
    }

    @Test
    void endsAreExact() {
        for (Sweep s : SWEEPS) {
            assertThat(s.results()[STEPS].geometry().equalsExact(s.pair().detailed())).as(s.pair().id()).isTrue();
            assertThat(s.results()[0].geometry().equalsExact(s.pair().generalized())).as(s.pair().id()).isTrue();
        }
    }

    /** The construction itself converges to both ends, not only the special cases at g = 0 and 1. */
    @Test
    void constructionConvergesToBothEnds() {
        for (Sweep s : SWEEPS) {
            double size = Math.sqrt(s.pair().generalized().getArea());
            MorphResult rb = s.plan().evaluate(1e-12);
            MorphResult ra = s.plan().evaluate(1 - 1e-12);
            // a fallback would return a or b themselves: only the construction counts here
            assertThat(rb.isFallback() || ra.isFallback()).as(s.pair().id()).isFalse();
            Polygon nearB = rb.geometry();
            Polygon nearA = ra.geometry();
            assertThat(DiscreteHausdorffDistance.distance(nearB, s.pair().generalized()))
                    .as(s.pair().id()).isLessThanOrEqualTo(1e-9 * size);
            assertThat(DiscreteHausdorffDistance.distance(nearA, s.pair().detailed()))
                    .as(s.pair().id()).isLessThanOrEqualTo(1e-9 * size);
        }
    }

    /** 174 pairs have both ends rectilinear (every corner within 1° of 90°): so is every intermediate. */
    @Test
    void rightAnglesAreKeptOnRectilinearPairs() {
        int pairs = 0;
        double worst = 0;
        String where = "";
        for (Sweep s : SWEEPS) {
            if (!Shapes.isRectilinear(s.pair().detailed(), 1) || !Shapes.isRectilinear(s.pair().generalized(), 1)) {
                continue;
            }
            pairs++;
            for (MorphResult r : s.results()) {
                double d = Shapes.maxCornerDeviation(r.geometry(), 0);
                if (d > worst) {
                    worst = d;
                    where = s.pair().id() + " at g=" + r.g();
                }
            }
        }
        assertThat(pairs).isEqualTo(174);
        assertThat(worst).as(where).isLessThanOrEqualTo(1.0);
    }

    /**
     * Every intermediate side has the direction of a side of a turned by at most δ, or (a b side that grows where
     * its subset had no homogeneous side, turning with the ring's rotation, itself at most δ) the direction of a
     * side of b turned back by at most δ.
     */
    @Test
    void sideDirectionsComeFromTheirSides() {
        double delta = TafbmOptions.DEFAULT_ANGLE_TOLERANCE;
        for (Sweep s : SWEEPS) {
            List<Double> da = new ArrayList<>();
            List<Double> db = new ArrayList<>();
            for (int r = 0; r <= s.pair().detailed().getNumInteriorRing(); r++) {
                da.addAll(Shapes.directions(r == 0 ? s.pair().detailed().getExteriorRing()
                        : s.pair().detailed().getInteriorRingN(r - 1), 0));
            }
            for (int r = 0; r <= s.pair().generalized().getNumInteriorRing(); r++) {
                db.addAll(Shapes.directions(r == 0 ? s.pair().generalized().getExteriorRing()
                        : s.pair().generalized().getInteriorRingN(r - 1), 0));
            }
            for (MorphResult r : s.results()) {
                if (r.isFallback()) {
                    continue; // a shrunk hole keeps its directions too, but is checked by the validity test
                }
                Polygon p = r.geometry();
                for (int k = 0; k <= p.getNumInteriorRing(); k++) {
                    for (double d : Shapes.directions(k == 0 ? p.getExteriorRing() : p.getInteriorRingN(k - 1),
                            1e-6)) {
                        boolean fromA = da.stream().anyMatch(x -> Shapes.lineAngle(x, d) <= delta + 1e-9);
                        boolean fromB = db.stream().anyMatch(x -> Shapes.lineAngle(x, d) <= delta + 1e-9);
                        assertThat(fromA || fromB).as(s.pair().id() + " at g=" + r.g()).isTrue();
                    }
                }
            }
        }
    }

    /**
     * No jumps: between neighbouring g the shapes move by a small multiple of 0.01 × Hausdorff(a, b), measured as
     * the Hausdorff distance between the polygons as regions (a courtyard born as a point is not a jump), with no
     * special case for courtyards on one side only (every courtyard open in a and closed in b now closes its gate
     * through a slit). Slots that b fills (a notch, or an arm of a courtyard, much longer than wide) close across
     * their width where a spike fits (SlotSpike); the worst steps are on those where none does: shortened along
     * their length, their end moves the slot's length while Hausdorff(a, b) only sees its half-width (see
     * TafbmMorpher's known limits).
     */
    @Test
    void morphIsContinuous() {
        double worst = 0;
        String where = "";
        for (Sweep s : SWEEPS) {
            double hab = Shapes.regionHausdorff(s.pair().detailed(), s.pair().generalized(), SPACING);
            if (hab < 1e-6) {
                continue; // a and b are the same shape (23 pairs): nothing to move
            }
            for (int k = 0; k < STEPS; k++) {
                double jump = Shapes.regionHausdorff(s.results()[k].geometry(), s.results()[k + 1].geometry(),
                        SPACING);
                double ratio = jump / (0.01 * hab);
                if (ratio > worst) {
                    worst = ratio;
                    where = s.pair().id() + " at g=" + k / (double) STEPS;
                }
            }
        }
        assertThat(worst).as(where).isLessThanOrEqualTo(MAX_JUMP_RATIO);
    }

    /**
     * Courtyards do not blink: strictly between the ends every result has the same holes, except that a courtyard
     * on one side only may vanish at g = 0 or 1, and a courtyard whose gate closes (a notch in a, a hole in b) is a
     * hole only once its gate has shut, below {@link TafbmPlan#GATE} (and one that opens, above 1 − GATE): the
     * hole count changes there once, never back (the region Hausdorff distance above cannot see a hole appear or
     * vanish, this can).
     */
    @Test
    void courtyardsAreKeptThroughTheMorph() {
        int gates = 0;
        for (Sweep s : SWEEPS) {
            TafbmPlan plan = s.plan();
            gates += plan.closingGates() + plan.openingGates();
            for (int k = 1; k < STEPS; k++) {
                double g = k / (double) STEPS;
                int expected = plan.matchedHoles() + plan.unmatchedHoles()
                        + (g < TafbmPlan.GATE ? plan.closingGates() : 0)
                        + (g > 1 - TafbmPlan.GATE ? plan.openingGates() : 0);
                assertThat(s.results()[k].geometry().getNumInteriorRing()).as(s.pair().id() + " at g=" + g)
                        .isEqualTo(expected);
            }
        }
        assertThat(gates).as("courtyards open in a and closed in b: 416819782, 416820577, 417551476, 417551080")
                .isEqualTo(4);
    }

    /**
     * A courtyard that is a notch open to one side in a and a hole in b (416819782, 416820577, 417551476, and
     * 417551080 through a slit with a bend) keeps its place: the share of b's courtyard left open by the result
     * only falls as g rises from b's 1 to a's (a's notch covers less of it), never dips below a's and comes back (as
     * it did when b's hole grew from a point while a's notch filled in), and no result is a fallback.
     */
    @Test
    void aCourtyardWhoseGateClosesKeepsItsPlace() {
        org.locationtech.jts.geom.GeometryFactory f = new org.locationtech.jts.geom.GeometryFactory();
        for (String id : List.of("416819782", "416820577", "417551476", "417551080")) {
            Sweep s = SWEEPS.stream().filter(x -> x.pair().id().equals(id)).findFirst().orElseThrow();
            assertThat(s.plan().closingGates()).as(id).isEqualTo(1);
            Polygon b = s.pair().generalized();
            for (int h = 0; h < b.getNumInteriorRing(); h++) {
                Polygon hole = f.createPolygon(b.getInteriorRingN(h).getCoordinates());
                double previous = 1;
                double atA = hole.difference(s.pair().detailed()).getArea() / hole.getArea();
                for (MorphResult r : s.results()) {
                    assertThat(r.isFallback()).as(id + " at g=" + r.g()).isFalse();
                    double open = hole.difference(r.geometry()).getArea() / hole.getArea();
                    assertThat(open).as(id + " hole " + h + " at g=" + r.g()).isLessThanOrEqualTo(previous + 1e-3)
                            .isGreaterThanOrEqualTo(atA - 1e-3);
                    previous = open;
                }
            }
        }
    }

    private static final double SPACING = 1.0;

    /**
     * The largest jump measured on the NLS set, as a multiple of 0.01 × Hausdorff(a, b): 2.98 (2.975) on 416819772
     * at g = 0, then 2.57 on 416820296 at g = 0.99; issue 12 asks for 3. Slots closed across their width
     * (SlotSpike): 416821371 7.87 to 1.77, 416819820 7.82 to 1.91, 416819422 5.30 to 1.12, 416821340 5.86 to 1.15,
     * 416821422 4.99 to 2.48, -2056195325 3.49 to 1.00; 416820296 4.09 to 2.57 (a notch that bends on its way in:
     * a spike with one bend), 416821229 3.71 to 1.36 (walls past jogs at the end wall's corners, the spike square
     * to b's side), 417551092 3.54 to 2.01 (a ragged end wall, walls 6° off parallel).
     */
    static final double MAX_JUMP_RATIO = 2.98;

    /**
     * No fallbacks on the real set. The four courtyards open in a and closed in b are joined to the shell by a slit
     * (417551080's with a bend, its corridor is not straight) and morph without one (there were 163 on 4 pairs,
     * then 24 on 417551080 with straight slits only).
     */
    @Test
    void noResultIsAFallback() {
        Map<String, Integer> reasons = new TreeMap<>();
        int pairs = 0;
        for (Sweep s : SWEEPS) {
            boolean any = false;
            for (MorphResult r : s.results()) {
                if (r.isFallback()) {
                    reasons.merge(r.reason(), 1, Integer::sum);
                    any = true;
                }
            }
            pairs += any ? 1 : 0;
        }
        int total = reasons.values().stream().mapToInt(Integer::intValue).sum();
        assertThat(total).as("fallbacks of 574 × 101 results, " + reasons).isZero();
        assertThat(pairs).isZero();
    }
}
