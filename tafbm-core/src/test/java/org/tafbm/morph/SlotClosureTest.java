package org.tafbm.morph;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.locationtech.jts.algorithm.distance.DiscreteHausdorffDistance;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.util.AffineTransformation;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.tafbm.internal.Rings;
import org.tafbm.testdata.NlsPairs;
import org.tafbm.testdata.Shapes;

/**
 * A slot of a that b fills (a notch much longer than wide) closes across its width ({@link SlotSpike}): its long
 * walls move towards each other instead of its end wall travelling its whole length, so the step between
 * neighbouring g stays a small multiple of 0.01 × Hausdorff(a, b) (issue 12, item 3).
 */
class SlotClosureTest {
    private static final TafbmMorpher MORPHER = new TafbmMorpher();

    /**
     * The largest step between g = k/100 and (k+1)/100 as a multiple of 0.01 × Hausdorff(a, b) (regions), with
     * every result valid and regular and both ends exact.
     */
    private static double worstStepRatio(Polygon a, Polygon b) {
        TafbmPlan plan = MORPHER.plan(a, b);
        double hab = Shapes.regionHausdorff(a, b, 1.0);
        double worst = 0;
        Polygon previous = null;
        for (int k = 0; k <= 100; k++) {
            MorphResult r = plan.evaluate(k / 100.0);
            assertThat(r.isFallback()).as(r.toString()).isFalse();
            assertThat(IsValidOp.isValid(r.geometry())).as(r.toString()).isTrue();
            if (previous != null) {
                worst = Math.max(worst, Shapes.regionHausdorff(previous, r.geometry(), 1.0) / (0.01 * hab));
            }
            previous = r.geometry();
        }
        // just above b the spike is cut away: the construction lands on b, not on b with a zero-width spike
        // (a spike left in would put its tip the slot's length from b's boundary)
        assertThat(DiscreteHausdorffDistance.distance(plan.evaluate(1e-12).geometry(), b))
                .isLessThanOrEqualTo(1e-9 * Math.sqrt(b.getArea()));
        assertThat(plan.at(1).equalsExact(a)).isTrue();
        assertThat(plan.at(0).equalsExact(b)).isTrue();
        return worst;
    }

    /**
     * NLS 416821340: a 34 m long, 10 m wide notch at the foot of a's L that b fills. Its end used to travel the
     * notch's length, 5.86 × 0.01 × Hausdorff(a, b) per step at g = 0; closed across its width, 1.15.
     */
    @Test
    void aRealNotchThatBFillsClosesAcrossItsWidth() {
        NlsPairs.Pair p = NlsPairs.byId("416821340");
        assertThat(worstStepRatio(p.detailed(), p.generalized())).isLessThan(1.5);
    }

    /**
     * NLS 416821371: a's long courtyard runs on 64 m south-west of b's as an arm 9 to 15 m wide whose walls jog; the
     * spike runs through its narrowest place. 1.77 (7.87 shortened along its length, the set's worst before).
     */
    @Test
    void aLongCourtyardArmWithJoggingWallsClosesAcrossItsWidth() {
        NlsPairs.Pair p = NlsPairs.byId("416821371");
        assertThat(worstStepRatio(p.detailed(), p.generalized())).isLessThan(2);
    }

    /**
     * NLS 416819422: a's upper courtyard has an arm 10.7 m wide running 29 m south-east that b's courtyard does not
     * have (its mouth 32 m from the arm's end, on b's courtyard). Closed across its width by a spike of b's
     * matched hole: 1.39 (5.30 when shortened along its length, at g = 0.2).
     */
    @Test
    void anArmOfACourtyardThatBFillsClosesAcrossItsWidth() {
        NlsPairs.Pair p = NlsPairs.byId("416819422");
        assertThat(worstStepRatio(p.detailed(), p.generalized())).isLessThan(2);
        TafbmPlan plan = MORPHER.plan(p.detailed(), p.generalized());
        assertThat(plan.matchedHoles()).isEqualTo(2);
        for (int k = 1; k < 100; k++) {
            assertThat(plan.at(k / 100.0).getNumInteriorRing()).as("g=" + k / 100.0).isEqualTo(2);
        }
    }

