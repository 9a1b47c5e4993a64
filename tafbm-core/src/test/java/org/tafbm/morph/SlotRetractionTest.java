package org.tafbm.morph;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.algorithm.distance.DiscreteHausdorffDistance;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.tafbm.testdata.NlsPairs;
import org.tafbm.testdata.Shapes;

/**
 * Closed slots made shallower near b ({@link SlotRetraction}): the crack a slot closed across its width leaves
 * near g = 0 no longer jumps when it is cut away. Measured as the whole-map check measures a 1:1 feature's step
 * (shared/tools/check_map.py: outline Hausdorff distance, densified to quarters of each side, at most
 * 0.25 × Hausdorff(a, b) + 0.05 × Δg / 0.05 + 0.05 per step of the g = 0, 0.05, …, 1 sweep).
 */
class SlotRetractionTest {
    private static final TafbmMorpher MORPHER = new TafbmMorpher();

    private static double outline(Polygon x, Polygon y) {
        return DiscreteHausdorffDistance.distance(x, y, 0.25);
    }

    /** The largest outline step over g = 0, 0.05, …, 1 against check_map's bound (above 1: a jump). */
    private static double worstOutlineStep(Polygon a, Polygon b) {
        TafbmPlan plan = MORPHER.plan(a, b);
        double bound = 0.25 * outline(a, b) + 0.05 + 0.05;
        double worst = 0;
        Polygon previous = null;
        for (int k = 0; k <= 20; k++) {
            MorphResult r = plan.evaluate(k / 20.0);
            assertThat(r.isFallback()).as(r.toString()).isFalse();
            assertThat(IsValidOp.isValid(r.geometry())).as(r.toString()).isTrue();
            if (previous != null) {
                worst = Math.max(worst, outline(previous, r.geometry()) / bound);
            }
            previous = r.geometry();
        }
        return worst;
    }

    /**
     * Every bundled pair with a slot that retracts steps within check_map's bound at every g (before: 11 of them
     * jumped, by 3.0-4.0 × the bound, all in the step g = 0 → 0.05), and its region steps stay within issue 12's
     * 3 × 0.01 × Hausdorff(a, b).
     */
    @Test
    void aRetractingSlotDoesNotJumpWhereItIsCut() {
        List<String> retracting = new ArrayList<>();
        for (NlsPairs.Pair p : NlsPairs.all()) {
            TafbmPlan plan = MORPHER.plan(p.detailed(), p.generalized());
            if (plan.retractingSlots() == 0) {
                continue;
            }
            retracting.add(p.id());
            assertThat(worstOutlineStep(p.detailed(), p.generalized())).as(p.id()).isLessThanOrEqualTo(1);
            double hab = Shapes.regionHausdorff(p.detailed(), p.generalized(), 1.0);
            Polygon previous = p.detailed();
            for (int k = 99; k >= 0; k--) {
                Polygon r = plan.at(k / 100.0);
                assertThat(Shapes.regionHausdorff(previous, r, 1.0) / (0.01 * hab)).as(p.id() + " at g=" + k / 100.0)
                        .isLessThanOrEqualTo(3);
                previous = r;
            }
        }
        assertThat(retracting).as("pairs with a retracting slot").hasSizeGreaterThanOrEqualTo(11)
                .contains("417448270", "417561013", "1191928659");
    }

    /**
     * A 40 × 20 m block with a 4 m wide, 16 m deep slot from its west side and a 10 × 8 m annex on its east side
     * that b (the block) drops: Hausdorff(a, b) is the annex's 10 m, so the slot may get shallower at up to 2 × 10 m
     * per unit g; it does at 16 m / 0.9 below g = 0.9. Its walls keep their directions: every corner stays right.
     */
    @Test
    void aSlotInABuildingThatLosesMoreRetractsKeepingItsRightAngles() {
        Polygon a = Shapes.polygon("POLYGON ((0 0, 40 0, 40 6, 50 6, 50 14, 40 14, 40 20, 0 20, 0 12, 16 12, 16 8, "
                + "0 8, 0 0))");
        Polygon b = Shapes.polygon("POLYGON ((0 0, 40 0, 40 20, 0 20, 0 0))");
        TafbmPlan plan = MORPHER.plan(a, b);
        assertThat(plan.closedSlots()).isEqualTo(1);
        assertThat(plan.retractingSlots()).isEqualTo(1);
        assertThat(worstOutlineStep(a, b)).isLessThanOrEqualTo(1);
        for (int k = 1; k < 100; k++) {
            assertThat(Shapes.maxCornerDeviation(plan.at(k / 100.0), 0)).as("g=" + k / 100.0).isLessThan(0.01);
        }
    }

    /**
     * A slot that is all a and b differ in (the same block, no annex) may not retract: Hausdorff(a, b) is its
     * half-width, and its end would move its depth in the g range where the goal allows half of that. It keeps
     * its full depth, and closes across its width only.
     */
    @Test
    void aSlotThatIsAllThePairDiffersInKeepsItsDepth() {
        Polygon a = Shapes.polygon("POLYGON ((0 0, 40 0, 40 20, 0 20, 0 12, 8 12, 8 8, 0 8, 0 0))");
        Polygon b = Shapes.polygon("POLYGON ((0 0, 40 0, 40 20, 0 20, 0 0))");
        TafbmPlan plan = MORPHER.plan(a, b);
        assertThat(plan.closedSlots()).isEqualTo(1);
        assertThat(plan.retractingSlots()).isZero();
    }
}
