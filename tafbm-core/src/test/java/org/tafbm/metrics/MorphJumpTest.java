package org.tafbm.metrics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;
import static org.tafbm.metrics.TestPolygons.wkt;

import org.junit.jupiter.api.Test;
import org.tafbm.morph.LinearMorpher;
import org.tafbm.morph.MorphPlan;

class MorphJumpTest {

    @Test
    void hausdorffOfNestedSquaresIsTheCornerDistance() {
        assertThat(MorphJump.hausdorff(wkt("POLYGON ((0 0, 2 0, 2 2, 0 2, 0 0))"),
                wkt("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0))"))).isCloseTo(2 * Math.sqrt(2), within(1e-12));
    }

    /**
     * Linear morph of the square [0, 2]² into [0, 4]²: Mid(g) is the square [0, 4 − 2g]², so neighbouring
     * squares 0.01 apart in g are 0.02·√2 apart at the far corner and H(a, b) = 2√2: the relative jump is 0.01.
     */
    @Test
    void relativeJumpOfAUniformGrowth() {
        MorphPlan plan = new LinearMorpher().plan(wkt("POLYGON ((0 0, 2 0, 2 2, 0 2, 0 0))"),
                wkt("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0))"));
        assertThat(MorphJump.relative(plan, 0.5, 0.01)).isCloseTo(0.01, within(1e-12));
        assertThat(MorphJump.relative(plan, 1.0, 0.01)).isCloseTo(0.01, within(1e-12)); // uses g − 0.01
        assertThatThrownBy(() -> MorphJump.relative(plan, 0.5, 0)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> MorphJump.relative(plan, 1.2, 0.01)).isInstanceOf(IllegalArgumentException.class);
    }
}