    /**
     * NLS 416821422: a's courtyard has a hammer-headed arm to the north-east, 15 m long and 9 m wide behind b's
     * courtyard wall, that b's courtyard does not have. Shortened along its length its end moved 4.99 × 0.01 ×
     * Hausdorff(a, b) per step (at g = 0.92); closed across its width by a spike of b's matched hole, 2.48.
     */
    @Test
    void aShortHammerHeadedCourtyardArmClosesAcrossItsWidth() {
        NlsPairs.Pair p = NlsPairs.byId("416821422");
        assertThat(worstStepRatio(p.detailed(), p.generalized())).isLessThan(2.6);
        TafbmPlan plan = MORPHER.plan(p.detailed(), p.generalized());
        for (int k = 1; k < 100; k++) {
            assertThat(plan.at(k / 100.0).getNumInteriorRing()).as("g=" + k / 100.0).isEqualTo(1);
        }
    }

    /**
     * NLS 416819820: a's 68 m notch runs east into the block far beyond b's, a V whose tip b0 lies by a 1.8 m tooth
     * at the foot of a's lower wall (the tooth crosses b's side out of the V). A spike from the middle of the V's side
     * left 12 m of b's ring growing from nothing and folded at a probe, so the notch shortened along its length,
     * 7.82 × 0.01 × Hausdorff(a, b) per step at g = 0.99; started at the V's tip (a corner of b), each side of the
     * V keeps a's wall beside it and the notch closes across its width, 1.91.
     */
    @Test
    void aNotchWhoseMouthIsBsVClosesFromTheVsTip() {
        NlsPairs.Pair p = NlsPairs.byId("416819820");
        assertThat(worstStepRatio(p.detailed(), p.generalized())).isLessThan(2);
    }

    /**
     * NLS 417596872, 744728091 and 417554605: a 17 m, a 15 m and a 12 m notch that b fills, in parts of b − a that
     * run on along a's other sides (a sliver beside the mouth), so they are found from their end walls, as a
     * courtyard's arm is; the spike runs along the walls and square to b's side. Shortened along their length they
     * step 2.45, 2.03 and 1.79 × 0.01 × Hausdorff(a, b) (1.76, 1.04 and 1.01 closed across their width): within
     * issue 12's goal of 3, so the spike is not worth the crack it leaves to an outline measure at g = 0 → 0.05
     * ({@link SpikeSteadiness#steadier}) and the plain plan is kept.
     */
    @Test
    void aNotchInALargerPartOfBMinusAIsFoundFromItsEndWall() {
        for (String id : new String[] {"417596872", "744728091", "417554605"}) {
            NlsPairs.Pair p = NlsPairs.byId(id);
            SlotSpike.Spiked s = spikes(p);
            assertThat(s.walls().length).as(id).isEqualTo(1);
            assertThat(worstStepRatio(p.detailed(), p.generalized())).as(id).isLessThan(2.5);
            // shortened, not spiked: half-way, the notch's end has filled in (closed across its width, it is open)
            Coordinate t = s.ring()[s.walls()[0][1]];
            Coordinate pp = s.ring()[s.walls()[0][0]];
            Polygon half = MORPHER.plan(p.detailed(), p.generalized()).at(0.5);
            assertThat(half.intersects(NlsPairs.FACTORY.createPoint(towards(t, pp, 1)))).as(id).isTrue();
        }
    }

    /**
     * NLS 416820296: a 9 m wide notch runs 9 m east from a's west wall, then turns north 22 m between walls 11 m
     * apart, so no straight spike runs inside it. Its spike bends once, where the legs' centre lines meet, the bend
     * matched to the walls' corners; shortened along its length the notch moved 4.09 × 0.01 × Hausdorff(a, b) per
     * step (at g = 0.99, the set's worst), closed across its width 2.57 (what is left there is elsewhere).
     */
    @Test
    void aNotchThatBendsOnItsWayInClosesAcrossItsWidthWithABentSpike() {
        NlsPairs.Pair p = NlsPairs.byId("416820296");
        SlotSpike.Spiked s = spikes(p);
        int[] bent = null;
        for (int[] w : s.walls()) {
            bent = w[1] - w[0] == 2 ? w : bent; // P, C, T, C, P: the bend between P and T
        }
        assertThat(bent).as("a bent spike").isNotNull();
        Coordinate c = s.ring()[bent[0] + 1];
        assertThat(s.ring()[bent[3] - 1].equals2D(c)).isTrue();
        Coordinate t = s.ring()[bent[1]];
        Coordinate pp = s.ring()[bent[0]];
        // the legs meet at close to a right angle, as a's walls do
        double cos = ((pp.x - c.x) * (t.x - c.x) + (pp.y - c.y) * (t.y - c.y)) / (pp.distance(c) * t.distance(c));
        assertThat(Math.abs(cos)).isLessThan(Math.sin(Math.toRadians(5)));
        assertThat(worstStepRatio(p.detailed(), p.generalized())).isLessThan(2.7);
        // half-way the notch is still open at its end and at its bend (shortened, its end would be half-way in)
        Polygon half = MORPHER.plan(p.detailed(), p.generalized()).at(0.5);
        assertThat(half.intersects(NlsPairs.FACTORY.createPoint(towards(t, c, 1)))).isFalse();
        assertThat(half.intersects(NlsPairs.FACTORY.createPoint(c))).isFalse();
    }

    /**
     * NLS 416821229: a's U-notch, 12 m wide and 19 m deep, whose end wall has 1-2 m jogs at both corners and whose
     * walls are 1.5° off square to b's side. The walls beside the end wall are found past the jogs and the spike
     * runs square to b's side: 3.71 → 1.36.
     */
    @Test
    void aNotchWithJogsAtItsEndWallsCornersClosesAcrossItsWidth() {
        NlsPairs.Pair p = NlsPairs.byId("416821229");
        SlotSpike.Spiked s = spikes(p);
        assertThat(s.walls().length).isEqualTo(1);
        int[] w = s.walls()[0];
        assertSquareToB(s.ring(), w);
        Coordinate pp = s.ring()[w[0]];
        Coordinate t = s.ring()[w[1]];
        assertThat(worstStepRatio(p.detailed(), p.generalized())).isLessThan(1.5);
        Polygon half = MORPHER.plan(p.detailed(), p.generalized()).at(0.5);
        assertThat(half.intersects(NlsPairs.FACTORY.createPoint(towards(t, pp, 1)))).isFalse();
    }

    /**
     * NLS 417551092: a's notch, 11 m wide and 17 m deep, has a ragged end wall (11 sides, a tooth below it) and
     * walls 6° off parallel. Its spike runs from the middle of the chain, square to b's side: 3.54 → 2.01.
     */
    @Test
    void aNotchWithARaggedEndWallClosesAcrossItsWidth() {
        NlsPairs.Pair p = NlsPairs.byId("417551092");
        SlotSpike.Spiked s = spikes(p);
        assertThat(s.walls().length).isEqualTo(1);
        int[] w = s.walls()[0];
        assertSquareToB(s.ring(), w);
        Coordinate pp = s.ring()[w[0]];
        Coordinate t = s.ring()[w[1]];
        // the tip lies off a's ring, in the notch, within a metre of its ragged end
        assertThat(p.detailed().contains(NlsPairs.FACTORY.createPoint(t))).isFalse();
        assertThat(p.detailed().getExteriorRing().distance(NlsPairs.FACTORY.createPoint(t))).isBetween(0.01, 1.0);
        assertThat(worstStepRatio(p.detailed(), p.generalized())).isLessThan(2.1);
        Polygon half = MORPHER.plan(p.detailed(), p.generalized()).at(0.5);
        assertThat(half.intersects(NlsPairs.FACTORY.createPoint(towards(t, pp, 1)))).isFalse();
    }

    /** The spike w of the ring runs square to b's side (its neighbours before P and after P' lie on that side). */
    private static void assertSquareToB(Coordinate[] ring, int[] w) {
        int n = ring.length;
        Coordinate pp = ring[w[0]];
        Coordinate t = ring[w[1]];
        Coordinate before = ring[(w[0] - 1 + n) % n];
        Coordinate after = ring[(w[3] + 1) % n];
        double cos = ((t.x - pp.x) * (after.x - before.x) + (t.y - pp.y) * (after.y - before.y))
                / (t.distance(pp) * after.distance(before));
        assertThat(Math.abs(cos)).isLessThan(1e-9);
    }

    /** The spikes SlotSpike finds for the pair's shells. */
    private static SlotSpike.Spiked spikes(NlsPairs.Pair p) {
        SlotSpike.Spiked s = SlotSpike.of(NlsPairs.FACTORY, Rings.cleanCcw(p.detailed().getExteriorRing()),
                Rings.cleanCcw(p.generalized().getExteriorRing()), false);
        assertThat(s).isNotNull();
        return s;
    }

    /** The point d metres from s towards e. */
    private static Coordinate towards(Coordinate s, Coordinate e, double d) {
        double l = s.distance(e);
        return new Coordinate(s.x + d * (e.x - s.x) / l, s.y + d * (e.y - s.y) / l);
    }

    /** NLS -2056195325: a 6 m slot in the west wall of a small building (3.49 before, 1.00 now). */
    @Test
    void aSmallRealSlotClosesAcrossItsWidth() {
        NlsPairs.Pair p = NlsPairs.byId("-2056195325");
        assertThat(worstStepRatio(p.detailed(), p.generalized())).isLessThan(1.5);
    }

    /**
     * A 40 × 20 m block with a 30 m long, 4 m wide slot from its west side, rotated and placed in EPSG:3067; b is
     * the block. Hausdorff(a, b) is the slot's half-width, 2 m; shortened along its length the slot's end would move
     * 15 times that per step. The slot's walls keep their directions: every corner stays right.
     */
    @Test
    void aLongSlotClosesAcrossItsWidthKeepingItsRightAngles() {
        Polygon a = placed("POLYGON ((0 0, 40 0, 40 20, 0 20, 0 12, 30 12, 30 8, 0 8, 0 0))");
        Polygon b = placed("POLYGON ((0 0, 40 0, 40 20, 0 20, 0 0))");
        assertThat(worstStepRatio(a, b)).isLessThan(1.5);
        TafbmPlan plan = MORPHER.plan(a, b);
        for (int k = 1; k < 100; k++) {
            assertThat(Shapes.maxCornerDeviation(plan.at(k / 100.0), 0)).as("g=" + k / 100.0).isLessThan(0.01);
        }
        // half-way the slot is still open next to its end wall (shortened, its end would be at x = 15)
        Polygon half = plan.at(0.5);
        assertThat(half.contains(placed("POLYGON ((28.5 9.5, 29.5 9.5, 29.5 10.5, 28.5 10.5, 28.5 9.5))")))
                .isFalse();
        assertThat(half.intersects(placed("POLYGON ((28.5 9.5, 29.5 9.5, 29.5 10.5, 28.5 10.5, 28.5 9.5))")
                .getCentroid())).isFalse();
    }

    private static Polygon placed(String wkt) {
        Geometry g = Shapes.polygon(wkt);
        AffineTransformation t = AffineTransformation.rotationInstance(Math.toRadians(28)).translate(385_000,
                6_672_000);
        return (Polygon) NlsPairs.FACTORY.createGeometry(t.transform(g));
    }

    /**
     * Review of 0e3cc99: an NLS pair scaled by 1e-3 and moved to (7e6, 7e6), where the tolerance is about 60 ulps of
     * the ordinates and the part's buffer comes from BufferOp's reduced-precision fallback (it does not cover the
     * spike though the part does). The tests that decide without the covering must not apply there: the search
     * asks the covering, as before them, and finds no slot.
     */
    @Test
    void aTinySlotFarFromTheOriginIsJudgedByItsCovering() throws Exception {
        org.locationtech.jts.io.WKTReader reader = new org.locationtech.jts.io.WKTReader(NlsPairs.FACTORY);
        Polygon a = (Polygon) reader.read("POLYGON ((7000386.598447014 7006673.5027467115, 7000386.600104272 7006673.487912458, "
                + "7000386.602738107 7006673.488082519, 7000386.602616036 7006673.489225034, "
                + "7000386.615031597 7006673.490501699, 7000386.615952253 7006673.491633366, "
                + "7000386.617531079 7006673.490602483, 7000386.619049142 7006673.477836191, "
                + "7000386.6173642995 7006673.476721165, 7000386.616051496 7006673.478189716, "
                + "7000386.604178276 7006673.477055172, 7000386.604073598 7006673.47814359, "
                + "7000386.601226878 7006673.4778715, 7000386.602887582 7006673.463007613, "
                + "7000386.633098865 7006673.465423175, 7000386.6285573095 7006673.506107194, "
                + "7000386.624986664 7006673.5380930165, 7000386.624631976 7006673.541272552, "
                + "7000386.624078271 7006673.546233779, 7000386.624153869 7006673.546611614, "
                + "7000386.624189732 7006673.546995694, 7000386.624168719 7006673.547529945, "
                + "7000386.623833089 7006673.548670848, 7000386.623041484 7006673.5492237285, "
                + "7000386.593210465 7006673.549608336, 7000386.593556438 7006673.546507832, "
                + "7000386.594021243 7006673.542352446, 7000386.594393187 7006673.53902333, "
                + "7000386.598447014 7006673.5027467115))");
        Polygon b = (Polygon) reader.read("POLYGON ((7000386.6006191075 7006673.46278362, 7000386.63458988 7006673.465587857, "
                + "7000386.630106752 7006673.506285114, 7000386.626309295 7006673.550672969, "
                + "7000386.591743335 7006673.550947785, 7000386.597729482 7006673.502628529, "
                + "7000386.6006191075 7006673.46278362))");
        assertThat(SlotSpike.of(NlsPairs.FACTORY, Rings.cleanCcw(a.getExteriorRing()),
                Rings.cleanCcw(b.getExteriorRing()), false)).isNull();
    }
}
